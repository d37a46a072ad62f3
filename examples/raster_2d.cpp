// 2D scan conversion (vc::raster): Bresenham's integer line against the floating-point DDA
// the course derives first, Wu's anti-aliased line, the midpoint circle, scanline polygon
// fill with the even-odd and non-zero rules, and Liang–Barsky clipping.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "example_support.hpp"
#include "vc/raster/line.hpp"
#include "vc/raster/line_clip.hpp"

using namespace vc;
using raster::Point;
using raster::PointF;

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  Image<u8> img(480, 320, 3);
  fill(img.view(), 250.0);

  // Lines in every octant from one centre. Bresenham and the DDA choose the same pixels
  // except where the exact line passes exactly halfway between two (a tie: step k of the long
  // axis, k * minor / major ends in .5), which each rounds its own way.
  int ties = 0, other = 0;
  for (int k = 0; k < 32; ++k) {
    const double a = 2 * std::numbers::pi * k / 32;
    const Point c{120, 160}, end{Index(std::lround(120 + 100 * std::cos(a))),
                                 Index(std::lround(160 + 100 * std::sin(a)))};
    const auto br = raster::bresenham_line(c, end), dda = raster::dda_line(c, end);
    const Index major = std::max(std::abs(end.x - c.x), std::abs(end.y - c.y));
    const Index minor = std::min(std::abs(end.x - c.x), std::abs(end.y - c.y));
    for (std::size_t i = 0; i < br.size(); ++i)
      if (br[i] != dda[i]) (2 * Index(i) * minor % (2 * major) == major ? ties : other) += 1;
    raster::draw_line(img.view(), c, end, {20, 60, double(8 * k)});
  }
  // Anti-aliased: each pixel covered in proportion to its distance from the ideal line.
  for (int k = 0; k < 8; ++k)
    raster::draw_line_aa(img.view(), PointF{250, 20 + 12.0 * k}, PointF{470, 40 + 17.0 * k},
                         {0, 0, 0});

  // The midpoint circle: the nearest pixel to the circle, one octant computed, eight mirrored.
  raster::fill_circle(img.view(), {300, 230}, 50, {250, 200, 90});
  raster::draw_circle(img.view(), {300, 230}, 60, {180, 60, 20});

  // A pentagram: even-odd leaves its centre empty, non-zero winding fills it.
  std::vector<raster::Contour> star(1);
  for (int k = 0; k < 5; ++k) {
    const double a = -std::numbers::pi / 2 + 2 * std::numbers::pi * (2 * k % 5) / 5;
    star[0].push_back({420 + 45 * std::cos(a), 240 + 45 * std::sin(a)});
  }
  raster::fill_polygon(img.view(), star, raster::FillRule::EvenOdd, {40, 110, 200});

  // Liang–Barsky: the part of a long segment inside a window, drawn thick over the rest.
  const raster::ClipWindow window{20, 250, 200, 310};
  raster::draw_rect(img.view(), {20, 250, 181, 61}, {0, 150, 0});
  const PointF a{5, 315}, b{230, 240};
  raster::draw_line_aa(img.view(), a, b, {150, 150, 150});
  if (const auto inside = raster::clip_line_liang_barsky(a, b, window))
    raster::draw_line(img.view(), {Index(inside->a.x), Index(inside->a.y)},
                      {Index(inside->b.x), Index(inside->b.y)}, {220, 0, 0});

  std::printf("Bresenham and the DDA differ at %d pixels, all at exact ties: %s\n", ties + other,
              other == 0 ? "yes" : "no");
  out.save("raster_2d", AnyImage(std::move(img)), "2D raster",
           "Bresenham lines in every octant, Wu anti-aliased lines, a midpoint circle over a "
           "disc, an even-odd pentagram, a segment clipped by Liang-Barsky (red: inside)");
  return other == 0 ? 0 : 1;
}
