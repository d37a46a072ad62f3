#pragma once
// Template parts of fft_filter.hpp.
#include <algorithm>
#include <cmath>
#include <vector>

#include "vc/core/border.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"
#include "vc/imgproc/fft.hpp"

namespace vc::imgproc::detail {

inline FftPlan fft_plan(Index kw, Index kh, Index out_w, Index out_h) {
  // Per tile ≈ u(T) · T² log2 T for the transforms, u measured on the project's machine
  // (AMD EPYC, AVX-512): 0.60, 0.50, 0.54, 0.61, 0.67 ns at T = 64 … 1024 (L2 traffic
  // grows from 512 on, whose scratch is 4 MiB); plus ~2 ns per tile element to load it, read
  // it back and clear it (fitted to whole-path timings of matchTemplate).
  // Tiles from the smallest that holds the kernel to 512 (or that smallest, if larger).
  const Index k = std::max(kw, kh);
  const Index first = std::max<Index>(16, next_pow2(k));
  FftPlan best{first, 0};
  for (Index t = first; t <= std::max<Index>(first, 512); t *= 2) {
    const double u = t <= 64 ? 0.6 : t == 128 ? 0.5 : t == 256 ? 0.54 : t == 512 ? 0.61 : 0.67;
    const double tiles =
        double((out_w + t - kw) / (t - kw + 1)) * double((out_h + t - kh) / (t - kh + 1));
    const double ns = tiles * double(t) * double(t) * (u * std::log2(double(t)) + 2.0);
    if (t == first || ns < best.cost_ns) best = {t, ns};
  }
  return best;
}

inline FftCorrelator::FftCorrelator(const float* weights, Index kw_, Index kh_, Index ax_,
                                    Index ay_, Index out_w, Index out_h)
    : kw(kw_), kh(kh_), ax(ax_), ay(ay_), tile(fft_plan(kw_, kh_, out_w, out_h).tile), fft(tile) {
  RealFft2d::Work w = fft.make_work();
  for (Index j = 0; j < kh; ++j) fft.load_row(w, j, weights + j * kw, 1, kw);
  fft.forward(w);
  fft.spectrum(w, spectrum_re, spectrum_im);
  // forward() leaves twice the spectrum: halve it (exact) and conjugate it, for correlation.
  for (std::size_t i = 0; i < spectrum_re.size(); ++i) {
    spectrum_re[i] *= 0.5;
    spectrum_im[i] *= -0.5;
  }
}

inline void FftCorrelator::correlate_loaded(RealFft2d::Work& work, Index cols) const {
  fft.forward(work);
  fft.multiply(work, spectrum_re, spectrum_im);
  fft.inverse(work, cols);
}

template <class Sample, class Sink>
void FftCorrelator::run_tile(Index x0, Index y0, Index out_w, Index out_h, int c,
                             RealFft2d::Work& work, const Sample& sample, const Sink& sink) const {
  const Index bx = tile - kw + 1, by = tile - kh + 1;  // valid outputs per tile
  // Tile sample (u, v) is source (x0 + u - ax, y0 + v - ay); beyond the needed part, 0.
  const Index need_w = std::min(tile, out_w - x0 + kw - 1);
  const Index need_h = std::min(tile, out_h - y0 + kh - 1);
  std::vector<double> row(static_cast<std::size_t>(need_w));
  for (Index v = 0; v < need_h; ++v) {
    for (Index u = 0; u < need_w; ++u) row[std::size_t(u)] = sample(c, x0 + u - ax, y0 + v - ay);
    fft.load_row(work, v, row.data(), 1, need_w);
  }
  fft.clear_rows(work, need_h, tile);
  const Index w = std::min(bx, out_w - x0), h = std::min(by, out_h - y0);
  correlate_loaded(work, w);
  const double scale = output_scale();
  for (Index v = 0; v < h; ++v)
    for (Index u = 0; u < w; ++u) sink(c, x0 + u, y0 + v, fft.value(work, u, v, scale));
}

template <class Sample, class Sink>
void FftCorrelator::run(Index out_w, Index out_h, int channels, const Sample& sample,
                        const Sink& sink) const {
  const Index bx = tile - kw + 1, by = tile - kh + 1;  // valid outputs per tile
  const Index tiles_x = (out_w + bx - 1) / bx, tiles_y = (out_h + by - 1) / by;
  parallel_for(0, tiles_x * tiles_y * channels, 1, [&](Index t0, Index t1) {
    RealFft2d::Work buf = fft.make_work();
    for (Index t = t0; t < t1; ++t) {
      const int c = int(t % channels);
      const Index tx = (t / channels) % tiles_x, ty = (t / channels) / tiles_x;
      run_tile(tx * bx, ty * by, out_w, out_h, c, buf, sample, sink);
    }
  });
}

template <PixelType S, PixelType D>
void correlate_fft(ImageView<const S> src, ImageView<D> dst, const Kernel& k,
                   const FilterOptions& o) {
  const Index w = src.width(), h = src.height();
  const FftCorrelator fc(k.values.data(), k.width, k.height, k.ax(), k.ay(), w, h);
  fc.run(
      w, h, src.channels(),
      [&](int c, Index x, Index y) -> double {
        const Index sx = border_index(x, w, o.border), sy = border_index(y, h, o.border);
        return sx < 0 || sy < 0 ? o.border_value : double(src.at(sx, sy, c));
      },
      [&](int c, Index x, Index y, double v) {
        dst.at(x, y, c) = saturate<D>(v * o.scale + o.delta);
      });
}

}  // namespace vc::imgproc::detail
