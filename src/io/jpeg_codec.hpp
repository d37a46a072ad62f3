#pragma once
// JPEG codec (see jpeg_codec.cpp).

#include <cstddef>
#include <span>
#include <vector>

#include "codec_common.hpp"

namespace vc::io::detail {

bool is_jpeg(std::span<const std::byte> head);
ImageInfo jpeg_info(std::span<const std::byte> data, const Source& src);
AnyImage decode_jpeg(std::span<const std::byte> data, const Source& src);
std::vector<std::byte> encode_jpeg(const AnyImage& image, const WriteOptions& options,
                                   const Target& dst);

}  // namespace vc::io::detail
