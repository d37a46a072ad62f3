#pragma once
// WebP (see webp_codec.cpp).

#include <cstddef>
#include <span>
#include <vector>

#include "codec_common.hpp"

namespace vc::io::detail {

bool is_webp(std::span<const std::byte> head);
ImageInfo webp_info(std::span<const std::byte> data, const Source& src);
// The first image, or every image of the file.
std::vector<AnyImage> decode_webp(std::span<const std::byte> data, const Source& src, bool all);
std::vector<std::byte> encode_webp(std::span<const AnyImage> images, const WriteOptions& options,
                                   const Target& dst);

}  // namespace vc::io::detail
