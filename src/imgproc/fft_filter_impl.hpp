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

inline Index fft_tile_size(Index kw, Index kh) {
  // Tiles at least twice the kernel, so at least half of each tile is valid output; larger
  // ones (up to 256, or the smallest allowed) when they cost less per valid output, about
  // T² log T / (T − k + 1)² (a 64 × 64 kernel: 27 at T = 128, 14 at 256; 512 would be 12,
  // but its 4 MiB of complex doubles leave L2 and cost more than they save).
  const Index k = std::max(kw, kh);
  Index tile = std::max<Index>(64, next_pow2(2 * k));
  const auto cost = [k](Index t) {
    const double valid = double(t - k + 1);
    return double(t) * double(t) * std::log2(double(t)) / (valid * valid);
  };
  for (Index t = 2 * tile; t <= 256; t *= 2)
    if (cost(t) < cost(tile)) tile = t;
  return tile;
}

inline FftCorrelator::FftCorrelator(const float* weights, Index kw_, Index kh_, Index ax_,
                                    Index ay_)
    : kw(kw_), kh(kh_), ax(ax_), ay(ay_), tile(fft_tile_size(kw_, kh_)), fft(tile) {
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
  const FftCorrelator fc(k.values.data(), k.width, k.height, k.ax(), k.ay());
  const Index w = src.width(), h = src.height();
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
