#pragma once
// PNG: every bit depth and colour type on read (libspng, png_codec.cpp); u8/u16 with 1–4
// channels on write (png_encoder.cpp: our filters, zlib deflated in parallel; palette files
// through libspng). 16-bit samples
// are big-endian in the file and host-order in the image (libspng's SPNG_FMT_PNG converts;
// only SPNG_FMT_RAW keeps the file's byte order).

#include <cstddef>
#include <span>
#include <vector>

#include "codec_common.hpp"

namespace vc::io::detail {

bool is_png(std::span<const std::byte> head);
ImageInfo png_info(std::span<const std::byte> data, const Source& src);
AnyImage decode_png(std::span<const std::byte> data, const Source& src);
// Non-interlaced, one IHDR, IDAT chunks (one per deflate segment), IEND. Level 0: stored,
// no filter; 1: adaptive filters, zlib level 1 with run-length matches only (Z_RLE, as
// cv::imwrite's default); 2..9: adaptive filters, zlib at that level with its default
// strategy and each segment primed with the 32 KiB before it. The bytes do not depend on
// the thread count.
std::vector<std::byte> encode_png(const AnyImage& image, const WriteOptions& options,
                                  const Target& dst);
// A palette PNG (options.indexed, at most 256 colours) through libspng.
std::vector<std::byte> encode_png_indexed(const AnyImage& image, const WriteOptions& options,
                                          const Target& dst);
// The zlib level of options.png_compression (-1: 1); above 9 is InvalidArgument.
int png_level(const WriteOptions& options, const Target& dst);

}  // namespace vc::io::detail
