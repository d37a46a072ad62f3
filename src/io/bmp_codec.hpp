#pragma once
// BMP codec (see bmp_codec.cpp).

#include <cstddef>
#include <span>
#include <vector>

#include "codec_common.hpp"

namespace vc::io::detail {

bool is_bmp(std::span<const std::byte> head);
ImageInfo bmp_info(std::span<const std::byte> data, const Source& src);
AnyImage decode_bmp(std::span<const std::byte> data, const Source& src);
std::vector<std::byte> encode_bmp(const AnyImage& image, const WriteOptions& options,
                                  const Target& dst);

}  // namespace vc::io::detail
