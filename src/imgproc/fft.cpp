// Radix-2 FFT: bit-reversal permutation, then log2(N) butterfly stages with twiddles from a
// table computed once per call (cos/sin of 2πk/N directly, not by recurrence, for accuracy).
#include "vc/imgproc/fft.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "vc/core/error.hpp"

namespace vc::imgproc {

Index next_pow2(Index n) {
  check_arg(n >= 1 && n <= (Index(1) << 30), "next_pow2", "n", "must be in [1, 2^30]");
  Index p = 1;
  while (p < n) p <<= 1;
  return p;
}

namespace {
void fft_with_table(Complex* a, Index n, const Complex* tw, Index stride) {
  for (Index i = 1, j = 0; i < n; ++i) {
    Index bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j |= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (Index len = 2; len <= n; len <<= 1) {
    const Index half = len / 2, step = (n / len) * stride;
    for (Index i = 0; i < n; i += len)
      for (Index k = 0; k < half; ++k) {
        const Complex w = tw[k * step];
        const Complex u = a[i + k], v = a[i + k + half] * w;
        a[i + k] = u + v;
        a[i + k + half] = u - v;
      }
  }
}

std::vector<Complex> twiddles(Index n, bool inverse) {
  std::vector<Complex> tw(static_cast<std::size_t>(n / 2 + 1));
  const double sign = inverse ? 1.0 : -1.0;
  for (Index k = 0; k <= n / 2; ++k) {
    const double a = 2 * std::numbers::pi * double(k) / double(n);
    tw[std::size_t(k)] = Complex(std::cos(a), sign * std::sin(a));
  }
  return tw;
}

void check_pow2(Index n, const char* op, const char* arg) {
  check_arg(n >= 1 && (n & (n - 1)) == 0, op, arg, "size must be a power of two");
}
}  // namespace

void fft(std::span<Complex> data, bool inverse) {
  const Index n = Index(data.size());
  check_pow2(n, "fft", "data");
  const auto tw = twiddles(n, inverse);
  fft_with_table(data.data(), n, tw.data(), 1);
}

void fft_2d(std::span<Complex> data, Index width, Index height, bool inverse) {
  check_pow2(width, "fft_2d", "width");
  check_pow2(height, "fft_2d", "height");
  check_arg(Index(data.size()) == width * height, "fft_2d", "data", "must hold width × height");
  const auto twx = twiddles(width, inverse);
  for (Index y = 0; y < height; ++y) fft_with_table(data.data() + y * width, width, twx.data(), 1);
  const auto twy = width == height ? twx : twiddles(height, inverse);
  std::vector<Complex> col(static_cast<std::size_t>(height));
  for (Index x = 0; x < width; ++x) {
    for (Index y = 0; y < height; ++y) col[std::size_t(y)] = data[std::size_t(y * width + x)];
    fft_with_table(col.data(), height, twy.data(), 1);
    for (Index y = 0; y < height; ++y) data[std::size_t(y * width + x)] = col[std::size_t(y)];
  }
}

}  // namespace vc::imgproc
