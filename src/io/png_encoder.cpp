// The PNG encoder (png_codec.hpp): rows filtered (png_filter.hpp) and deflated in segments
// of about 256 KiB on all threads (zlib_parallel.hpp), each segment one IDAT chunk.
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "png_codec.hpp"
#include "png_filter.hpp"
#include "zlib_parallel.hpp"

namespace vc::io::detail {
namespace {

constexpr std::size_t kSegmentBytes = std::size_t(1) << 18;
constexpr std::size_t kPad = 16;  // zero bytes before each row copy: the filters' "left of x"

void put32(std::vector<std::byte>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(std::byte(v >> s));
}

// Appends a chunk (length, type, data, CRC over type and data); data given in pieces.
void append_chunk(std::vector<std::byte>& out, const char* type,
                  std::initializer_list<std::span<const std::uint8_t>> pieces) {
  std::size_t n = 0;
  for (const auto& p : pieces) n += p.size();
  put32(out, std::uint32_t(n));
  const auto* t = reinterpret_cast<const std::uint8_t*>(type);
  uLong crc = crc32_z(0, t, 4);
  for (int i = 0; i < 4; ++i) out.push_back(std::byte(t[i]));
  for (const auto& p : pieces) {
    crc = crc32_z(crc, p.data(), p.size());
    const auto* b = reinterpret_cast<const std::byte*>(p.data());
    out.insert(out.end(), b, b + p.size());
  }
  put32(out, std::uint32_t(crc));
}

// Row y of the image as the file's bytes (16-bit samples big-endian) at dst.
template <class T>
void file_row(const Image<T>& img, Index y, std::uint8_t* dst) {
  const std::size_t n = std::size_t(img.row_elements());
  const T* src = img.row(y);
  if constexpr (sizeof(T) == 1) {
    std::memcpy(dst, src, n);
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      dst[2 * i] = std::uint8_t(src[i] >> 8);
      dst[2 * i + 1] = std::uint8_t(src[i] & 0xFF);
    }
  }
}

template <class T>
std::vector<DeflatedSegment> deflate_image(const Image<T>& img, int level) {
  const std::size_t bpp = std::size_t(img.channels()) * sizeof(T);
  const std::size_t rb = std::size_t(img.width()) * bpp, line = rb + 1;
  const Index h = img.height();
  const Index rows = Index(std::max<std::size_t>(1, kSegmentBytes / line));
  const std::size_t count = std::size_t((h + rows - 1) / rows);
  DeflateSettings s;
  s.level = level;
  s.strategy = level == 1 ? Z_RLE : Z_DEFAULT_STRATEGY;
  s.dictionary = level >= 2;  // run-length matches reach back one byte: no dictionary needed
  const PngFilterChoice choice = level == 0 ? PngFilterChoice::None : PngFilterChoice::Adaptive;
  // The rows before a segment whose filtered bytes make its dictionary.
  const Index dict_rows = s.dictionary ? Index((32768 + line - 1) / line) : 0;
  return deflate_segments(count, s, [&](std::size_t i, std::vector<std::uint8_t>& buf) {
    const Index y0 = Index(i) * rows, y1 = std::min(h, y0 + rows);
    const Index yd = std::max<Index>(0, y0 - dict_rows);
    buf.resize(std::size_t(y1 - yd) * line);
    // Two padded row copies, the current and the one above (zeros above the first row).
    thread_local std::vector<std::uint8_t> rows_buf;
    rows_buf.assign(2 * (kPad + rb), 0);
    std::uint8_t* cur = rows_buf.data() + kPad;
    std::uint8_t* prev = cur + rb + kPad;
    if (yd > 0) file_row(img, yd - 1, prev);
    for (Index y = yd; y < y1; ++y) {
      file_row(img, y, cur);
      filter_png_row(cur, prev, rb, int(bpp), choice, buf.data() + std::size_t(y - yd) * line);
      std::swap(cur, prev);
    }
    return std::size_t(y0 - yd) * line;
  });
}

}  // namespace

int png_level(const WriteOptions& options, const Target& dst) {
  if (options.png_compression > 9)
    fail(ErrorCode::InvalidArgument, dst, "PNG compression level must be in 0..9");
  return options.png_compression < 0 ? 1 : options.png_compression;
}

std::vector<std::byte> encode_png(const AnyImage& image, const WriteOptions& options,
                                  const Target& dst) {
  check_encodable(image, dst, "PNG", true);
  const int level = png_level(options, dst);
  if (image.width() > 0x7fffffff || image.height() > 0x7fffffff)
    fail(ErrorCode::Unsupported, dst, "PNG width and height must be below 2^31");
  if (options.indexed) return encode_png_indexed(image, options, dst);
  const std::vector<DeflatedSegment> segments =
      image.visit([&](const auto& img) -> std::vector<DeflatedSegment> {
        using T = typename std::remove_cvref_t<decltype(img)>::value_type;
        if constexpr (std::is_same_v<T, u8> || std::is_same_v<T, u16>)
          return deflate_image(img, level);
        else
          fail(ErrorCode::Unsupported, dst, "PNG holds 8- and 16-bit samples only");
      });

  static constexpr std::uint8_t color_types[5] = {0, 0, 4, 2, 6};  // grey, grey+alpha, RGB, RGBA
  std::uint8_t ihdr[13] = {};
  for (int k = 0; k < 4; ++k) {
    ihdr[k] = std::uint8_t(std::uint32_t(image.width()) >> (24 - 8 * k));
    ihdr[4 + k] = std::uint8_t(std::uint32_t(image.height()) >> (24 - 8 * k));
  }
  ihdr[8] = image.depth() == Depth::U16 ? 16 : 8;
  ihdr[9] = color_types[image.channels()];  // compression, filter method, interlace: 0

  std::size_t total = 8 + 25 + 12 + 6;
  for (const auto& s : segments) total += s.bytes.size() + 12;
  std::vector<std::byte> out;
  out.reserve(total);
  static constexpr std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  for (std::uint8_t b : signature) out.push_back(std::byte(b));
  append_chunk(out, "IHDR", {std::span<const std::uint8_t>(ihdr)});
  const auto header = zlib_header(level);
  const std::uint32_t adler = combined_adler(segments);
  const std::uint8_t trailer[4] = {std::uint8_t(adler >> 24), std::uint8_t(adler >> 16),
                                   std::uint8_t(adler >> 8), std::uint8_t(adler)};
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const bool first = i == 0, last = i + 1 == segments.size();
    append_chunk(out, "IDAT",
                 {std::span<const std::uint8_t>(header.data(), first ? 2 : 0),
                  std::span<const std::uint8_t>(segments[i].bytes),
                  std::span<const std::uint8_t>(trailer, last ? 4 : 0)});
  }
  append_chunk(out, "IEND", {});
  return out;
}

}  // namespace vc::io::detail
