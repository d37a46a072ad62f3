#pragma once
// Reading and writing images. The format is found from the magic bytes on read and from the
// file extension on write (or WriteOptions::format). The path "-" is stdin / stdout.
// Codecs: PNG (libspng), JPEG (libjpeg-turbo), PNM P1–P6, BMP.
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

enum class ImageFormat { Png, Jpeg, Pnm, Bmp };

std::string_view to_string(ImageFormat f);
// "png", "jpg"/"jpeg", "pnm"/"pbm"/"pgm"/"ppm", "bmp".
std::optional<ImageFormat> parse_image_format(std::string_view name);
// From the extension of a path (case-insensitive); nullopt when unknown.
std::optional<ImageFormat> format_from_extension(std::string_view path);
// From the first bytes of a file; nullopt when no codec recognises them.
std::optional<ImageFormat> detect_format(std::span<const std::byte> head);

struct ReadOptions {
  std::size_t limit_bytes = kDefaultImageLimitBytes;
};

struct WriteOptions {
  std::optional<ImageFormat> format;  // default: from the extension
  int quality = 95;                   // JPEG quality 1..100
  int png_compression = 1;            // 0: stored; 1 (cv::imwrite's level): fast, run-length
                                      // deflate; 2..9: zlib levels, smaller and slower
  bool pnm_ascii = false;             // P1/P2/P3 instead of P4/P5/P6
  bool pnm_bitmap = false;            // grey u8 as a PBM bitmap (P4/P1): pixel < 128 is black;
                                      // write_image sets it for a ".pbm" extension
};

// Properties of a file as its decoder sees them.
struct ImageInfo {
  ImageFormat format;
  Index width = 0;
  Index height = 0;
  int channels = 0;
  int bit_depth = 0;  // bits per channel in the file (1, 2, 4, 8, 16)
};

// Decoded images are u8, or u16 when the file holds more than 8 bits per channel.
// Palette images become RGB (RGBA with transparency); 1/2/4-bit grey is scaled to 8 bits.
AnyImage read_image(const std::string& path, const ReadOptions& options = {});
AnyImage decode_image(std::span<const std::byte> data, std::string_view name,
                      const ReadOptions& options = {});
ImageInfo decode_info(std::span<const std::byte> data, std::string_view name);
// Every image of a stream (PNM may hold several images one after another).
std::vector<AnyImage> read_images(const std::string& path, const ReadOptions& options = {});

// Encodes u8 or u16 images (JPEG and BMP take u8 only); other depths are Unsupported.
std::vector<std::byte> encode_image(const AnyImage& image, ImageFormat format,
                                    const WriteOptions& options = {});
void write_image(const std::string& path, const AnyImage& image, const WriteOptions& options = {});
template <PixelType T>
void write_image(const std::string& path, ImageView<const T> image,
                 const WriteOptions& options = {});

// The whole of a file ("-": stdin), bounded by limit_bytes.
std::vector<std::byte> read_file(const std::string& path,
                                 std::size_t limit_bytes = std::size_t(4) << 30);
// Writes bytes atomically (temporary file in the same folder, then rename); "-" is stdout.
void write_file_atomic(const std::string& path, std::span<const std::byte> bytes);

}  // namespace vc::io
