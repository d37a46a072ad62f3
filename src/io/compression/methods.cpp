// The study codecs by name (study_codecs.hpp).
#include "vc/core/error.hpp"
#include "vc/io/compression/study_codecs.hpp"

namespace vc::io::compression {

bool parse_method(std::string_view name, Method& out) {
  for (Method m : {Method::Rle, Method::Huffman, Method::Lzw})
    if (method_name(m) == name) return out = m, true;
  return false;
}

std::string_view method_name(Method m) {
  switch (m) {
    case Method::Rle:
      return "rle";
    case Method::Huffman:
      return "huffman";
    case Method::Lzw:
      return "lzw";
  }
  return "?";
}

std::vector<std::uint8_t> encode(Method m, std::span<const std::uint8_t> data) {
  switch (m) {
    case Method::Rle:
      return rle_encode(data);
    case Method::Huffman:
      return huffman_encode(data);
    case Method::Lzw:
      return lzw_encode(data);
  }
  throw_invalid("encode", "method", "is not a study codec");
}

std::vector<std::uint8_t> decode(Method m, std::span<const std::uint8_t> stream,
                                 std::size_t max_bytes) {
  switch (m) {
    case Method::Rle:
      return rle_decode(stream, max_bytes);
    case Method::Huffman:
      return huffman_decode(stream, max_bytes);
    case Method::Lzw:
      return lzw_decode(stream, max_bytes);
  }
  throw_invalid("decode", "method", "is not a study codec");
}

}  // namespace vc::io::compression
