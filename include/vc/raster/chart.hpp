#pragma once
// Charts drawn into a new RGB u8 image: a plot area framed by axes with ticks at "nice" values
// (1, 2 or 5 times a power of ten), tick labels, axis titles, a title, a light grid, and series
// drawn as lines, bars, steps or points, with a legend — the plots of the gallery,
// `viscomp histogram` and every command that draws a curve. Text is Hershey Simplex through
// put_text (text.hpp); lines are anti-aliased.
//
// Data coordinates map linearly onto the plot area (y up). Ranges not given are the data's,
// widened to the nearest ticks (and to include 0 for bars). Points outside the range are
// clipped, not dropped from the scale computation of the other axis.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vc/core/image.hpp"
#include "vc/raster/draw.hpp"
#include "vc/raster/geometry.hpp"

namespace vc::raster {

enum class SeriesStyle {
  Line,    // a polyline through the points in order
  Steps,   // horizontal runs: each point's y from its x to the next point's x
  Bars,    // a column from 0 to y, centred on x, bar_width wide (data units)
  Points,  // a small disc at each point
};

struct ChartSeries {
  std::string name;  // in the legend; an empty name is left out of it
  std::vector<PointF> points;
  Colour colour{0, 0, 0, 255};
  SeriesStyle style = SeriesStyle::Line;
  double bar_width = 1;  // Bars: in x units
  int thickness = 1;     // Line and Steps: pixels (1..8)
};

struct ChartOptions {
  Size2 size{640, 400};  // pixels, 160..8192 each way
  std::string title, x_label, y_label;
  std::optional<double> x_min, x_max, y_min, y_max;
  double text_scale = 0.45;  // Hershey Simplex scale of the labels (the title is 1.25 times it)
  bool grid = true;
  bool legend = true;
};

// The chart of the series (finite coordinates; at least one point in all). Throws
// InvalidArgument for a size out of range, an empty or inverted range, or a non-finite point.
Image<u8> draw_chart(std::span<const ChartSeries> series, const ChartOptions& options = {});

// Tick values for the range [lo, hi]: multiples of a step of 1, 2 or 5 times a power of ten,
// chosen so that there are at most max_ticks of them and as many as possible; lo < hi, finite.
std::vector<double> nice_ticks(double lo, double hi, int max_ticks);

// A tick's label: the value with as many decimals as the step needs (no trailing zeros), and
// thousands written as "10k", millions as "2.5M".
std::string tick_label(double value, double step);

}  // namespace vc::raster
