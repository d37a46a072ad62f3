#include "jpeg_codec.hpp"

namespace vc::io::detail {

bool is_jpeg(std::span<const std::byte>) { return false; }
ImageInfo jpeg_info(std::span<const std::byte>, const Source& src) {
  fail(ErrorCode::Unsupported, src, "not implemented yet");
}
AnyImage decode_jpeg(std::span<const std::byte>, const Source& src) {
  fail(ErrorCode::Unsupported, src, "not implemented yet");
}
std::vector<std::byte> encode_jpeg(const AnyImage&, const WriteOptions&, const Target& dst) {
  fail(ErrorCode::Unsupported, dst, "not implemented yet");
}

}  // namespace vc::io::detail
