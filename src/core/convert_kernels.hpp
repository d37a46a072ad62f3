#pragma once
// Row kernels of convert() with SIMD paths (convert_hwy.cpp). Private to vc::core.
#include "vc/core/pixel.hpp"

namespace vc::detail {
void convert_u8_f32_row(const u8* src, f32* dst, Index n, float scale, float offset);
void convert_f32_u8_row(const f32* src, u8* dst, Index n, float scale, float offset);
}  // namespace vc::detail
