#pragma once
// PNG through libspng: every bit depth and colour type on read, u8/u16 with 1–4 channels on
// write. 16-bit samples are big-endian in the file and host-order in the image (libspng's
// SPNG_FMT_PNG converts; only SPNG_FMT_RAW keeps the file's byte order).

#include <cstddef>
#include <span>
#include <vector>

#include "codec_common.hpp"

namespace vc::io::detail {

bool is_png(std::span<const std::byte> head);
ImageInfo png_info(std::span<const std::byte> data, const Source& src);
AnyImage decode_png(std::span<const std::byte> data, const Source& src);
std::vector<std::byte> encode_png(const AnyImage& image, const WriteOptions& options,
                                  const Target& dst);

}  // namespace vc::io::detail
