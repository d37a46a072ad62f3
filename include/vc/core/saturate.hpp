#pragma once
// saturate<T>(v): v rounded to nearest (ties to even, as OpenCV's cvRound/saturate_cast)
// and clamped to T's range. NaN becomes 0 for integer types. Float to float is exact.

#include <cmath>
#include <limits>

#include "vc/core/pixel.hpp"

namespace vc {

template <PixelType T, class V>
constexpr T saturate(V v) {
  if constexpr (std::is_same_v<T, f32>) {
    return static_cast<f32>(v);
  } else if constexpr (std::is_floating_point_v<V>) {
    if (!(v == v)) return T(0);
    constexpr V lo = V(std::numeric_limits<T>::min());
    constexpr V hi = V(std::numeric_limits<T>::max());
    if (v <= lo) return std::numeric_limits<T>::min();
    if (v >= hi) return std::numeric_limits<T>::max();
    return static_cast<T>(std::nearbyint(v));
  } else {
    using W = long long;
    W w = static_cast<W>(v);
    if (w < W(std::numeric_limits<T>::min())) return std::numeric_limits<T>::min();
    if (w > W(std::numeric_limits<T>::max())) return std::numeric_limits<T>::max();
    return static_cast<T>(w);
  }
}

}  // namespace vc
