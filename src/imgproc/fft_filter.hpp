#pragma once
// FFT correlation by overlap-save on square T × T tiles (private to vc::imgproc): the kernel's
// spectrum is computed once; each tile of the border-extended source is transformed (the real
// 2D FFT of fft_real2d.hpp), multiplied by the conjugate kernel spectrum, transformed back,
// and its valid part kept. Memory is O(T²) per thread whatever the image size; tiles run in
// parallel (fixed tiling).
#include <vector>

#include "fft_real2d.hpp"
#include "vc/core/image.hpp"
#include "vc/imgproc/convolve.hpp"

namespace vc::imgproc::detail {

// The tile size of least cost for an out_w × out_h output and a kw × kh kernel, and that cost
// (nanoseconds per channel, a model calibrated on this project's machine), so that callers
// can weigh the FFT against the direct sum.
struct FftPlan {
  Index tile;
  double cost_ns;
};
FftPlan fft_plan(Index kw, Index kh, Index out_w, Index out_h);

// sample(c, x, y) must return the (border-extended) source value of channel c at (x, y) for
// x in [-ax, width + kw - 1 - ax), and sink(c, x, y, value) receives each output value.
// Computes out(x, y) = Σ_j Σ_i k(i, j) · sample(x + i - ax, y + j - ay) for the output
// rectangle [0, out_w) × [0, out_h).
struct FftCorrelator {
  Index kw, kh, ax, ay, tile;
  RealFft2d fft;
  std::vector<double> spectrum_re, spectrum_im;  // conj(FFT(k)) on tile × tile, as fft lays it out
  // The tile is fft_plan(kw, kh, out_w, out_h).tile: run() and run_tile() take outputs of
  // (at most) that size.
  FftCorrelator(const float* weights, Index kw, Index kh, Index ax, Index ay, Index out_w,
                Index out_h);
  template <class Sample, class Sink>
  void run(Index out_w, Index out_h, int channels, const Sample& sample, const Sink& sink) const;
  // One tile of run(), on the calling thread: the outputs [x0, x0 + tile − kw + 1) ×
  // [y0, y0 + tile − kh + 1) (clipped to out_w × out_h) of channel c; work is scratch
  // (fft.make_work()). run() places tiles at multiples of those sizes, so a caller doing the
  // same gets the same values.
  template <class Sample, class Sink>
  void run_tile(Index x0, Index y0, Index out_w, Index out_h, int c, RealFft2d::Work& work,
                const Sample& sample, const Sink& sink) const;
  // The middle of run_tile, for callers that load the tile rows themselves
  // (fft.load_row / clear_rows) and read the result with fft.add_row / fft.value, times
  // output_scale(): Σ k · tile for the first `cols` tile columns.
  void correlate_loaded(RealFft2d::Work& work, Index cols) const;
  double output_scale() const { return 1.0 / (2.0 * double(tile) * double(tile)); }
};

template <PixelType S, PixelType D>
void correlate_fft(ImageView<const S> src, ImageView<D> dst, const Kernel& k,
                   const FilterOptions& o);

}  // namespace vc::imgproc::detail

#include "fft_filter_impl.hpp"
