// SIMD batched FFT kernels (fft_kernels.hpp), compiled for every Highway target and chosen at
// run time. Each butterfly runs along a pair of rows, a vector of columns at a time, with the
// twiddle broadcast, and two radix-2 stages are done per pass over the rows (radix 4 in the
// memory traffic, radix 2 in the arithmetic); products and sums unfused and, per element, in
// the reference's order, so the results equal the reference's bits.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "fft_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "fft_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The butterflies, on vectors or on single doubles (the scalar tail), the same operations.
template <class V, class Ops>
HWY_INLINE void Dif(V& ar, V& ai, V& br, V& bi, V wr, V wi, bool mul, const Ops& o) {
  // (a, b) → (a + b, (a − b)·w)
  const V dr = o.sub(ar, br), di = o.sub(ai, bi);
  ar = o.add(ar, br);
  ai = o.add(ai, bi);
  br = mul ? o.sub(o.mul(dr, wr), o.mul(di, wi)) : dr;
  bi = mul ? o.add(o.mul(dr, wi), o.mul(di, wr)) : di;
}

template <class V, class Ops>
HWY_INLINE void Dit(V& ar, V& ai, V& br, V& bi, V wr, V wi, bool mul, const Ops& o) {
  // (a, b) → (a + b·w, a − b·w)
  const V tr = mul ? o.sub(o.mul(br, wr), o.mul(bi, wi)) : br;
  const V ti = mul ? o.add(o.mul(br, wi), o.mul(bi, wr)) : bi;
  br = o.sub(ar, tr);
  bi = o.sub(ai, ti);
  ar = o.add(ar, tr);
  ai = o.add(ai, ti);
}

struct VecOps {
  template <class V>
  V add(V a, V b) const {
    return hn::Add(a, b);
  }
  template <class V>
  V sub(V a, V b) const {
    return hn::Sub(a, b);
  }
  template <class V>
  V mul(V a, V b) const {
    return hn::Mul(a, b);
  }
};
struct ScalarOps {
  double add(double a, double b) const { return a + b; }
  double sub(double a, double b) const { return a - b; }
  double mul(double a, double b) const { return a * b; }
};

// Four rows r[0..3] (pointers into re and im), two butterfly stages fused: each element goes
// through exactly the operations of the two radix-2 stages of the reference, one load and one
// store per stage pair instead of per stage (the transforms are bound by L2 traffic).
// forward (DIF, stages h then h/2): (r0, r2; w0), (r1, r3; w1), then (r0, r1; w2), (r2, r3; w2).
// inverse (DIT, stages h then 2h): (r0, r1; w0), (r2, r3; w0), then (r0, r2; w1), (r1, r3; w2).
// mul0: w0 ≠ 1; mulb: the second stage's twiddle of its first butterfly (w2 forward, w1
// inverse) ≠ 1 — both false for k = 0 only, where the reference skips the product. The other
// twiddle never is 1.
template <bool kForward>
void Quad(double* const* rr, double* const* ri, Index width, const double* w, bool mul0,
          bool mulb) {
  const hn::ScalableTag<double> d;
  const Index lanes = Index(hn::Lanes(d));
  const VecOps vo;
  const auto w0r = hn::Set(d, w[0]), w0i = hn::Set(d, w[1]);
  const auto w1r = hn::Set(d, w[2]), w1i = hn::Set(d, w[3]);
  const auto w2r = hn::Set(d, w[4]), w2i = hn::Set(d, w[5]);
  Index x = 0;
  for (; x + lanes <= width; x += lanes) {
    auto a0 = hn::LoadU(d, rr[0] + x), b0 = hn::LoadU(d, ri[0] + x);
    auto a1 = hn::LoadU(d, rr[1] + x), b1 = hn::LoadU(d, ri[1] + x);
    auto a2 = hn::LoadU(d, rr[2] + x), b2 = hn::LoadU(d, ri[2] + x);
    auto a3 = hn::LoadU(d, rr[3] + x), b3 = hn::LoadU(d, ri[3] + x);
    if (kForward) {
      Dif(a0, b0, a2, b2, w0r, w0i, mul0, vo);
      Dif(a1, b1, a3, b3, w1r, w1i, true, vo);
      Dif(a0, b0, a1, b1, w2r, w2i, mulb, vo);
      Dif(a2, b2, a3, b3, w2r, w2i, mulb, vo);
    } else {
      Dit(a0, b0, a1, b1, w0r, w0i, mul0, vo);
      Dit(a2, b2, a3, b3, w0r, w0i, mul0, vo);
      Dit(a0, b0, a2, b2, w1r, w1i, mulb, vo);
      Dit(a1, b1, a3, b3, w2r, w2i, true, vo);
    }
    hn::StoreU(a0, d, rr[0] + x), hn::StoreU(b0, d, ri[0] + x);
    hn::StoreU(a1, d, rr[1] + x), hn::StoreU(b1, d, ri[1] + x);
    hn::StoreU(a2, d, rr[2] + x), hn::StoreU(b2, d, ri[2] + x);
    hn::StoreU(a3, d, rr[3] + x), hn::StoreU(b3, d, ri[3] + x);
  }
  const ScalarOps so;
  for (; x < width; ++x) {
    double a0 = rr[0][x], b0 = ri[0][x], a1 = rr[1][x], b1 = ri[1][x];
    double a2 = rr[2][x], b2 = ri[2][x], a3 = rr[3][x], b3 = ri[3][x];
    if (kForward) {
      Dif(a0, b0, a2, b2, w[0], w[1], mul0, so);
      Dif(a1, b1, a3, b3, w[2], w[3], true, so);
      Dif(a0, b0, a1, b1, w[4], w[5], mulb, so);
      Dif(a2, b2, a3, b3, w[4], w[5], mulb, so);
    } else {
      Dit(a0, b0, a1, b1, w[0], w[1], mul0, so);
      Dit(a2, b2, a3, b3, w[0], w[1], mul0, so);
      Dit(a0, b0, a2, b2, w[2], w[3], mulb, so);
      Dit(a1, b1, a3, b3, w[4], w[5], true, so);
    }
    rr[0][x] = a0, ri[0][x] = b0, rr[1][x] = a1, ri[1][x] = b1;
    rr[2][x] = a2, ri[2][x] = b2, rr[3][x] = a3, ri[3][x] = b3;
  }
}

// One radix-2 stage of half-size h where every twiddle is 1 (h = 1): sums and differences.
void PlainStage(double* re, double* im, Index stride, Index n, Index width) {
  const hn::ScalableTag<double> d;
  const Index lanes = Index(hn::Lanes(d));
  for (Index i = 0; i < n; i += 2) {
    double *ar = re + i * stride, *ai = im + i * stride;
    double *br = ar + stride, *bi = ai + stride;
    Index x = 0;
    for (; x + lanes <= width; x += lanes) {
      const auto a_r = hn::LoadU(d, ar + x), a_i = hn::LoadU(d, ai + x);
      const auto b_r = hn::LoadU(d, br + x), b_i = hn::LoadU(d, bi + x);
      hn::StoreU(hn::Add(a_r, b_r), d, ar + x);
      hn::StoreU(hn::Add(a_i, b_i), d, ai + x);
      hn::StoreU(hn::Sub(a_r, b_r), d, br + x);
      hn::StoreU(hn::Sub(a_i, b_i), d, bi + x);
    }
    for (; x < width; ++x) {
      const double dr = ar[x] - br[x], di = ai[x] - bi[x];
      ar[x] = ar[x] + br[x];
      ai[x] = ai[x] + bi[x];
      br[x] = dr;
      bi[x] = di;
    }
  }
}

void FftColumnsForward(double* HWY_RESTRICT re, double* HWY_RESTRICT im, Index stride, Index n,
                       Index width, const double* tw_re, const double* tw_im) {
  Index h = n / 2;
  for (; h >= 2; h /= 4) {
    const Index s = n / (2 * h);  // twiddle step of stage h; stage h/2 steps by 2s
    for (Index i = 0; i < n; i += 2 * h)
      for (Index k = 0; k < h / 2; ++k) {
        const double w[6] = {tw_re[k * s],           tw_im[k * s],     tw_re[(k + h / 2) * s],
                             tw_im[(k + h / 2) * s], tw_re[k * 2 * s], tw_im[k * 2 * s]};
        double* rr[4];
        double* ri[4];
        for (int q = 0; q < 4; ++q) {
          rr[q] = re + (i + k + q * (h / 2)) * stride;
          ri[q] = im + (i + k + q * (h / 2)) * stride;
        }
        Quad<true>(rr, ri, width, w, k != 0, k != 0);
      }
  }
  if (h == 1) PlainStage(re, im, stride, n, width);  // an odd number of stages: the last one
}

void FftColumnsInverse(double* HWY_RESTRICT re, double* HWY_RESTRICT im, Index stride, Index n,
                       Index width, const double* tw_re, const double* tw_im) {
  Index stages = 0;
  while ((Index(1) << stages) < n) ++stages;
  Index h = 1;
  if (stages % 2 == 1) {  // an odd number of stages: the first one alone
    PlainStage(re, im, stride, n, width);
    h = 2;
  }
  for (; h < n; h *= 4) {
    const Index s = n / (4 * h);  // twiddle step of stage 2h; stage h steps by 2s
    for (Index i = 0; i < n; i += 4 * h)
      for (Index k = 0; k < h; ++k) {
        // conj(w): the inverse turns the other way.
        const double w[6] = {tw_re[k * 2 * s], -tw_im[k * 2 * s],  tw_re[k * s],
                             -tw_im[k * s],    tw_re[(k + h) * s], -tw_im[(k + h) * s]};
        double* rr[4];
        double* ri[4];
        for (int q = 0; q < 4; ++q) {
          rr[q] = re + (i + k + q * h) * stride;
          ri[q] = im + (i + k + q * h) * stride;
        }
        Quad<false>(rr, ri, width, w, k != 0, k != 0);
      }
  }
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(FftColumnsForward);
HWY_EXPORT(FftColumnsInverse);

void fft_columns_forward(double* re, double* im, Index stride, Index n, Index width,
                         const double* tw_re, const double* tw_im) {
  HWY_DYNAMIC_DISPATCH(FftColumnsForward)(re, im, stride, n, width, tw_re, tw_im);
}
void fft_columns_inverse(double* re, double* im, Index stride, Index n, Index width,
                         const double* tw_re, const double* tw_im) {
  HWY_DYNAMIC_DISPATCH(FftColumnsInverse)(re, im, stride, n, width, tw_re, tw_im);
}
}  // namespace vc::imgproc::detail
#endif
