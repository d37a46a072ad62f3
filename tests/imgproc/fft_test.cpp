// The fast FFT of the correlation paths (batched column kernels, fft_hwy.cpp; the real 2D
// transform, fft_real2d.cpp; FftCorrelator) held to the plain references: the SIMD kernels
// to their scalar references bit for bit on every Highway target; the scalar kernels to the
// complex radix-2 fft() (fft.hpp, which reads like the maths); the real 2D transform to
// fft_2d; FFT correlation to the direct sum.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "../support/hwy_targets.hpp"
#include "imgproc/fft_filter.hpp"
#include "imgproc/fft_kernels.hpp"
#include "imgproc/fft_real2d.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/fft.hpp"

namespace vc::imgproc {
namespace {

std::vector<double> random_values(std::size_t n, unsigned seed, double lo = -1, double hi = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(lo, hi);
  std::vector<double> v(n);
  for (double& x : v) x = d(rng);
  return v;
}

struct Twiddles {
  std::vector<double> re, im;
  explicit Twiddles(Index n) {
    for (Index k = 0; k < n / 2; ++k) {
      const double a = 2 * M_PI * double(k) / double(n);
      re.push_back(std::cos(a));
      im.push_back(-std::sin(a));
    }
  }
};

Index bit_reverse(Index k, Index n) {
  Index r = 0;
  for (Index b = 1; b < n; b <<= 1, k >>= 1) r = (r << 1) | (k & 1);
  return r;
}

// The SIMD column kernels (two stages fused per pass) equal the scalar references (one stage
// per pass) bit for bit (unfused products, the same operations per element) on every target, at
// widths around the vector sizes (tails), strides wider than the width (the padding is left alone),
// forward and inverse.
TEST(FftKernels, SimdEqualsReferenceOnEveryTarget) {
  vc::test::for_each_target([] {
    for (Index n : {2, 8, 16, 64, 128, 256})  // odd and even numbers of stages
      for (Index width : {1, 3, 8, 13, 40, 129}) {
        const Index stride = width + 5;
        const Twiddles tw(n);
        const auto re0 = random_values(std::size_t(n * stride), unsigned(n + width));
        const auto im0 = random_values(std::size_t(n * stride), unsigned(n * width + 1));
        for (bool inverse : {false, true}) {
          auto re_a = re0, im_a = im0, re_b = re0, im_b = im0;
          if (inverse) {
            detail::fft_columns_inverse_reference(re_a.data(), im_a.data(), stride, n, width,
                                                  tw.re.data(), tw.im.data());
            detail::fft_columns_inverse(re_b.data(), im_b.data(), stride, n, width, tw.re.data(),
                                        tw.im.data());
          } else {
            detail::fft_columns_forward_reference(re_a.data(), im_a.data(), stride, n, width,
                                                  tw.re.data(), tw.im.data());
            detail::fft_columns_forward(re_b.data(), im_b.data(), stride, n, width, tw.re.data(),
                                        tw.im.data());
          }
          ASSERT_EQ(re_a, re_b) << "n " << n << " width " << width << " inverse " << inverse;
          ASSERT_EQ(im_a, im_b) << "n " << n << " width " << width << " inverse " << inverse;
        }
      }
  });
}

// Column x of the forward kernel's output, read in bit-reversed row order, is fft() of column
// x; the inverse kernel on that output gives n times the input back in natural order. Both
// within double rounding: error ≲ log2(n) · ε · Σ|x| (inputs in [-1, 1], so 1e-12 · n).
TEST(FftKernels, ColumnsEqualComplexFft) {
  for (Index n : {2, 4, 32, 512}) {
    const Index width = 5, stride = 7;
    const Twiddles tw(n);
    auto re = random_values(std::size_t(n * stride), unsigned(n));
    auto im = random_values(std::size_t(n * stride), unsigned(n + 99));
    const auto re0 = re, im0 = im;
    detail::fft_columns_forward_reference(re.data(), im.data(), stride, n, width, tw.re.data(),
                                          tw.im.data());
    const double tol = 1e-12 * double(n);
    for (Index x = 0; x < width; ++x) {
      std::vector<Complex> col(static_cast<std::size_t>(n));
      for (Index j = 0; j < n; ++j)
        col[std::size_t(j)] = {re0[std::size_t(j * stride + x)], im0[std::size_t(j * stride + x)]};
      fft(col);
      for (Index k = 0; k < n; ++k) {
        const std::size_t r = std::size_t(bit_reverse(k, n) * stride + x);
        ASSERT_NEAR(re[r], col[std::size_t(k)].real(), tol) << n << " " << x << " " << k;
        ASSERT_NEAR(im[r], col[std::size_t(k)].imag(), tol) << n << " " << x << " " << k;
      }
    }
    detail::fft_columns_inverse_reference(re.data(), im.data(), stride, n, width, tw.re.data(),
                                          tw.im.data());
    for (Index j = 0; j < n; ++j)
      for (Index x = 0; x < width; ++x) {
        const std::size_t i = std::size_t(j * stride + x);
        ASSERT_NEAR(re[i], double(n) * re0[i], tol);
        ASSERT_NEAR(im[i], double(n) * im0[i], tol);
      }
  }
}

// The real 2D transform: forward of a real tile equals twice the complex fft_2d of it on the
// kept half (kv ≤ n/2), and inverse of forward is 2n² times the tile, on the columns asked
// for (odd counts included).
TEST(RealFft2d, EqualsComplexFft2d) {
  for (Index n : {16, 64, 128}) {
    const detail::RealFft2d f(n);
    detail::RealFft2d::Work w = f.make_work();
    const auto tile = random_values(std::size_t(n * n), unsigned(3 * n), 0, 255);
    std::vector<Complex> ref(tile.begin(), tile.end());
    fft_2d(ref, n, n);
    for (Index v = 0; v < n; ++v) f.load_row(w, v, tile.data() + v * n, 1, n);
    f.forward(w);
    const double tol = 1e-12 * 255 * double(n * n);
    for (Index ku = 0; ku < n; ++ku)
      for (Index kv = 0; kv <= n / 2; ++kv) {
        // fft_2d is row-major with u along a row: F(ku, kv) at index kv · n + ku.
        const Complex want = 2.0 * ref[std::size_t(kv * n + ku)];
        const Complex got = f.frequency(w, ku, kv);
        ASSERT_NEAR(got.real(), want.real(), tol) << n << " " << ku << " " << kv;
        ASSERT_NEAR(got.imag(), want.imag(), tol) << n << " " << ku << " " << kv;
      }
    for (Index cols : {n, n - 5, Index(1)}) {
      for (Index v = 0; v < n; ++v) f.load_row(w, v, tile.data() + v * n, 1, n);
      f.forward(w);
      f.inverse(w, cols);
      const double scale = 1.0 / (2.0 * double(n) * double(n));
      for (Index v = 0; v < n; ++v)
        for (Index u = 0; u < cols; ++u)
          ASSERT_NEAR(f.value(w, u, v, scale), tile[std::size_t(v * n + u)], 1e-9)
              << n << " " << cols << " " << u << " " << v;
    }
  }
}

// load_row reads every step-th value, zero past count; clear_rows zeroes whole rows: a tile
// loaded from an interleaved row with a short count transforms as the zero-padded tile.
TEST(RealFft2d, LoadRowStepAndCount) {
  const Index n = 16;
  const detail::RealFft2d f(n);
  detail::RealFft2d::Work a = f.make_work(), b = f.make_work();
  const auto src = random_values(std::size_t(3 * n * n), 7u, 0, 255);
  std::vector<double> plain(std::size_t(n * n), 0.0);
  for (Index v = 0; v < 11; ++v)
    for (Index u = 0; u < 9; ++u)
      plain[std::size_t(v * n + u)] = src[std::size_t(v * 3 * n + 3 * u + 1)];
  for (Index v = 0; v < n; ++v) f.load_row(a, v, src.data() + v * 3 * n + 1, 3, v < 11 ? 9 : n);
  f.clear_rows(a, 11, n);
  for (Index v = 0; v < n; ++v) f.load_row(b, v, plain.data() + v * n, 1, n);
  f.forward(a);
  f.forward(b);
  for (Index ku = 0; ku < n; ++ku)
    for (Index kv = 0; kv <= n / 2; ++kv) ASSERT_EQ(f.frequency(a, ku, kv), f.frequency(b, ku, kv));
}

// FftCorrelator (tiles, overlap-save) against the direct sum out(x, y) = Σ k(i, j) ·
// s(x + i − ax, y + j − ay), in double, on odd sizes, several tiles across and down, an
// anchored kernel and a zero border, 1 and 2 threads (tiles are fixed: equal bits at both).
// The FFT's error is ~1e-15 relative to Σ|k|·|s| (256 · 25 · 33 here): 1e-9 absolute.
TEST(FftCorrelator, EqualsDirectSum) {
  const Index w = 157, h = 133, kw = 25, kh = 33, ax = 7, ay = 20;
  const auto img = random_values(std::size_t(w * h), 11u, 0, 255);
  std::vector<float> k(std::size_t(kw * kh));
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> d(-1, 1);
  for (float& v : k) v = d(rng);
  const detail::FftCorrelator fc(k.data(), kw, kh, ax, ay, w, h);
  ASSERT_LT(fc.tile, w);  // several tiles across and down
  const auto sample = [&](int, Index x, Index y) -> double {
    return x < 0 || y < 0 || x >= w || y >= h ? 0.0 : img[std::size_t(y * w + x)];
  };
  std::vector<double> one(std::size_t(w * h)), two(one.size());
  for (int t : {1, 2}) {
    set_threads(t);
    std::vector<double>& out = t == 1 ? one : two;
    fc.run(w, h, 1, sample,
           [&](int, Index x, Index y, double v) { out[std::size_t(y * w + x)] = v; });
  }
  set_threads(0);
  EXPECT_EQ(one, two);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x) {
      double sum = 0;
      for (Index j = 0; j < kh; ++j)
        for (Index i = 0; i < kw; ++i)
          sum += double(k[std::size_t(j * kw + i)]) * sample(0, x + i - ax, y + j - ay);
      ASSERT_NEAR(one[std::size_t(y * w + x)], sum, 1e-9) << x << " " << y;
    }
}

}  // namespace
}  // namespace vc::imgproc
