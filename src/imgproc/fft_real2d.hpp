#pragma once
// The 2D FFT of a real n × n tile and its inverse, for FFT correlation (private to
// vc::imgproc). A real transform needs half the work of a complex one:
//   forward: the tile's rows are read as complex numbers z(u', v) = t(2u', v) + i·t(2u' + 1, v)
//     (two real columns in one complex column), the n/2 complex columns are transformed
//     along v at once (fft_columns_forward), then split into the spectra of the two real
//     columns, A = (Z[k] + conj Z[−k]) / 2 and B = (Z[k] − conj Z[−k]) / 2i, of which only
//     k ≤ n/2 is kept (the rest is their conjugate); those n/2 + 1 columns are transformed
//     along u. The spectrum F(ku, kv), kv ≤ n/2, is left in bit-reversed ku order, as the
//     inverse wants it, so a product of two spectra needs no permutation.
//   inverse: the other way round, natural order out; only the output columns asked for are
//     transformed in the last pass.
// Work is O(n²) doubles per thread (n = 256: 1.1 MB); the same bits on every SIMD target.
// Source: Cooley & Tukey (1965); the two-real-for-one-complex split as in Press et al.,
// "Numerical Recipes", 3rd ed., §12.3.
#include <complex>
#include <vector>

#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

class RealFft2d {
 public:
  // n: a power of two in [16, 4096].
  explicit RealFft2d(Index n);
  Index size() const { return n_; }

  // Scratch of one thread: z holds the real tile (n rows of n/2 complex), g the half spectrum
  // (n rows, one per u or ku, of n/2 + 1 columns kv).
  struct Work {
    std::vector<double> z_re, z_im, g_re, g_im;
  };
  Work make_work() const;

  // Row v of the real tile: src[i · step] for i in [0, count), 0 for i in [count, n).
  template <class T>
  void load_row(Work& w, Index v, const T* src, Index step, Index count) const {
    double* re = w.z_re.data() + v * zs_;
    double* im = w.z_im.data() + v * zs_;
    for (Index i = 0; i < n_ / 2; ++i) {
      re[i] = 2 * i < count ? double(src[2 * i * step]) : 0.0;
      im[i] = 2 * i + 1 < count ? double(src[(2 * i + 1) * step]) : 0.0;
    }
  }
  // Rows [v0, v1) of the real tile set to 0.
  void clear_rows(Work& w, Index v0, Index v1) const;

  // The spectrum of the tile in w.z, times 2, into w.g (w.z is overwritten).
  void forward(Work& w) const;
  // w.g ← w.g · s (pointwise complex product; s laid out as w.g: spectrum_re/im below).
  void multiply(Work& w, const std::vector<double>& s_re, const std::vector<double>& s_im) const;
  // The real tile of the spectrum in w.g (as forward leaves it), times 2n², into w.z, for
  // columns [0, cols) (others undefined); w.g is overwritten.
  void inverse(Work& w, Index cols) const;

  // Tile value (u, v) in w.z after inverse(), times `scale`.
  double value(const Work& w, Index u, Index v, double scale) const {
    const double* p = (u % 2 == 0 ? w.z_re.data() : w.z_im.data()) + v * zs_;
    return p[u / 2] * scale;
  }
  // dst[u] += value(u, v, scale) for u in [0, count).
  void add_row(const Work& w, Index v, double scale, double* dst, Index count) const;

  // F(ku, kv) · 2 from w.g after forward(), for ku in [0, n), kv in [0, n/2] (the rest is
  // conj F(−ku, −kv)): what the tests hold to the complex reference fft_2d.
  std::complex<double> frequency(const Work& w, Index ku, Index kv) const {
    const Index r = pos_[std::size_t(ku)] * gs_ + kv;
    return {w.g_re[std::size_t(r)], w.g_im[std::size_t(r)]};
  }

  // The spectrum in w.g as planes laid out for multiply().
  void spectrum(const Work& w, std::vector<double>& re, std::vector<double>& im) const;

 private:
  Index n_, zs_, gs_;                  // size; row strides of z (≥ n/2) and g (≥ n/2 + 1)
  std::vector<double> tw_re_, tw_im_;  // exp(−2πi·k/n), k < n/2
  std::vector<Index> pos_;             // row of frequency k in bit-reversed order
};

}  // namespace vc::imgproc::detail
