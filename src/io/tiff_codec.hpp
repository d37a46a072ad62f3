#pragma once
// TIFF through libtiff (see tiff_codec.cpp).

#include <cstddef>
#include <span>
#include <vector>

#include "codec_common.hpp"

namespace vc::io::detail {

bool is_tiff(std::span<const std::byte> head);
ImageInfo tiff_info(std::span<const std::byte> data, const Source& src);
// The first page, or every page.
std::vector<AnyImage> decode_tiff(std::span<const std::byte> data, const Source& src, bool all);
std::vector<std::byte> encode_tiff(std::span<const AnyImage> pages, const WriteOptions& options,
                                   const Target& dst);

}  // namespace vc::io::detail
