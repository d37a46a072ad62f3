#pragma once
// Batched radix-2 FFT kernels (private to vc::imgproc): `width` independent transforms of
// length n (a power of two) at once, one per column of a split-complex array — re and im are
// n rows of doubles, `stride` doubles apart, and column x holds one transform. Every butterfly
// combines two whole rows, so it is the same few vector operations along the row for every
// column: no shuffles, no gathers, no bit-reversal pass.
//   forward (Gentleman–Sande, decimation in frequency): natural-order input, output in
//     bit-reversed order: row r holds X[bitrev(r)], X[k] = Σ_j x[j] · exp(−2πi·jk/n).
//   inverse (Cooley–Tukey, decimation in time): bit-reversed input (as forward leaves it),
//     natural-order output, x[j] = Σ_k X[k] · exp(+2πi·jk/n), not divided by n.
// So forward → pointwise product → inverse needs no permutation at all.
// tw_re/tw_im: exp(−2πi·k/n) for k in [0, n/2). The multiplies and adds are unfused and in
// the same order in the scalar reference and on every SIMD target, so all give equal bits.
// Sources: Cooley & Tukey (1965); Gentleman & Sande, "Fast Fourier transforms — for fun and
// profit", AFIPS (1966).
#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// The scalar references, written out as the maths.
inline void fft_columns_forward_reference(double* re, double* im, Index stride, Index n,
                                          Index width, const double* tw_re, const double* tw_im) {
  for (Index h = n / 2; h >= 1; h /= 2)
    for (Index i = 0; i < n; i += 2 * h)
      for (Index k = 0; k < h; ++k) {
        const double wr = tw_re[k * (n / (2 * h))], wi = tw_im[k * (n / (2 * h))];
        double *ar = re + (i + k) * stride, *ai = im + (i + k) * stride;
        double *br = ar + h * stride, *bi = ai + h * stride;
        for (Index x = 0; x < width; ++x) {
          // (a, b) → (a + b, (a − b)·w); w = 1 for k = 0, where the product is skipped.
          const double dr = ar[x] - br[x], di = ai[x] - bi[x];
          ar[x] = ar[x] + br[x];
          ai[x] = ai[x] + bi[x];
          br[x] = k == 0 ? dr : dr * wr - di * wi;
          bi[x] = k == 0 ? di : dr * wi + di * wr;
        }
      }
}

inline void fft_columns_inverse_reference(double* re, double* im, Index stride, Index n,
                                          Index width, const double* tw_re, const double* tw_im) {
  for (Index h = 1; h < n; h *= 2)
    for (Index i = 0; i < n; i += 2 * h)
      for (Index k = 0; k < h; ++k) {
        // conj(w): the inverse turns the other way.
        const double wr = tw_re[k * (n / (2 * h))], wi = -tw_im[k * (n / (2 * h))];
        double *ar = re + (i + k) * stride, *ai = im + (i + k) * stride;
        double *br = ar + h * stride, *bi = ai + h * stride;
        for (Index x = 0; x < width; ++x) {
          // (a, b) → (a + b·w, a − b·w)
          const double tr = k == 0 ? br[x] : br[x] * wr - bi[x] * wi;
          const double ti = k == 0 ? bi[x] : br[x] * wi + bi[x] * wr;
          br[x] = ar[x] - tr;
          bi[x] = ai[x] - ti;
          ar[x] = ar[x] + tr;
          ai[x] = ai[x] + ti;
        }
      }
}

// The same transforms by Highway SIMD along the rows (dynamic dispatch); equal bits.
void fft_columns_forward(double* re, double* im, Index stride, Index n, Index width,
                         const double* tw_re, const double* tw_im);
void fft_columns_inverse(double* re, double* im, Index stride, Index n, Index width,
                         const double* tw_re, const double* tw_im);

}  // namespace vc::imgproc::detail
