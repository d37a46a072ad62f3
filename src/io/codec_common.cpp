#include "codec_common.hpp"

#include <string>

#include "vc/core/limits.hpp"

namespace vc::io::detail {

std::string file_subject(std::string_view name) { return "file '" + std::string(name) + "'"; }

void fail(ErrorCode code, const Source& src, std::string_view reason) {
  throw Error(code, src.op, file_subject(src.name), reason);
}

void fail(ErrorCode code, const Target& dst, std::string_view reason) {
  throw Error(code, dst.op, dst.name.empty() ? std::string() : file_subject(dst.name), reason);
}

void check_image_size(const Source& src, Index width, Index height, int channels,
                      std::size_t elem_bytes) {
  if (width <= 0 || height <= 0)
    bad_format(src, "image size " + std::to_string(width) + "x" + std::to_string(height) +
                        " is empty or negative");
  checked_image_bytes(src.op, file_subject(src.name), width, height, channels, elem_bytes,
                      src.limit_bytes);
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
