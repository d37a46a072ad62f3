#pragma once
// The JPEG pipeline of the compression chapter, step by step, as a readable baseline encoder
// (ITU-T T.81, JFIF): RGB → YCbCr, 4:2:0 chroma subsampling, level shift, the 8×8 DCT,
// quantisation with the Annex K tables scaled by libjpeg's quality rule, zig-zag order, the
// DC differences and the AC zero runs, and Huffman coding with the Annex K tables. Its files
// are baseline JPEGs any decoder reads (the tests decode them with libjpeg-turbo). Each stage
// is a function of its own, so that the course's pictures can show it.

#include <array>
#include <cstdint>
#include <vector>

#include "vc/core/image.hpp"

namespace vc::io::compression {

using Block = std::array<float, 64>;  // row-major 8 × 8

// The DCT-II of T.81 A.3.3: F(u, v) = ¼ C(u) C(v) Σx Σy f(x, y) cos((2x+1)uπ/16)
// cos((2y+1)vπ/16), C(0) = 1/√2, else 1. The reference is the double sum as written; the
// fast one is separable (rows, then columns, by the 8 × 8 cosine matrix).
Block dct8x8_reference(const Block& f);
Block dct8x8(const Block& f);
Block idct8x8(const Block& F);

// kZigzag[k]: the row-major index of the k-th coefficient in zig-zag order (T.81 figure A.6).
extern const std::array<int, 64> kZigzag;

// The quantisation table (row-major) of the luminance (chroma = false) or chrominance table of
// Annex K scaled by libjpeg's rule for quality 1..100: scale = 5000 / q below 50, else
// 200 − 2q; entry = (base · scale + 50) / 100, kept in 1..255.
std::array<int, 64> quant_table(bool chroma, int quality);

struct JpegStudyOptions {
  int quality = 75;       // 1..100
  bool subsample = true;  // 4:2:0 (libjpeg's default) or 4:4:4
};

// A baseline JFIF file of a grey (1 channel) or RGB (3) u8 image.
std::vector<std::uint8_t> jpeg_study_encode(ImageView<const u8> image,
                                            const JpegStudyOptions& options = {});

}  // namespace vc::io::compression
