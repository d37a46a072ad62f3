#pragma once
// Row kernels of the u8 box filter's fast path (box_hwy.cpp, Highway dynamic dispatch); the
// plan and the border handling live in box.cpp. Integer arithmetic only, so SIMD == scalar.
#include <cstdint>

#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// Column sums of a u8 window, kept in u16 (the caller ensures kh · 255 ≤ 65535):
// col[i] += add[i] - sub[i] for i in [0, n); sub == nullptr means col[i] += add[i].
void box_col_update_simd(std::uint16_t* col, const u8* add, const u8* sub, Index n);

// Horizontal window sums of the column sums and the scaling to u8:
//   s = Σ_{t<kw} col[i + t·step],   out[i] = min(255, (s · mul + bias) >> shift)
// for i in [0, n); col holds n + (kw - 1)·step elements. The caller checked that this equals
// the reference's rounding for every reachable s (s · mul + bias < 2^31).
void box_row_u8_simd(const std::uint16_t* col, u8* out, Index n, Index step, Index kw,
                     std::uint32_t mul, std::uint32_t bias, int shift);

}  // namespace vc::imgproc::detail
