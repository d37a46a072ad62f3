#pragma once
// PNM codec (see pnm_codec.cpp).

#include <cstddef>
#include <span>
#include <vector>

#include "codec_common.hpp"

namespace vc::io::detail {

bool is_pnm(std::span<const std::byte> head);
ImageInfo pnm_info(std::span<const std::byte> data, const Source& src);
AnyImage decode_pnm(std::span<const std::byte> data, const Source& src);
std::vector<std::byte> encode_pnm(const AnyImage& image, const WriteOptions& options,
                                  const Target& dst);

}  // namespace vc::io::detail

namespace vc::io::detail {
// Every image of a PNM stream, one after another.
std::vector<AnyImage> decode_pnm_all(std::span<const std::byte> data, const Source& src);
}  // namespace vc::io::detail
