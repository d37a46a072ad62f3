// SIMD mirror row of flip (flip_kernels.hpp): a vector of pixels loaded from the far end of
// the row, its lanes reversed, stored at the near end. Pixels of 1, 2, 4 or 8 bytes are one
// lane each; 3, 6 and 12-byte pixels (RGB of u8, u16, f32) are split into planes first.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "flip_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <cstring>

#include "flip_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Highway 1.0 has no 8-bit Reverse: reverse the 16-bit lanes, then swap their bytes.
template <class D, class V>
HWY_INLINE V ReverseLanes(D d, V v) {
  if constexpr (sizeof(hn::TFromD<D>) == 1) {
    const hn::Repartition<uint16_t, D> d16;
    const auto w = hn::Reverse(d16, hn::BitCast(d16, v));
    return hn::BitCast(d, hn::Or(hn::ShiftLeft<8>(w), hn::ShiftRight<8>(w)));
  } else {
    return hn::Reverse(d, v);
  }
}

// One lane per pixel.
template <class L>
Index MirrorLanes(const L* s, L* d, Index w) {
  const hn::ScalableTag<L> dl;
  const Index n = Index(hn::Lanes(dl));
  Index x = 0;
  for (; x + n <= w; x += n) hn::StoreU(ReverseLanes(dl, hn::LoadU(dl, s + w - x - n)), dl, d + x);
  return x;
}

// Three lanes per pixel.
template <class L>
Index MirrorPlanes3(const L* s, L* d, Index w) {
  const hn::ScalableTag<L> dl;
  const Index n = Index(hn::Lanes(dl));
  Index x = 0;
  for (; x + n <= w; x += n) {
    hn::Vec<decltype(dl)> a, b, c;
    hn::LoadInterleaved3(dl, s + 3 * (w - x - n), a, b, c);
    hn::StoreInterleaved3(ReverseLanes(dl, a), ReverseLanes(dl, b), ReverseLanes(dl, c), dl,
                          d + 3 * x);
  }
  return x;
}

void MirrorRow(const void* sv, void* dv, Index w, int pb) {
  const auto* s = static_cast<const unsigned char*>(sv);
  auto* d = static_cast<unsigned char*>(dv);
  Index x = 0;
#if HWY_TARGET != HWY_SCALAR
  switch (pb) {
    case 1:
      x = MirrorLanes<uint8_t>(s, d, w);
      break;
    case 2:
      x = MirrorLanes<uint16_t>(reinterpret_cast<const uint16_t*>(s),
                                reinterpret_cast<uint16_t*>(d), w);
      break;
    case 4:
      x = MirrorLanes<uint32_t>(reinterpret_cast<const uint32_t*>(s),
                                reinterpret_cast<uint32_t*>(d), w);
      break;
    case 8:
      x = MirrorLanes<uint64_t>(reinterpret_cast<const uint64_t*>(s),
                                reinterpret_cast<uint64_t*>(d), w);
      break;
    case 3:
      x = MirrorPlanes3<uint8_t>(s, d, w);
      break;
    case 6:
      x = MirrorPlanes3<uint16_t>(reinterpret_cast<const uint16_t*>(s),
                                  reinterpret_cast<uint16_t*>(d), w);
      break;
    case 12:
      x = MirrorPlanes3<uint32_t>(reinterpret_cast<const uint32_t*>(s),
                                  reinterpret_cast<uint32_t*>(d), w);
      break;
    default:
      break;
  }
#endif
  for (; x < w; ++x) std::memcpy(d + x * pb, s + (w - 1 - x) * pb, std::size_t(pb));
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(MirrorRow);
void mirror_row(const void* s, void* d, Index w, int pixel_bytes) {
  HWY_DYNAMIC_DISPATCH(MirrorRow)(s, d, w, pixel_bytes);
}
}  // namespace vc::imgproc::detail
#endif
