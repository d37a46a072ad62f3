#pragma once
// Histograms per channel with any bin count and value range, cumulative histograms, and the
// histogram drawn as a picture.
//
// Binning follows cv::calcHist with uniform ranges: a value v in [lo, hi) goes to bin
// floor(v × a + b) with a = bins / (hi - lo), b = -lo × a (in double); values outside
// [lo, hi) are not counted.

#include <cstdint>
#include <string>
#include <vector>

#include "vc/core/image.hpp"

namespace vc::imgproc {

struct Histogram {
  int bins = 0;
  double lo = 0, hi = 0;                           // the binned range [lo, hi)
  std::vector<std::vector<std::uint64_t>> counts;  // counts[channel][bin]
  int channels() const { return int(counts.size()); }
};

// The histogram of every channel of src. bins >= 1 (at most 1 << 20); lo < hi, finite.
// Default range (lo = hi = 0): [0, M + 1) for integer types, [0, 1] for f32 (1 included).
// Counting is split over rows with integer counts, so the result is thread-count independent.
template <class T>
Histogram histogram(ImageView<const T> src, int bins, double lo = 0, double hi = 0);
// Scalar one-thread reference of histogram().
template <class T>
Histogram histogram_reference(ImageView<const T> src, int bins, double lo = 0, double hi = 0);

// The running sum of each channel's counts: cumulative[c][i] = counts[c][0] + … + counts[c][i].
Histogram cumulative(const Histogram& h);

struct HistogramPlotOptions {
  Index width = 512;  // picture size in pixels (>= 160 × 160, <= 8192 × 8192)
  Index height = 320;
  bool cumulative = true;  // overlay each channel's cumulative curve, scaled to the plot
  std::string title;       // above the plot; none when empty
};
// A chart of the histogram (vc::raster::draw_chart): RGB u8, one bar per bin over the value
// range on x, counts on y with labelled ticks; one channel in grey, three or four as
// translucent red, green and blue bars (alpha is not drawn); the cumulative curves scaled so
// that 100 % reaches the tallest bar.
Image<u8> plot_histogram(const Histogram& h, const HistogramPlotOptions& options = {});

}  // namespace vc::imgproc
