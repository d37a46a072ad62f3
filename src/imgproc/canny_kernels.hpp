#pragma once
// Row kernels of Canny's banded path (canny_hwy.cpp) for one-channel derivatives bounded by
// |dx|, |dy| ≤ 16383, where the magnitude and OpenCV's fixed-point sector test all fit int32
// (|dx| · 13573 + (|dx| << 16) < 2^31). Integer operations only: equal to the scalar code.
#include <cstdint>

#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// m[x] = |a[x]| + |b[x]| (L1) or a[x]² + b[x]² (L2), x in [0, w).
void canny_magnitude_row_simd(const s16* a, const s16* b, std::int32_t* m, Index w, bool l2);

// Non-maximum suppression of one row into edge-map states (0 weak, 1 none, 2 strong):
// mp, ma, mn are the magnitude rows above, at and below, valid at x = -1 .. w; dx, dy the
// derivatives of this row. out[x] = 1 unless ma[x] > low and ma[x] is a maximum across the
// edge (tan 22.5° in Q15: > on one side, ≥ on the other, > both on diagonals), then
// 2 if ma[x] > high else 0.
void canny_nms_row_simd(const std::int32_t* mp, const std::int32_t* ma, const std::int32_t* mn,
                        const s16* dx, const s16* dy, u8* out, Index w, std::int32_t low,
                        std::int32_t high);

// The first x in [from, n) with row[x] == value, or n.
Index find_byte_simd(const u8* row, Index from, Index n, u8 value);

// out[x] = 255 where states[x] == 2 (an edge), else 0, x in [0, n).
void edges_from_states_simd(const u8* states, u8* out, Index n);

}  // namespace vc::imgproc::detail
