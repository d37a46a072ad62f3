#pragma once
// Private helpers shared by the image codecs: who is decoding (the operation and file name
// that every error message carries), size checks before allocation, and a bounded cursor
// over the input bytes so that no parser reads past the end of its data.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vc/core/any_image.hpp"
#include "vc/core/error.hpp"
#include "vc/io/image_io.hpp"

namespace vc::io::detail {

// The operation ("read_image", "decode_image", ...) and file name named by every error.
struct Source {
  std::string_view op;
  std::string_view name;
  std::size_t limit_bytes = kDefaultImageLimitBytes;
  bool orient = false;  // turn images upright by their orientation tag (ReadOptions)
};

// "file 'x.png'" — the subject part of an error message.
std::string file_subject(std::string_view name);

// Throws vc::Error with `code`: "<op>: file '<name>': <reason>".
[[noreturn]] void fail(ErrorCode code, const Source& src, std::string_view reason);
[[noreturn]] inline void bad_format(const Source& src, std::string_view reason) {
  fail(ErrorCode::BadFormat, src, reason);
}

// Validates the size a file's header claims before anything is allocated: zero sizes are
// BadFormat, sizes over src.limit_bytes are LimitExceeded (vc::checked_image_bytes).
inline ImageInfo make_info(ImageFormat f, Index width, Index height, int channels, int bits) {
  ImageInfo info;
  info.format = f;
  info.width = width;
  info.height = height;
  info.channels = channels;
  info.bit_depth = bits;
  return info;
}

// Returns the image's bytes (rows padded, as Image allocates them).
std::size_t check_image_size(const Source& src, Index width, Index height, int channels,
                             std::size_t elem_bytes);

// The bytes still allowed for the images of one file (TIFF pages, GIF frames, ICO entries):
// each image is checked against what is left before it is allocated, so that a file of many
// images cannot exhaust memory either.
class ImageBudget {
 public:
  explicit ImageBudget(const Source& src) : src_(src) {}
  void take(Index width, Index height, int channels, std::size_t elem_bytes);
  const Source& source() const { return src_; }

 private:
  Source src_;  // its limit_bytes is what is left
};

// The destination of an encoder, for error messages ("encode_image" or "write_image" + path).
struct Target {
  std::string_view op;
  std::string_view name;
};
[[noreturn]] void fail(ErrorCode code, const Target& dst, std::string_view reason);

// Reads bytes front to back; every read is checked against the end of the data.
class ByteReader {
 public:
  ByteReader(std::span<const std::byte> data, const Source& src) : data_(data), src_(src) {}

  std::size_t pos() const { return pos_; }
  std::size_t size() const { return data_.size(); }
  std::size_t remaining() const { return data_.size() - pos_; }
  bool at_end() const { return pos_ >= data_.size(); }
  const Source& source() const { return src_; }

  // The next n bytes; BadFormat "truncated <what>" when fewer remain.
  std::span<const std::byte> take(std::size_t n, std::string_view what) {
    if (n > remaining()) bad_format(src_, "truncated " + std::string(what));
    auto s = data_.subspan(pos_, n);
    pos_ += n;
    return s;
  }
  void seek(std::size_t pos, std::string_view what) {
    if (pos > data_.size()) bad_format(src_, "truncated " + std::string(what));
    pos_ = pos;
  }
  int peek() const { return at_end() ? -1 : int(data_[pos_]); }
  std::uint8_t u8(std::string_view what) { return std::uint8_t(take(1, what)[0]); }
  std::uint16_t u16le(std::string_view what) {
    auto b = take(2, what);
    return std::uint16_t(unsigned(b[0]) | unsigned(b[1]) << 8);
  }
  std::uint32_t u32le(std::string_view what) {
    auto b = take(4, what);
    return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
           std::uint32_t(b[3]) << 24;
  }
  std::int32_t s32le(std::string_view what) { return std::int32_t(u32le(what)); }

 private:
  std::span<const std::byte> data_;
  Source src_;
  std::size_t pos_ = 0;
};

// Appends little-endian integers to an output buffer (BMP headers).
void put_u16le(std::vector<std::byte>& out, std::uint32_t v);
void put_u32le(std::vector<std::byte>& out, std::uint32_t v);
void put_text(std::vector<std::byte>& out, std::string_view s);

// The u8 or u16 image an encoder was given; s16/f32 are Unsupported, naming `format`.
void check_encodable(const AnyImage& image, const Target& dst, std::string_view format,
                     bool allow_u16);

// Big-endian reads of a byte span at an offset the caller has checked.
inline std::uint32_t be32(const std::byte* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 |
         std::uint32_t(p[3]);
}
inline std::uint32_t le32(const std::byte* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}

// The colours of an image of at most 256 distinct colours, for the palette (indexed) writers:
// the palette (RGBA entries, in order of first appearance) and one index per pixel, row by
// row. Grey images give grey entries, RGB images opaque ones. nullopt when there are more
// than max_colours colours.
struct Palette {
  std::vector<std::array<std::uint8_t, 4>> colours;
  std::vector<std::uint8_t> indices;  // width × height
};
std::optional<Palette> exact_palette(const Image<u8>& image, int max_colours = 256);
[[noreturn]] void too_many_colours(const Target& dst, std::string_view format, int max_colours);

}  // namespace vc::io::detail
