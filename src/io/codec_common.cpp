#include "codec_common.hpp"

#include <string>

#include "vc/core/limits.hpp"

namespace vc::io::detail {

std::string file_subject(std::string_view name) {
  return "file '" + std::string(name) + "'";
}

void fail(ErrorCode code, const Source& src, std::string_view reason) {
  throw Error(code, src.op, file_subject(src.name), reason);
}

void fail(ErrorCode code, const Target& dst, std::string_view reason) {
  throw Error(code, dst.op, dst.name.empty() ? std::string() : file_subject(dst.name), reason);
}

std::size_t check_image_size(const Source& src, Index width, Index height, int channels,
                             std::size_t elem_bytes) {
  if (width <= 0 || height <= 0)
    bad_format(src, "image size " + std::to_string(width) + "x" + std::to_string(height) +
                        " is empty or negative");
  return checked_image_bytes(src.op, file_subject(src.name), width, height, channels, elem_bytes,
                             src.limit_bytes);
}

void ImageBudget::take(Index width, Index height, int channels, std::size_t elem_bytes) {
  src_.limit_bytes -= check_image_size(src_, width, height, channels, elem_bytes);
}

std::optional<Palette> exact_palette(const Image<u8>& image, int max_colours) {
  const int ch = image.channels();
  Palette p;
  p.indices.resize(std::size_t(image.width()) * std::size_t(image.height()));
  // Open addressing on the packed RGBA value; 512 slots for at most 256 colours.
  std::array<std::uint32_t, 512> keys{};
  std::array<std::int16_t, 512> slots;
  slots.fill(-1);
  std::size_t i = 0;
  for (Index y = 0; y < image.height(); ++y) {
    const u8* row = image.row(y);
    for (Index x = 0; x < image.width(); ++x, ++i) {
      std::array<std::uint8_t, 4> c{};
      if (ch <= 2) {
        c = {row[x * ch], row[x * ch], row[x * ch], ch == 2 ? row[x * ch + 1] : u8(255)};
      } else {
        c = {row[x * ch], row[x * ch + 1], row[x * ch + 2], ch == 4 ? row[x * ch + 3] : u8(255)};
      }
      const std::uint32_t key = std::uint32_t(c[0]) | std::uint32_t(c[1]) << 8 |
                                std::uint32_t(c[2]) << 16 | std::uint32_t(c[3]) << 24;
      std::size_t h = (key * 2654435761u) >> 23;
      while (slots[h] >= 0 && keys[h] != key) h = (h + 1) & 511;
      if (slots[h] < 0) {
        if (int(p.colours.size()) == max_colours) return std::nullopt;
        slots[h] = std::int16_t(p.colours.size());
        keys[h] = key;
        p.colours.push_back(c);
      }
      p.indices[i] = std::uint8_t(slots[h]);
    }
  }
  return p;
}

void too_many_colours(const Target& dst, std::string_view format, int max_colours) {
  fail(ErrorCode::Unsupported, dst,
       std::string(format) + " palette holds at most " + std::to_string(max_colours) +
           " colours and the image has more; quantise it first (viscomp quantise, or "
           "convert --palette N)");
}

void put_u16le(std::vector<std::byte>& out, std::uint32_t v) {
  out.push_back(std::byte(v & 0xff));
  out.push_back(std::byte((v >> 8) & 0xff));
}

void put_u32le(std::vector<std::byte>& out, std::uint32_t v) {
  put_u16le(out, v & 0xffff);
  put_u16le(out, v >> 16);
}

void put_text(std::vector<std::byte>& out, std::string_view s) {
  for (char c : s) out.push_back(std::byte(c));
}

void check_encodable(const AnyImage& image, const Target& dst, std::string_view format,
                     bool allow_u16) {
  const Depth d = image.depth();
  if (!(d == Depth::U8 || (allow_u16 && d == Depth::U16)))
    fail(ErrorCode::Unsupported, dst,
         std::string(format) + " cannot hold " + std::string(to_string(d)) + " pixels (" +
             (allow_u16 ? "u8 or u16" : "u8 only") + "); convert the image first");
  if (image.empty()) fail(ErrorCode::InvalidArgument, dst, "the image is empty");
}

}  // namespace vc::io::detail
