// SIMD batched FFT kernels (fft_kernels.hpp), compiled for every Highway target and chosen at
// run time. Each butterfly runs along a pair of rows, a vector of columns at a time, with the
// twiddle broadcast; products and sums unfused and in the reference's order (equal bits).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "fft_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "fft_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void FftColumnsForward(double* HWY_RESTRICT re, double* HWY_RESTRICT im, Index stride, Index n,
                       Index width, const double* tw_re, const double* tw_im) {
  const hn::ScalableTag<double> d;
  const Index lanes = Index(hn::Lanes(d));
  for (Index h = n / 2; h >= 1; h /= 2)
    for (Index i = 0; i < n; i += 2 * h)
      for (Index k = 0; k < h; ++k) {
        const double wr = tw_re[k * (n / (2 * h))], wi = tw_im[k * (n / (2 * h))];
        double *ar = re + (i + k) * stride, *ai = im + (i + k) * stride;
        double *br = ar + h * stride, *bi = ai + h * stride;
        const auto vwr = hn::Set(d, wr), vwi = hn::Set(d, wi);
        Index x = 0;
        if (k == 0) {
          for (; x + lanes <= width; x += lanes) {
            const auto a_r = hn::LoadU(d, ar + x), a_i = hn::LoadU(d, ai + x);
            const auto b_r = hn::LoadU(d, br + x), b_i = hn::LoadU(d, bi + x);
            hn::StoreU(hn::Add(a_r, b_r), d, ar + x);
            hn::StoreU(hn::Add(a_i, b_i), d, ai + x);
            hn::StoreU(hn::Sub(a_r, b_r), d, br + x);
            hn::StoreU(hn::Sub(a_i, b_i), d, bi + x);
          }
        } else {
          for (; x + lanes <= width; x += lanes) {
            const auto a_r = hn::LoadU(d, ar + x), a_i = hn::LoadU(d, ai + x);
            const auto b_r = hn::LoadU(d, br + x), b_i = hn::LoadU(d, bi + x);
            const auto dr = hn::Sub(a_r, b_r), di = hn::Sub(a_i, b_i);
            hn::StoreU(hn::Add(a_r, b_r), d, ar + x);
            hn::StoreU(hn::Add(a_i, b_i), d, ai + x);
            hn::StoreU(hn::Sub(hn::Mul(dr, vwr), hn::Mul(di, vwi)), d, br + x);
            hn::StoreU(hn::Add(hn::Mul(dr, vwi), hn::Mul(di, vwr)), d, bi + x);
          }
        }
        for (; x < width; ++x) {
          const double dr = ar[x] - br[x], di = ai[x] - bi[x];
          ar[x] = ar[x] + br[x];
          ai[x] = ai[x] + bi[x];
          br[x] = k == 0 ? dr : dr * wr - di * wi;
          bi[x] = k == 0 ? di : dr * wi + di * wr;
        }
      }
}

void FftColumnsInverse(double* HWY_RESTRICT re, double* HWY_RESTRICT im, Index stride, Index n,
                       Index width, const double* tw_re, const double* tw_im) {
  const hn::ScalableTag<double> d;
  const Index lanes = Index(hn::Lanes(d));
  for (Index h = 1; h < n; h *= 2)
    for (Index i = 0; i < n; i += 2 * h)
      for (Index k = 0; k < h; ++k) {
        const double wr = tw_re[k * (n / (2 * h))], wi = -tw_im[k * (n / (2 * h))];
        double *ar = re + (i + k) * stride, *ai = im + (i + k) * stride;
        double *br = ar + h * stride, *bi = ai + h * stride;
        const auto vwr = hn::Set(d, wr), vwi = hn::Set(d, wi);
        Index x = 0;
        if (k == 0) {
          for (; x + lanes <= width; x += lanes) {
            const auto a_r = hn::LoadU(d, ar + x), a_i = hn::LoadU(d, ai + x);
            const auto b_r = hn::LoadU(d, br + x), b_i = hn::LoadU(d, bi + x);
            hn::StoreU(hn::Sub(a_r, b_r), d, br + x);
            hn::StoreU(hn::Sub(a_i, b_i), d, bi + x);
            hn::StoreU(hn::Add(a_r, b_r), d, ar + x);
            hn::StoreU(hn::Add(a_i, b_i), d, ai + x);
          }
        } else {
          for (; x + lanes <= width; x += lanes) {
            const auto a_r = hn::LoadU(d, ar + x), a_i = hn::LoadU(d, ai + x);
            const auto b_r = hn::LoadU(d, br + x), b_i = hn::LoadU(d, bi + x);
            const auto tr = hn::Sub(hn::Mul(b_r, vwr), hn::Mul(b_i, vwi));
            const auto ti = hn::Add(hn::Mul(b_r, vwi), hn::Mul(b_i, vwr));
            hn::StoreU(hn::Sub(a_r, tr), d, br + x);
            hn::StoreU(hn::Sub(a_i, ti), d, bi + x);
            hn::StoreU(hn::Add(a_r, tr), d, ar + x);
            hn::StoreU(hn::Add(a_i, ti), d, ai + x);
          }
        }
        for (; x < width; ++x) {
          const double tr = k == 0 ? br[x] : br[x] * wr - bi[x] * wi;
          const double ti = k == 0 ? bi[x] : br[x] * wi + bi[x] * wr;
          br[x] = ar[x] - tr;
          bi[x] = ai[x] - ti;
          ar[x] = ar[x] + tr;
          ai[x] = ai[x] + ti;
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
