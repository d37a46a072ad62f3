// draw_chart (chart.hpp): layout from the labels' sizes, then grid, series, axes, labels and
// legend, in that order so that text stays on top.
#include "vc/raster/chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "vc/core/convert.hpp"
#include "vc/core/error.hpp"
#include "vc/raster/drawing.hpp"
#include "vc/raster/text.hpp"

namespace vc::raster {
namespace {

constexpr const char* kOp = "draw_chart";
constexpr int kSubPixelBits = 4;  // series are drawn with 1/16-pixel coordinates
const Colour kInk{0, 0, 0, 255}, kGrid{228, 228, 228, 255}, kFrame{150, 150, 150, 255};

FontChoice label_font() {
  return FontChoice{};
}  // Hershey Simplex

struct Range {
  double lo = 0, hi = 0;
};

// The data's range on one axis, or the given bounds; an empty range is widened around its value.
Range axis_range(double lo, double hi, std::optional<double> min, std::optional<double> max) {
  if (min) lo = *min;
  if (max) hi = *max;
  if (!(hi > lo)) {
    const double pad = std::max(std::abs(lo) * 0.5, 1.0);
    if (!min) lo -= pad;
    if (!max) hi = lo + 2 * pad;
  }
  check_arg(std::isfinite(lo) && std::isfinite(hi) && hi > lo, kOp, "range",
            "must be finite with min < max");
  return {lo, hi};
}

// Widens the ends not fixed by the options to the neighbouring ticks.
Range snap_to_ticks(Range r, bool fixed_lo, bool fixed_hi, int max_ticks) {
  const std::vector<double> t = nice_ticks(r.lo, r.hi, max_ticks);
  const double step = t.size() >= 2 ? t[1] - t[0] : (r.hi - r.lo);
  if (!fixed_lo) r.lo = std::floor(r.lo / step + 1e-9) * step;
  if (!fixed_hi) r.hi = std::ceil(r.hi / step - 1e-9) * step;
  return r;
}

double tick_step(const std::vector<double>& ticks, const Range& r) {
  return ticks.size() >= 2 ? ticks[1] - ticks[0] : r.hi - r.lo;
}

Point fixed(double x, double y) {
  return {Index(std::lround(x * (1 << kSubPixelBits))),
          Index(std::lround(y * (1 << kSubPixelBits)))};
}

// Alpha-blends colour over the rectangle of pixels (colour[3] is the opacity in 0..255).
void blend_rect(ImageView<u8> img, Index x0, Index y0, Index x1, Index y1, const Colour& colour) {
  x0 = std::max<Index>(x0, 0), y0 = std::max<Index>(y0, 0);
  x1 = std::min(x1, img.width()), y1 = std::min(y1, img.height());
  const double a = std::clamp(colour[3], 0.0, 255.0) / 255.0;
  for (Index y = y0; y < y1; ++y) {
    u8* p = img.row(y) + x0 * 3;
    for (Index x = x0; x < x1; ++x, p += 3)
      for (int c = 0; c < 3; ++c) p[c] = u8(std::lround(p[c] * (1 - a) + colour[c] * a));
  }
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int max_ticks) {
  check_arg(std::isfinite(lo) && std::isfinite(hi) && lo < hi, "nice_ticks", "range",
            "must be finite with lo < hi");
  max_ticks = std::max(max_ticks, 2);
  // Steps m × 10^e from small to large; the first that puts at most max_ticks multiples in
  // [lo, hi] wins. A tick is k·m / 10^-e (or k·m·10^e), so that 0.6 is 6 / 10, not 3 × 0.2.
  const int e0 = int(std::floor(std::log10((hi - lo) / max_ticks))) - 1;
  for (int e = e0; e <= e0 + 3; ++e)
    for (int m : {1, 2, 5}) {
      const double scale = std::pow(10.0, std::abs(e));
      const double step = e < 0 ? m / scale : m * scale;
      const double k0 = std::ceil(lo / step - 1e-9), k1 = std::floor(hi / step + 1e-9);
      if (k1 - k0 + 1 > max_ticks) continue;
      std::vector<double> ticks;
      for (double k = k0; k <= k1; k += 1) {
        const double v = e < 0 ? k * m / scale : k * m * scale;
        ticks.push_back(v == 0 ? 0.0 : v);  // no -0
      }
      return ticks;
    }
  return {lo, hi};
}

// printf's %.*f, as a string.
static std::string fixed_decimals(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

std::string tick_label(double value, double step) {
  const double a = std::abs(value);
  const auto trim = [](std::string s) {
    if (s.find('.') != std::string::npos) {
      while (s.back() == '0') s.pop_back();
      if (s.back() == '.') s.pop_back();
    }
    return s;
  };
  if (a >= 1e6 && step >= 1e5) return trim(fixed_decimals(value / 1e6, step >= 1e6 ? 0 : 1)) + "M";
  if (a >= 1e4 && step >= 1e3) return trim(fixed_decimals(value / 1e3, step >= 1e3 ? 0 : 1)) + "k";
  const int decimals = step >= 1 ? 0 : int(std::ceil(-std::log10(step) - 1e-9));
  return trim(fixed_decimals(value, std::clamp(decimals, 0, 9)));
}

Image<u8> draw_chart(std::span<const ChartSeries> series, const ChartOptions& o) {
  check_arg(
      o.size.width >= 160 && o.size.height >= 160 && o.size.width <= 8192 && o.size.height <= 8192,
      kOp, "size", "must be within 160..8192 pixels each way");
  check_arg(o.text_scale > 0.1 && o.text_scale <= 4, kOp, "text_scale", "must be in (0.1, 4]");
  double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
  bool bars = false, any = false;
  for (const ChartSeries& s : series) {
    check_arg(s.thickness >= 1 && s.thickness <= 8, kOp, "thickness", "must be in 1..8");
    check_arg(s.style != SeriesStyle::Bars || (std::isfinite(s.bar_width) && s.bar_width > 0), kOp,
              "bar_width", "must be positive");
    const double half = s.style == SeriesStyle::Bars ? s.bar_width / 2 : 0;
    for (const PointF& p : s.points) {
      check_arg(std::isfinite(p.x) && std::isfinite(p.y), kOp, "points", "must be finite");
      xlo = std::min(xlo, p.x - half), xhi = std::max(xhi, p.x + half);
      ylo = std::min(ylo, p.y), yhi = std::max(yhi, p.y);
      any = true;
    }
    bars = bars || s.style == SeriesStyle::Bars;
  }
  check_arg(any, kOp, "series", "there is no point to draw");
  if (bars) ylo = std::min(ylo, 0.0), yhi = std::max(yhi, 0.0);

  const FontChoice font = label_font();
  const double ts = o.text_scale, title_scale = ts * 1.25;
  const Index text_h = text_size("0", font, ts).height;

  // First guess of the plot area, for the tick counts; then the margins from the labels.
  const Index guess_w = o.size.width - 80, guess_h = o.size.height - 60;
  Range xr = axis_range(xlo, xhi, o.x_min, o.x_max);
  Range yr = axis_range(ylo, yhi, o.y_min, o.y_max);
  const int max_x_ticks = int(std::clamp<Index>(guess_w / 70, 2, 12));
  const int max_y_ticks = int(std::clamp<Index>(guess_h / 36, 2, 12));
  xr = snap_to_ticks(xr, bool(o.x_min), bool(o.x_max), max_x_ticks);
  yr = snap_to_ticks(yr, bool(o.y_min), bool(o.y_max), max_y_ticks);
  const std::vector<double> xt = nice_ticks(xr.lo, xr.hi, max_x_ticks);
  const std::vector<double> yt = nice_ticks(yr.lo, yr.hi, max_y_ticks);
  const double xstep = tick_step(xt, xr), ystep = tick_step(yt, yr);

  Index y_label_w = 0;
  for (double v : yt)
    y_label_w = std::max(y_label_w, text_size(tick_label(v, ystep), font, ts).width);
  const Index last_x_label_w =
      xt.empty() ? 0 : text_size(tick_label(xt.back(), xstep), font, ts).width;
  const Index left = 8 + y_label_w + 8;
  const Index right = std::max<Index>(12, last_x_label_w / 2 + 6);
  const Index top = (o.title.empty() ? 10 : text_size(o.title, font, title_scale).height + 18) +
                    (o.y_label.empty() ? 0 : text_h + 14);
  const Index bottom = 8 + text_h + 10 + (o.x_label.empty() ? 0 : text_h + 12);
  const Index pw = o.size.width - left - right, ph = o.size.height - top - bottom;
  check_arg(pw >= 40 && ph >= 40, kOp, "size", "leaves no room for the plot");

  Image<u8> img(o.size.width, o.size.height, 3);
  fill(img.view(), 255.0);
  ImageView<u8> plot = img.view().sub({left, top, pw, ph});
  const auto px = [&](double x) { return (x - xr.lo) / (xr.hi - xr.lo) * double(pw - 1); };
  const auto py = [&](double y) {
    return double(ph - 1) - (y - yr.lo) / (yr.hi - yr.lo) * double(ph - 1);
  };

  if (o.grid) {
    for (double v : xt)
      line(plot, {Index(std::lround(px(v))), 0}, {Index(std::lround(px(v))), ph - 1}, kGrid);
    for (double v : yt)
      line(plot, {0, Index(std::lround(py(v)))}, {pw - 1, Index(std::lround(py(v)))}, kGrid);
  }

  for (const ChartSeries& s : series) {
    const Stroke stroke{s.thickness, LineType::AntiAliased, kSubPixelBits};
    switch (s.style) {
      case SeriesStyle::Line:
        for (std::size_t i = 1; i < s.points.size(); ++i)
          line(plot, fixed(px(s.points[i - 1].x), py(s.points[i - 1].y)),
               fixed(px(s.points[i].x), py(s.points[i].y)), s.colour, stroke);
        break;
      case SeriesStyle::Steps:
        for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
          const double y = py(s.points[i].y), x0 = px(s.points[i].x), x1 = px(s.points[i + 1].x);
          line(plot, fixed(x0, y), fixed(x1, y), s.colour, stroke);
          line(plot, fixed(x1, y), fixed(x1, py(s.points[i + 1].y)), s.colour, stroke);
        }
        break;
      case SeriesStyle::Bars: {
        const double base = py(std::clamp(0.0, yr.lo, yr.hi));
        for (const PointF& p : s.points) {
          const double a = px(p.x - s.bar_width / 2), b = px(p.x + s.bar_width / 2);
          const double ytop = std::min(base, py(p.y)), ybot = std::max(base, py(p.y));
          // Pixel columns whose centre lies in [a, b): adjacent bars tile without gaps.
          blend_rect(plot, Index(std::ceil(a - 0.5)), Index(std::lround(ytop)),
                     std::max(Index(std::ceil(b - 0.5)), Index(std::ceil(a - 0.5)) + 1),
                     Index(std::lround(ybot)) + 1, s.colour);
        }
        break;
      }
      case SeriesStyle::Points:
        for (const PointF& p : s.points)
          circle(plot, fixed(px(p.x), py(p.y)), 3 << kSubPixelBits, s.colour,
                 Stroke{kFilled, LineType::AntiAliased, kSubPixelBits});
        break;
    }
  }

  // Axes: the frame's left and bottom edges in ink, ticks outside, labels beside them.
  rectangle(img.view(), Point{left - 1, top - 1}, Point{left + pw, top + ph}, kFrame);
  line(img.view(), {left - 1, top - 1}, {left - 1, top + ph}, kInk);
  line(img.view(), {left - 1, top + ph}, {left + pw, top + ph}, kInk);
  for (double v : xt) {
    const Index x = left + Index(std::lround(px(v)));
    line(img.view(), {x, top + ph}, {x, top + ph + 4}, kInk);
    const std::string s = tick_label(v, xstep);
    const TextSize sz = text_size(s, font, ts);
    put_text(img.view(), s, {x - sz.width / 2, top + ph + 8 + text_h}, font, ts, kInk, 1,
             LineType::AntiAliased);
  }
  for (double v : yt) {
    const Index y = top + Index(std::lround(py(v)));
    line(img.view(), {left - 5, y}, {left - 1, y}, kInk);
    const std::string s = tick_label(v, ystep);
    const TextSize sz = text_size(s, font, ts);
    put_text(img.view(), s, {left - 8 - sz.width, y + text_h / 2}, font, ts, kInk, 1,
             LineType::AntiAliased);
  }
  if (!o.x_label.empty()) {
    const TextSize sz = text_size(o.x_label, font, ts);
    put_text(img.view(), o.x_label, {left + (pw - sz.width) / 2, o.size.height - 8}, font, ts, kInk,
             1, LineType::AntiAliased);
  }
  if (!o.y_label.empty())  // above the y axis, read left to right
    put_text(img.view(), o.y_label, {8, top - text_h / 2 - 8}, font, ts, kInk, 1,
             LineType::AntiAliased);
  if (!o.title.empty()) {
    const TextSize sz = text_size(o.title, font, title_scale);
    put_text(img.view(), o.title, {(o.size.width - sz.width) / 2, 8 + sz.height}, font, title_scale,
             kInk, 1, LineType::AntiAliased);
  }

  // Legend in the plot's top-right corner: a sample of each named series and its name.
  std::vector<const ChartSeries*> named;
  for (const ChartSeries& s : series)
    if (!s.name.empty()) named.push_back(&s);
  if (o.legend && !named.empty()) {
    Index w = 0;
    for (const ChartSeries* s : named) w = std::max(w, text_size(s->name, font, ts).width);
    const Index row = text_h + 8, box_w = w + 44, box_h = Index(named.size()) * row + 8;
    const Index bx = left + pw - box_w - 6, by = top + 6;
    rectangle(img.view(), Rect{bx, by, box_w, box_h}, {255, 255, 255, 255}, Stroke{kFilled});
    rectangle(img.view(), Rect{bx, by, box_w, box_h}, kFrame);
    for (std::size_t i = 0; i < named.size(); ++i) {
      const ChartSeries& s = *named[i];
      const Index cy = by + 4 + Index(i) * row + row / 2;
      if (s.style == SeriesStyle::Bars) {
        blend_rect(img.view(), bx + 8, cy - 5, bx + 30, cy + 5, s.colour);
      } else if (s.style == SeriesStyle::Points) {
        circle(img.view(), Point{bx + 19, cy}, 3, s.colour, Stroke{kFilled, LineType::AntiAliased});
      } else {
        line(img.view(), {bx + 8, cy}, {bx + 30, cy}, s.colour,
             Stroke{s.thickness, LineType::AntiAliased});
      }
      put_text(img.view(), s.name, {bx + 36, cy + text_h / 2}, font, ts, kInk, 1,
               LineType::AntiAliased);
    }
  }
  return img;
}

}  // namespace vc::raster
