#pragma once
// The row kernels of the flat morphology engine (morph_rows_hwy.cpp, Highway dynamic
// dispatch): element-wise minimum or maximum of two or three rows. Everything else in the
// engine (window minima, van Herk / Gil–Werman, element rows) is made of these passes.
// Exact for every type (min and max only), so SIMD == the scalar loop bit for bit.
#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// out[i] = ext(a[i], b[i]) (or of a, b, c) for i in [0, n), ext = max when use_max, else min.
// out may be a (the same pointer), not a partial overlap.
template <PixelType T>
void row_extreme2(bool use_max, const T* a, const T* b, T* out, Index n);
template <PixelType T>
void row_extreme3(bool use_max, const T* a, const T* b, const T* c, T* out, Index n);

// Two rows of a 3 × 3 window extreme from four padded rows (o0 from p0..p2, o1 from p1..p3):
// o_r[i] = ext over rows and k in {0, 1, 2} of p[i + k·step]; the middle rows are shared.
// stream: non-temporal stores where the output rows are vector-aligned.
template <PixelType T>
void rows_extreme3x3_pair(bool use_max, const T* p0, const T* p1, const T* p2, const T* p3, T* o0,
                          T* o1, Index n, Index step, bool stream);

// The scalar loops, for the tests.
template <PixelType T>
void row_extreme2_reference(bool use_max, const T* a, const T* b, T* out, Index n);

}  // namespace vc::imgproc::detail
