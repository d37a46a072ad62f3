#pragma once
// The file `viscomp compress -o` writes: a study codec's stream with what it holds, so that
// `--decode` gives back the file's bytes or the image. Layout (little-endian):
//   "VCZ1", method (0 rle, 1 huffman, 2 lzw), kind (0 bytes, 1 image); for an image its
//   width and height (u32 each), channels (u8, 1..4) and depth (u8: 0 u8, 1 u16, 2 s16,
//   3 f32); then the codec's stream. An image's bytes are its pixels row by row, channels
//   interleaved, each element in machine (little-endian) order.

#include <cstdint>
#include <span>
#include <vector>

#include "vc/core/any_image.hpp"
#include "vc/io/compression/study_codecs.hpp"

namespace vc::io::compression {

// The raw pixel bytes of an image, and back (the image must have w × h × c elements).
std::vector<std::uint8_t> pixel_bytes(const AnyImage& image);
AnyImage image_from_bytes(std::span<const std::uint8_t> bytes, Index width, Index height,
                          int channels, Depth depth);

std::vector<std::uint8_t> write_study_stream(Method m, std::span<const std::uint8_t> data,
                                             const AnyImage* image = nullptr);

struct StudyStream {
  Method method = Method::Rle;
  std::vector<std::uint8_t> bytes;  // decoded
  bool is_image = false;
  AnyImage image;  // when is_image
};
// Parses and decodes; vc::Error (BadFormat, LimitExceeded) naming "read_study_stream".
StudyStream read_study_stream(std::span<const std::uint8_t> file,
                              std::size_t max_bytes = kDefaultMaxBytes);

}  // namespace vc::io::compression
