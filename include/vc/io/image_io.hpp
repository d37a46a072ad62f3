#pragma once
// Reading and writing images. The format is found from the magic bytes on read and from the
// file extension on write (or WriteOptions::format). The path "-" is stdin / stdout.
// Codecs: PNG (libspng), JPEG (libjpeg-turbo), PNM P1–P6, BMP, TIFF (libtiff), GIF (giflib),
// WebP (libwebp), OpenEXR (OpenEXR 3), ICO/CUR; EXIF metadata through libexif.
//
// Every decoder checks width × height × channels × depth against ReadOptions::limit_bytes
// before it allocates; a corrupt or truncated file is a vc::Error (BadFormat) naming the file.
// Writes are atomic: a temporary file in the same folder, then rename; on failure the old
// file is untouched and no temporary is left behind.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vc/core/any_image.hpp"
#include "vc/core/limits.hpp"

namespace vc::io {

enum class ImageFormat { Png, Jpeg, Pnm, Bmp, Tiff, Gif, Webp, Exr, Ico };

std::string_view to_string(ImageFormat f);
// "png", "jpg"/"jpeg", "pnm"/"pbm"/"pgm"/"ppm", "bmp", "tif"/"tiff", "gif", "webp", "exr",
// "ico"/"cur".
std::optional<ImageFormat> parse_image_format(std::string_view name);
// From the extension of a path (case-insensitive); nullopt when unknown.
std::optional<ImageFormat> format_from_extension(std::string_view path);
// From the first bytes of a file; nullopt when no codec recognises them.
std::optional<ImageFormat> detect_format(std::span<const std::byte> head);
// True for the formats that hold several images in one file (TIFF pages, GIF frames, ICO
// entries, a PNM stream).
bool holds_several_images(ImageFormat f);

// The compression method of the formats that offer a choice. Default is the format's own
// default: LZW for TIFF, ZIP for EXR (PNG is always Deflate; its level is png_compression).
enum class Compression {
  Default,
  None,
  Lzw,
  Deflate,
  PackBits,
  Jpeg,
  Rle,
  Zips,
  Zip,
  Piz,
  Pxr24,
  B44
};
std::string_view to_string(Compression c);
// "none", "lzw", "deflate", "packbits", "jpeg", "rle", "zips", "zip", "piz", "pxr24", "b44".
std::optional<Compression> parse_compression(std::string_view name);

struct ReadOptions {
  std::size_t limit_bytes = kDefaultImageLimitBytes;
  // Turn the image upright by its EXIF orientation (JPEG, PNG eXIf, WebP EXIF), as
  // cv::imread does unless IMREAD_IGNORE_ORIENTATION.
  bool apply_orientation = true;
};

struct WriteOptions {
  std::optional<ImageFormat> format;  // default: from the extension
  int quality = 95;                   // JPEG and lossy WebP quality 1..100; TIFF JPEG too
  int png_compression = 6;            // zlib level 0..9: PNG, TIFF Deflate, EXR ZIP/ZIPS
  Compression compression = Compression::Default;  // TIFF and EXR method
  bool lossless = false;                           // WebP: lossless (the pixels come back exactly)
  bool pnm_ascii = false;                          // P1/P2/P3 instead of P4/P5/P6
  bool pnm_bitmap = false;  // grey u8 as a PBM bitmap (P4/P1): pixel < 128 is black;
                            // write_image sets it for a ".pbm" extension
  // A palette (indexed-colour) file: PNG, BMP and TIFF write one when the image has at most
  // 256 distinct colours (else Unsupported: quantise first); GIF is always indexed.
  bool indexed = false;
  bool exr_half = true;  // EXR samples as 16-bit half floats (false: 32-bit float)
  int tiff_tile = 0;     // TIFF tile edge in pixels (a multiple of 16); 0 writes strips
  // GIF and WebP animation: the delay of each frame in milliseconds (one value for all, or
  // one per frame; GIF stores hundredths of a second); loop_count 0 loops for ever.
  std::vector<int> frame_delays_ms;
  int loop_count = 0;
  // ICO/CUR: entries this wide or wider are PNG-compressed, smaller ones BMP (Windows
  // writes PNG for 256×256); 0 makes every entry PNG.
  int ico_png_from = 256;
  bool cursor = false;               // CUR instead of ICO; write_image sets it for ".cur"
  int hotspot_x = 0, hotspot_y = 0;  // CUR hot spot, in pixels of each entry
};

// Properties of a file as its decoder sees them.
struct ImageInfo {
  ImageFormat format = ImageFormat::Png;
  Index width = 0;
  Index height = 0;
  int channels = 0;
  int bit_depth = 0;           // bits per channel in the file (1, 2, 4, 8, 16, 32; EXR: 16 or 32)
  int images = 1;              // pages, frames or entries in the file
  int orientation = 1;         // EXIF orientation 1..8 (1: upright); width/height are as stored
  std::vector<int> delays_ms;  // GIF/WebP animation: each frame's delay
  int loop_count = 0;          // GIF/WebP animation: 0 loops for ever
};

// Decoded images are u8, or u16 when the file holds more than 8 bits per channel, or f32 for
// floating-point files (TIFF float, EXR); 16-bit signed TIFF gives s16.
// Palette images become RGB (RGBA with transparency); 1/2/4-bit grey is scaled to 8 bits.
// A file of several images gives its first (TIFF page, GIF frame), or for ICO the largest.
AnyImage read_image(const std::string& path, const ReadOptions& options = {});
AnyImage decode_image(std::span<const std::byte> data, std::string_view name,
                      const ReadOptions& options = {});
ImageInfo decode_info(std::span<const std::byte> data, std::string_view name);
// Every image of a file: TIFF pages, GIF/WebP animation frames (each as displayed, the
// frames composed on the canvas), ICO entries, a PNM stream. Together they obey limit_bytes.
std::vector<AnyImage> read_images(const std::string& path, const ReadOptions& options = {});
std::vector<AnyImage> decode_images(std::span<const std::byte> data, std::string_view name,
                                    const ReadOptions& options = {});

// Encodes u8 or u16 images (JPEG, BMP, GIF, WebP, ICO take u8 only; TIFF also s16 and f32;
// EXR f32 only); other depths are Unsupported.
std::vector<std::byte> encode_image(const AnyImage& image, ImageFormat format,
                                    const WriteOptions& options = {});
void write_image(const std::string& path, const AnyImage& image, const WriteOptions& options = {});
template <PixelType T>
void write_image(const std::string& path, ImageView<const T> image,
                 const WriteOptions& options = {});
// Several images in one file (holds_several_images): TIFF pages, GIF/WebP animation frames
// (all of one size), ICO entries (each its own size), PNM images one after another.
std::vector<std::byte> encode_images(std::span<const AnyImage> images, ImageFormat format,
                                     const WriteOptions& options = {});
void write_images(const std::string& path, std::span<const AnyImage> images,
                  const WriteOptions& options = {});

// The whole of a file ("-": stdin), bounded by limit_bytes.
std::vector<std::byte> read_file(const std::string& path, std::size_t limit_bytes = std::size_t(4)
                                                                                    << 30);
// Writes bytes atomically (temporary file in the same folder, then rename); "-" is stdout.
void write_file_atomic(const std::string& path, std::span<const std::byte> bytes);

}  // namespace vc::io
