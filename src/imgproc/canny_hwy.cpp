// SIMD rows of Canny (see canny_kernels.hpp): magnitudes and the non-maximum suppression of a
// whole vector of pixels at once, every sector's comparison computed and the right one
// selected (no branches, so noisy images cost what clean ones do).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "canny_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <cstdlib>

#include "canny_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

constexpr std::int32_t kTg22 = std::int32_t(0.4142135623730950488016887242097 * (1 << 15) + 0.5);

void CannyMagnitudeRow(const s16* HWY_RESTRICT a, const s16* HWY_RESTRICT b,
                       std::int32_t* HWY_RESTRICT m, Index w, bool l2) {
  const hn::ScalableTag<std::int32_t> d32;
  const hn::Rebind<std::int16_t, decltype(d32)> d16;
  const Index L = Index(hn::Lanes(d32));
  Index x = 0;
  for (; x + L <= w; x += L) {
    const auto u = hn::PromoteTo(d32, hn::LoadU(d16, a + x));
    const auto v = hn::PromoteTo(d32, hn::LoadU(d16, b + x));
    hn::StoreU(l2 ? hn::Add(hn::Mul(u, u), hn::Mul(v, v)) : hn::Add(hn::Abs(u), hn::Abs(v)), d32,
               m + x);
  }
  for (; x < w; ++x) {
    const std::int32_t u = a[x], v = b[x];
    m[x] = l2 ? u * u + v * v : std::abs(u) + std::abs(v);
  }
}

void CannyNmsRow(const std::int32_t* HWY_RESTRICT mp, const std::int32_t* HWY_RESTRICT ma,
                 const std::int32_t* HWY_RESTRICT mn, const s16* HWY_RESTRICT dx,
                 const s16* HWY_RESTRICT dy, u8* HWY_RESTRICT out, Index w, std::int32_t low,
                 std::int32_t high) {
  const hn::ScalableTag<std::int32_t> d32;
  const hn::Rebind<std::int16_t, decltype(d32)> d16;
  const hn::Rebind<std::uint8_t, decltype(d32)> d8;
  const Index L = Index(hn::Lanes(d32));
  const auto vlow = hn::Set(d32, low), vhigh = hn::Set(d32, high);
  const auto tg22 = hn::Set(d32, kTg22);
  const auto none = hn::Set(d32, 1), edge = hn::Set(d32, 2), zero = hn::Zero(d32);
  // (Highway 1.0.3 has no integer Ge on x86: a >= b is written Not(a < b).)
  Index x = 0;
  for (; x + L <= w; x += L) {
    const auto xs = hn::PromoteTo(d32, hn::LoadU(d16, dx + x));
    const auto ys = hn::PromoteTo(d32, hn::LoadU(d16, dy + x));
    const auto m = hn::LoadU(d32, ma + x);
    const auto ax = hn::Abs(xs);
    const auto ay = hn::ShiftLeft<15>(hn::Abs(ys));
    const auto tg22x = hn::Mul(ax, tg22);
    const auto tg67x = hn::Add(tg22x, hn::ShiftLeft<16>(ax));
    const auto horizontal = hn::Lt(ay, tg22x);
    const auto vertical = hn::Gt(ay, tg67x);
    const auto keep_h = hn::And(hn::Gt(m, hn::LoadU(d32, ma + x - 1)),
                                hn::Not(hn::Lt(m, hn::LoadU(d32, ma + x + 1))));
    const auto keep_v =
        hn::And(hn::Gt(m, hn::LoadU(d32, mp + x)), hn::Not(hn::Lt(m, hn::LoadU(d32, mn + x))));
    // Diagonal: s = -1 when dx and dy have opposite signs: compare mp[x - s] and mn[x + s].
    const auto opposite = hn::Lt(hn::Xor(xs, ys), zero);
    const auto before =
        hn::IfThenElse(opposite, hn::LoadU(d32, mp + x + 1), hn::LoadU(d32, mp + x - 1));
    const auto after =
        hn::IfThenElse(opposite, hn::LoadU(d32, mn + x - 1), hn::LoadU(d32, mn + x + 1));
    const auto keep_d = hn::And(hn::Gt(m, before), hn::Gt(m, after));
    auto keep = hn::IfThenElse(
        horizontal, hn::VecFromMask(d32, keep_h),
        hn::IfThenElse(vertical, hn::VecFromMask(d32, keep_v), hn::VecFromMask(d32, keep_d)));
    const auto kept = hn::And(hn::MaskFromVec(keep), hn::Gt(m, vlow));
    const auto state = hn::IfThenElse(kept, hn::IfThenElseZero(hn::Gt(m, vhigh), edge), none);
    hn::StoreU(hn::DemoteTo(d8, state), d8, out + x);
  }
  for (; x < w; ++x) {
    const std::int32_t m = ma[x];
    out[x] = 1;
    if (m <= low) continue;
    const std::int32_t xs = dx[x], ys = dy[x];
    const std::int32_t ax = std::abs(xs), ay = std::abs(ys) << 15;
    const std::int32_t tg22x = ax * kTg22, tg67x = tg22x + (ax << 16);
    bool keep;
    if (ay < tg22x) {
      keep = m > ma[x - 1] && m >= ma[x + 1];
    } else if (ay > tg67x) {
      keep = m > mp[x] && m >= mn[x];
    } else {
      const Index s = (xs ^ ys) < 0 ? -1 : 1;
      keep = m > mp[x - s] && m > mn[x + s];
    }
    if (keep) out[x] = m > high ? 2 : 0;
  }
}

Index FindByte(const u8* HWY_RESTRICT row, Index from, Index n, u8 value) {
  const hn::ScalableTag<std::uint8_t> d;
  const Index L = Index(hn::Lanes(d));
  const auto v = hn::Set(d, value);
  Index x = from;
  for (; x + L <= n; x += L) {
    const intptr_t k = hn::FindFirstTrue(d, hn::Eq(hn::LoadU(d, row + x), v));
    if (k >= 0) return x + Index(k);
  }
  for (; x < n; ++x)
    if (row[x] == value) return x;
  return n;
}

void EdgesFromStates(const u8* HWY_RESTRICT states, u8* HWY_RESTRICT out, Index n) {
  const hn::ScalableTag<std::uint8_t> d;
  const Index L = Index(hn::Lanes(d));
  const auto edge = hn::Set(d, 2);
  Index x = 0;
  for (; x + L <= n; x += L)
    hn::StoreU(hn::VecFromMask(d, hn::Eq(hn::LoadU(d, states + x), edge)), d, out + x);
  for (; x < n; ++x) out[x] = states[x] == 2 ? 255 : 0;
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(CannyMagnitudeRow);
HWY_EXPORT(CannyNmsRow);
HWY_EXPORT(FindByte);
HWY_EXPORT(EdgesFromStates);
Index find_byte_simd(const u8* row, Index from, Index n, u8 value) {
  return HWY_DYNAMIC_DISPATCH(FindByte)(row, from, n, value);
}
void edges_from_states_simd(const u8* states, u8* out, Index n) {
  HWY_DYNAMIC_DISPATCH(EdgesFromStates)(states, out, n);
}
void canny_magnitude_row_simd(const s16* a, const s16* b, std::int32_t* m, Index w, bool l2) {
  HWY_DYNAMIC_DISPATCH(CannyMagnitudeRow)(a, b, m, w, l2);
}
void canny_nms_row_simd(const std::int32_t* mp, const std::int32_t* ma, const std::int32_t* mn,
                        const s16* dx, const s16* dy, u8* out, Index w, std::int32_t low,
                        std::int32_t high) {
  HWY_DYNAMIC_DISPATCH(CannyNmsRow)(mp, ma, mn, dx, dy, out, w, low, high);
}
}  // namespace vc::imgproc::detail
#endif
