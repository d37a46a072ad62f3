#pragma once
// The row kernels of composite: scalar references that read like the formula, and the u8
// SIMD kernels (composite_hwy.cpp, Highway dynamic dispatch) held to them. Every kernel takes
// n RGBA pixels of a and b and writes n RGBA pixels of d (d may be a or b). Private to
// vc::imgproc.
#include <algorithm>
#include <cstdint>
#include <type_traits>

#include "vc/core/pixel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc::detail {

// One operator's factors: Fa = pa + qa·αB, Fb = pb + qb·αA (alphas in [0, 1]).
struct Factors {
  int pa, qa, pb, qb;
};

// x·f / M rounded to nearest, M = 255 or 65535 (odd, so there are no ties).
template <class T>
inline std::uint32_t mul_round(std::uint32_t x, std::uint32_t f) {
  constexpr std::uint64_t M = std::uint64_t(full_scale<T>());
  return std::uint32_t((std::uint64_t(x) * f + M / 2) / M);
}

// Premultiplied, integer types: d = min(M, round(a·Fa / M) + round(b·Fb / M)), as pixman's
// combiners.
template <class T>
void premultiplied_reference(const T* a, const T* b, T* d, Index n, Factors f) {
  constexpr std::uint32_t M = std::uint32_t(full_scale<T>());
  for (Index x = 0; x < n; ++x) {
    const std::uint32_t aa = a[4 * x + 3], ab = b[4 * x + 3];
    const std::uint32_t fa = std::uint32_t(f.pa * int(M) + f.qa * int(ab));
    const std::uint32_t fb = std::uint32_t(f.pb * int(M) + f.qb * int(aa));
    for (int c = 0; c < 4; ++c)
      d[4 * x + c] =
          T(std::min(M, mul_round<T>(a[4 * x + c], fa) + mul_round<T>(b[4 * x + c], fb)));
  }
}

// Premultiplied float: the formula, capped at 1 as pixman's float combiners are.
inline void premultiplied_float(const f32* a, const f32* b, f32* d, Index n, Factors f) {
  for (Index x = 0; x < n; ++x) {
    const float fa = float(f.pa) + float(f.qa) * b[4 * x + 3];
    const float fb = float(f.pb) + float(f.qb) * a[4 * x + 3];
    for (int c = 0; c < 4; ++c) d[4 * x + c] = std::min(1.f, a[4 * x + c] * fa + b[4 * x + c] * fb);
  }
}

// Straight alpha in float, rounded once: αR = αA·Fa + αB·Fb (at most 1), the colour
// min(M, cA·αA·Fa + cB·αB·Fb) / αR (0 where αR = 0) — or, with over_black, not divided: the
// result over black for a destination without alpha.
template <class T>
void straight_reference(const T* a, const T* b, T* d, Index n, Factors f, bool over_black) {
  constexpr float M = float(full_scale<T>());
  constexpr float inv = 1.f / M;
  for (Index x = 0; x < n; ++x) {
    const float aa = float(a[4 * x + 3]) * inv, ab = float(b[4 * x + 3]) * inv;
    const float wa = aa * (float(f.pa) + float(f.qa) * ab);  // αA·Fa
    const float wb = ab * (float(f.pb) + float(f.qb) * aa);  // αB·Fb
    const float ar = std::min(1.f, wa + wb);
    const float scale = over_black ? 1.f : (ar > 0 ? 1.f / ar : 0.f);
    for (int c = 0; c < 3; ++c) {
      const float p = std::min(M, float(a[4 * x + c]) * wa + float(b[4 * x + c]) * wb);
      const float v = std::min(M, p * scale);
      d[4 * x + c] = std::is_same_v<T, f32> ? T(v) : saturate<T>(v);
    }
    d[4 * x + 3] = std::is_same_v<T, f32> ? T(ar) : saturate<T>(ar * M);
  }
}

// The SIMD kernels, equal to premultiplied_reference<u8> and straight_reference<u8>.
void composite_premultiplied_u8(const u8* a, const u8* b, u8* d, Index n, Factors f);
void composite_straight_u8(const u8* a, const u8* b, u8* d, Index n, Factors f, bool over_black);

}  // namespace vc::imgproc::detail
