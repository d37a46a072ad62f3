#pragma once
// ICO/CUR (see ico_codec.cpp).

#include <cstddef>
#include <span>
#include <vector>

#include "codec_common.hpp"

namespace vc::io::detail {

bool is_ico(std::span<const std::byte> head);
ImageInfo ico_info(std::span<const std::byte> data, const Source& src);
// The first image, or every image of the file.
std::vector<AnyImage> decode_ico(std::span<const std::byte> data, const Source& src, bool all);
std::vector<std::byte> encode_ico(std::span<const AnyImage> images, const WriteOptions& options,
                                  const Target& dst);

}  // namespace vc::io::detail
