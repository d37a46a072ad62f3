// put_text and text_size (text.hpp): cv::putText's pen arithmetic over the fonts of font.hpp.
#include "vc/raster/text.hpp"

#include <cmath>

#include "drawing_kernels.hpp"
#include "font_data.hpp"
#include "vc/core/error.hpp"

namespace vc::raster {
namespace {

// The code points of UTF-8 text; a byte that does not start a valid sequence is U+FFFD.
template <class F>
void for_each_code_point(std::string_view s, F&& fn) {
  for (std::size_t i = 0; i < s.size();) {
    const auto b = std::uint8_t(s[i]);
    const int n = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 0;
    char32_t c = n == 1 ? b : n == 2 ? (b & 0x1f) : n == 3 ? (b & 0x0f) : (b & 0x07);
    bool ok = n > 0 && i + std::size_t(n) <= s.size();
    for (int k = 1; ok && k < n; ++k) {
      const auto t = std::uint8_t(s[i + std::size_t(k)]);
      ok = (t >> 6) == 2;
      c = (c << 6) | (t & 0x3f);
    }
    fn(ok ? c : char32_t(0xfffd));
    i += ok ? std::size_t(n) : 1;
  }
}

// Round half away from zero without a libm call (glyph coordinates times the scale are whole
// numbers at most faces' scales, so this is usually exact already).
Index round_fx(double v) {
  Index r = Index(v);  // toward zero
  if (v - double(r) >= 0.5)
    ++r;
  else if (double(r) - v >= 0.5)
    --r;
  return r;
}

void check_text_args(const char* op, double scale, int thickness) {
  check_arg(std::isfinite(scale) && scale > 0 && scale <= 1000, op, "scale",
            "must be in (0, 1000]");
  check_arg(thickness >= 1 && thickness <= kMaxThickness, op, "thickness", "must be in 1..32767");
}

// A Hershey glyph in its face's units with its left edge at 0, or the box for a missing one:
// a digit's advance, inset by a tenth of it, from the cap line to the baseline. `box` holds the
// box when one is needed.
const StrokeGlyph& hershey_or_box(HersheyFont font, char32_t c, StrokeGlyph& box) {
  if (const StrokeGlyph* g = detail::cached_hershey_glyph(font, c)) return *g;
  const double a = detail::cached_hershey_glyph(font, U'0')->advance, in = std::round(a / 10 + 1);
  const HersheyMetrics m = hershey_metrics(font);
  box.advance = a;
  box.strokes = {{{in, double(-m.cap)},
                  {a - in, double(-m.cap)},
                  {a - in, double(m.base)},
                  {in, double(m.base)},
                  {in, double(-m.cap)}}};
  return box;
}

int bitmap_scale(double scale) {
  return std::max(1, int(std::lround(scale)));
}

template <PixelType T>
void put_bitmap_text(ImageView<T> image, std::string_view utf8, Point origin, BitmapFontId id,
                     int k, const Colour& colour, bool flip) {
  const BitmapFont font(id);
  const detail::Canvas<T> canvas(image, colour);
  Index pen = origin.x;
  const Index dir = flip ? -1 : 1;  // bottom-left origin: rows go up the image
  for_each_code_point(utf8, [&](char32_t c) {
    const auto g = font.glyph(c);
    if (!g) {  // a box one digit wide, from the ascent to the baseline
      const Index a = font.advance(U'0') * k;
      const Index top = origin.y - dir * (font.ascent() * k - 1), bottom = origin.y;
      for (Index t = 0; t < k; ++t) {
        canvas.hline(top + dir * t, pen + k, pen + a - 1 - k);
        canvas.hline(bottom - dir * t, pen + k, pen + a - 1 - k);
      }
      for (Index y = std::min(top, bottom); y <= std::max(top, bottom); ++y) {
        canvas.hline(y, pen + k, pen + 2 * k - 1);
        canvas.hline(y, pen + a - 2 * k, pen + a - 1 - k);
      }
      pen += a;
      return;
    }
    const Index left = pen - Index(g->x_origin) * k;
    if (left < image.width() && left + g->width * k > 0) {
      // Row r (from the top) of the box is (height - r - 1 - y_origin) rows above the baseline.
      for (int r = 0; r < g->height; ++r) {
        const Index above = g->height - 1 - r - g->y_origin;
        // The k image rows of this glyph row, mirrored about the baseline when flipped.
        const Index y0 = flip ? origin.y + above * k : origin.y - above * k - (k - 1);
        for (int x = 0; x < g->width; ++x) {
          if (!g->pixel(x, r)) continue;
          for (Index dy = 0; dy < k; ++dy)
            canvas.hline(y0 + dy, left + x * k, left + x * k + k - 1);
        }
      }
    }
    pen += Index(g->advance) * k;
  });
}

}  // namespace

template <PixelType T>
void put_text(ImageView<T> image, std::string_view utf8, Point origin, const FontChoice& font,
              double scale, const Colour& colour, int thickness, LineType type,
              bool bottom_left_origin) {
  check_text_args("put_text", scale, thickness);
  detail::check_point("put_text", "origin", origin);
  if (image.empty() || utf8.empty()) return;
  if (font.bitmap) {
    put_bitmap_text(image, utf8, origin, font.bitmap_id, bitmap_scale(scale), colour,
                    bottom_left_origin);
    return;
  }
  const detail::Canvas<T> canvas(image, colour);
  const HersheyMetrics m = hershey_metrics(font.hershey);
  const Index hscale = detail::round_even(scale * double(detail::kOne));
  const Index vscale = bottom_left_origin ? -hscale : hscale;
  Index pen_x = origin.x << detail::kShift;
  const Index pen_y = (origin.y << detail::kShift) - m.base * vscale;
  // A glyph entirely outside the image (with the line's half-width) is skipped.
  const double margin = (thickness + 2) * double(detail::kOne);
  const double x_limit = double(image.width()) * double(detail::kOne) + margin;
  std::vector<Point> pts;
  StrokeGlyph box;
  for_each_code_point(utf8, [&](char32_t c) {
    const StrokeGlyph& g = hershey_or_box(font.hershey, c, box);
    const double right = double(pen_x) + g.advance * double(hscale);
    if (right > -margin && double(pen_x) < x_limit) {
      for (const auto& stroke : g.strokes) {
        if (stroke.size() < 2) continue;
        pts.clear();
        for (const PointF& p : stroke)
          pts.push_back(
              {pen_x + round_fx(p.x * double(hscale)), pen_y + round_fx(p.y * double(vscale))});
        detail::poly_line(canvas, pts, false, thickness, type, detail::kShift);
      }
    }
    pen_x += round_fx(g.advance * double(hscale));
    pen_x = std::min(pen_x, Index(1) << 60);  // past the image long before this
  });
}

TextSize text_size(std::string_view utf8, const FontChoice& font, double scale, int thickness) {
  check_text_args("text_size", scale, thickness);
  if (font.bitmap) {
    const BitmapFont f(font.bitmap_id);
    const int k = bitmap_scale(scale);
    Index w = 0;
    for_each_code_point(
        utf8, [&](char32_t c) { w += Index(f.glyph(c) ? f.advance(c) : f.advance(U'0')); });
    return {w * k, Index(f.ascent()) * k, Index(f.descent()) * k};
  }
  const HersheyMetrics m = hershey_metrics(font.hershey);
  double w = 0;
  StrokeGlyph box;
  for_each_code_point(
      utf8, [&](char32_t c) { w += hershey_or_box(font.hershey, c, box).advance * scale; });
  return {detail::round_even(w + thickness),
          detail::round_even((m.cap + m.base) * scale + (thickness + 1) / 2),
          detail::round_even(m.base * scale + thickness * 0.5)};
}

#define VC_INSTANTIATE(T)                                                                     \
  template void put_text<T>(ImageView<T>, std::string_view, Point, const FontChoice&, double, \
                            const Colour&, int, LineType, bool);
VC_RASTER_FOR_EACH_TYPE(VC_INSTANTIATE)
#undef VC_INSTANTIATE

}  // namespace vc::raster
