#pragma once
// The blend row of CLAHE with a SIMD path (clahe_hwy.cpp). Private to vc::imgproc.
#include <cstdint>

#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// n one-channel pixels of CLAHE's bilinear blend. pairs1 / pairs2 are the tables of the
// upper / lower tile row as pairs: entry p·256 + v = lut[max(p - 1, 0)][v] | lut[min(p,
// tiles_x - 1)][v] << 16 for p in 0..tiles_x, so pixel x (left pair index pidx[x] = p·256)
// gets both of its columns' values from one entry. With A, B from pairs1 and C, D from pairs2:
//   d = round_half_even((A (1 - xa) + B xa) (1 - ya) + (C (1 - xa) + D xa) ya), clamped to u8,
// each product and sum rounded to float in that order (as the scalar loop in clahe.cpp).
void clahe_blend_u8_row(const u8* s, const uint32_t* pairs1, const uint32_t* pairs2,
                        const int32_t* pidx, const float* xa, float ya, Index n, u8* d);

}  // namespace vc::imgproc::detail
