#pragma once
// GIF through giflib (see gif_codec.cpp).

#include <cstddef>
#include <span>
#include <vector>

#include "codec_common.hpp"

namespace vc::io::detail {

bool is_gif(std::span<const std::byte> head);
ImageInfo gif_info(std::span<const std::byte> data, const Source& src);
// The first frame, or every frame, each as shown on the canvas.
std::vector<AnyImage> decode_gif(std::span<const std::byte> data, const Source& src, bool all);
std::vector<std::byte> encode_gif(std::span<const AnyImage> frames, const WriteOptions& options,
                                  const Target& dst);

}  // namespace vc::io::detail
