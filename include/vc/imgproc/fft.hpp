#pragma once
// The fast Fourier transform (radix-2 Cooley–Tukey, iterative, in place) and 2D transforms on
// row-major arrays; what the FFT paths of correlate() and match_template() use for large
// kernels and templates (overlap-save on fixed tiles, so memory stays bounded).
//   forward: X[k] = Σ_n x[n] · exp(-2πi·kn/N);  inverse: x[n] = Σ_k X[k] · exp(+2πi·kn/N)
// The inverse is not divided by N (callers scale once). Sizes must be powers of two.
// Source: Cooley & Tukey, "An algorithm for the machine calculation of complex Fourier
// series", Math. Comp. 19 (1965).

#include <complex>
#include <span>

#include "vc/core/pixel.hpp"

namespace vc::imgproc {

using Complex = std::complex<double>;

// Smallest power of two ≥ n (n ≥ 1, at most 2^30).
Index next_pow2(Index n);

void fft(std::span<Complex> data, bool inverse = false);
// data is height rows of width values (both powers of two): rows, then columns.
void fft_2d(std::span<Complex> data, Index width, Index height, bool inverse = false);

}  // namespace vc::imgproc
