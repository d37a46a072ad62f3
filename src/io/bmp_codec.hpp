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

// An ICO/CUR entry stored as a DIB: BITMAPINFOHEADER, palette, colour rows (the header's
// height counts them twice, for the 1-bit AND mask that follows), returned as RGBA. Alpha is
// the fourth byte of a 32-bit entry, else (or when that is all zero) the AND mask.
Image<u8> decode_ico_dib(std::span<const std::byte> dib, ImageBudget& budget);
// A 32-bit BGRA DIB with its AND mask (transparent where alpha is 0), for an RGBA image.
std::vector<std::byte> encode_ico_dib(const Image<u8>& rgba);

}  // namespace vc::io::detail
