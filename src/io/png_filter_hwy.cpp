// PNG row filters (png_filter.hpp), the fast path: every filter of a vector of bytes at
// once, compiled for every Highway target and chosen at run time. The same bytes and the
// same choice as filter_png_row_reference, bit for bit.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "png_filter_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <cstdlib>

#include "png_filter.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::io::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using Byte = std::uint8_t;

int PaethScalar(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

Byte FilteredScalar(int f, const Byte* raw, const Byte* prev, std::size_t i, int bpp) {
  const int x = raw[i], a = raw[std::ptrdiff_t(i) - bpp], b = prev[i],
            c = prev[std::ptrdiff_t(i) - bpp];
  switch (f) {
    case 1:
      return Byte(x - a);
    case 2:
      return Byte(x - b);
    case 3:
      return Byte(x - (a + b) / 2);
    case 4:
      return Byte(x - PaethScalar(a, b, c));
    default:
      return Byte(x);
  }
}

#if HWY_TARGET != HWY_SCALAR
// |u - v| of u8 lanes (Highway 1.0.3 has no u8 AbsDiff): one of the saturated differences is 0.
template <class V>
HWY_INLINE V AbsDiffU8(V u, V v) {
  return hn::Or(hn::SaturatedSub(u, v), hn::SaturatedSub(v, u));
}

// x - floor((a + b) / 2): the rounded-up average minus the carry of the odd sums.
template <class D, class V>
HWY_INLINE V Average(D d, V x, V a, V b) {
  const V avg = hn::Sub(hn::AverageRound(a, b), hn::And(hn::Xor(a, b), hn::Set(d, 1)));
  return hn::Sub(x, avg);
}

// x - paeth(a, b, c) on u8 lanes: pa = |b - c|, pb = |a - c| and pc = |(b - c) + (a - c)|,
// which is pa + pb when b - c and a - c have the same sign and |pa - pb| otherwise. pa + pb
// saturates at 255; that changes no comparison, as then pc >= pa and pc >= pb anyway.
template <class D, class V>
HWY_INLINE V Paeth(D d, V x, V a, V b, V c) {
  const V pa = AbsDiffU8(b, c), pb = AbsDiffU8(a, c);
  const auto b_ge = hn::VecFromMask(d, hn::Eq(hn::Min(b, c), c));
  const auto a_ge = hn::VecFromMask(d, hn::Eq(hn::Min(a, c), c));
  const V pc = hn::IfThenElse(hn::Eq(b_ge, a_ge), hn::SaturatedAdd(pa, pb), AbsDiffU8(pa, pb));
  const auto le = [](V u, V v) { return hn::Eq(hn::Min(u, v), u); };
  const V pred =
      hn::IfThenElse(hn::And(le(pa, pb), le(pa, pc)), a, hn::IfThenElse(le(pb, pc), b, c));
  return hn::Sub(x, pred);
}

// |v| of each byte read as signed: min(v, 256 - v).
template <class D, class V>
HWY_INLINE V AbsSigned(D d, V v) {
  return hn::Min(v, hn::Sub(hn::Zero(d), v));
}
#endif

void FilterRow(const Byte* HWY_RESTRICT raw, const Byte* HWY_RESTRICT prev, std::size_t n, int bpp,
               PngFilterChoice choice, Byte* HWY_RESTRICT out) {
  std::size_t i = 0;
  int best = choice == PngFilterChoice::Adaptive ? 0 : int(choice);
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<Byte> d;
  const std::size_t lanes = hn::Lanes(d);
  const std::size_t vec_end = n / lanes * lanes;
#endif
  if (choice == PngFilterChoice::Adaptive) {
    unsigned long long sums[5] = {};
#if HWY_TARGET != HWY_SCALAR
    const hn::Repartition<std::uint64_t, decltype(d)> d64;
    auto s0 = hn::Zero(d64), s1 = s0, s2 = s0, s3 = s0, s4 = s0;
    for (; i < vec_end; i += lanes) {
      const auto x = hn::LoadU(d, raw + i), a = hn::LoadU(d, raw + i - bpp);
      const auto b = hn::LoadU(d, prev + i), c = hn::LoadU(d, prev + i - bpp);
      s0 = hn::Add(s0, hn::SumsOf8(AbsSigned(d, x)));
      s1 = hn::Add(s1, hn::SumsOf8(AbsSigned(d, hn::Sub(x, a))));
      s2 = hn::Add(s2, hn::SumsOf8(AbsSigned(d, hn::Sub(x, b))));
      s3 = hn::Add(s3, hn::SumsOf8(AbsSigned(d, Average(d, x, a, b))));
      s4 = hn::Add(s4, hn::SumsOf8(AbsSigned(d, Paeth(d, x, a, b, c))));
    }
    sums[0] = hn::GetLane(hn::SumOfLanes(d64, s0));
    sums[1] = hn::GetLane(hn::SumOfLanes(d64, s1));
    sums[2] = hn::GetLane(hn::SumOfLanes(d64, s2));
    sums[3] = hn::GetLane(hn::SumOfLanes(d64, s3));
    sums[4] = hn::GetLane(hn::SumOfLanes(d64, s4));
#endif
    for (; i < n; ++i)
      for (int f = 0; f < 5; ++f) {
        const int v = FilteredScalar(f, raw, prev, i, bpp);
        sums[f] += unsigned(v < 128 ? v : 256 - v);
      }
    for (int f = 1; f < 5; ++f)
      if (sums[f] < sums[best]) best = f;
  }
  out[0] = Byte(best);
  Byte* o = out + 1;
  i = 0;
#if HWY_TARGET != HWY_SCALAR
  for (; i < vec_end; i += lanes) {
    const auto x = hn::LoadU(d, raw + i), a = hn::LoadU(d, raw + i - bpp);
    const auto b = hn::LoadU(d, prev + i), c = hn::LoadU(d, prev + i - bpp);
    switch (best) {
      case 0:
        hn::StoreU(x, d, o + i);
        break;
      case 1:
        hn::StoreU(hn::Sub(x, a), d, o + i);
        break;
      case 2:
        hn::StoreU(hn::Sub(x, b), d, o + i);
        break;
      case 3:
        hn::StoreU(Average(d, x, a, b), d, o + i);
        break;
      default:
        hn::StoreU(Paeth(d, x, a, b, c), d, o + i);
        break;
    }
  }
#endif
  for (; i < n; ++i) o[i] = FilteredScalar(best, raw, prev, i, bpp);
}

}  // namespace vc::io::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::io::detail {
HWY_EXPORT(FilterRow);
void filter_png_row(const std::uint8_t* raw, const std::uint8_t* prev, std::size_t n, int bpp,
                    PngFilterChoice choice, std::uint8_t* out) {
  HWY_DYNAMIC_DISPATCH(FilterRow)(raw, prev, n, bpp, choice, out);
}
}  // namespace vc::io::detail
#endif
