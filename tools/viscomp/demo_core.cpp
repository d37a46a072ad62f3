// The gallery's first section: the test card, the u8 -> f32 -> u8 round trip, its channels,
// and the 2D scan conversion of vc::raster.
#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <random>

#include "demo.hpp"
#include "vc/core/convert.hpp"
#include "vc/raster/draw.hpp"
#include "vc/raster/line.hpp"
#include "vc/raster/line_clip.hpp"
#include "vc/raster/polygon_clip.hpp"

namespace vc::cli::demo_core {
namespace {

using raster::Colour;
using raster::Point;
using raster::PointF;

Image<u8> canvas(Index w, Index h, u8 grey = 0) {
  Image<u8> img(w, h, 3);
  fill(img.view(), double(grey));
  return img;
}

// Nearest-neighbour enlargement, to show single pixels.
Image<u8> enlarge(ImageView<const u8> src, int k) {
  Image<u8> out(src.width() * k, src.height() * k, src.channels());
  for (Index y = 0; y < out.height(); ++y)
    for (Index x = 0; x < out.width(); ++x)
      for (int c = 0; c < src.channels(); ++c) out.at(x, y, c) = src.at(x / k, y / k, c);
  return out;
}

Image<u8> channel(const Image<u8>& img, int c) {
  Image<u8> out(img.width(), img.height(), 1);
  for (Index y = 0; y < img.height(); ++y)
    for (Index x = 0; x < img.width(); ++x) out.at(x, y) = img.at(x, y, c);
  return out;
}

void core_pictures(DemoGallery& g) {
  Image<u8> card = demo_test_card();
  g.add("Test card", "core_test_card.png", card.clone(),
        "colour bars, grey and R/G/B ramps, a zone plate up to 0.5 cycles/pixel, checkers of "
        "16, 4 and 1 pixels");

  // u8 -> f32 in [0, 1] -> u8: exact, because k / 255 * 255 rounds back to k.
  const Image<f32> f = convert_to<f32, u8>(card.cview(), 1.f / 255.f);
  Image<u8> back = convert_to<u8, f32>(f.cview(), 255.f);
  int max_diff = 0;
  for (Index y = 0; y < card.height(); ++y)
    for (Index x = 0; x < card.row_elements(); ++x)
      max_diff = std::max(max_diff, std::abs(int(card.row(y)[x]) - int(back.row(y)[x])));
  g.add("Round trip u8 -> f32 -> u8", "core_round_trip.png", std::move(back),
        fmt::format("convert with scale 1/255 and back with 255 ({} SIMD); max |difference| = {}",
                    simd_target_name(), max_diff));

  const char* names[3] = {"red", "green", "blue"};
  for (int c = 0; c < 3; ++c)
    g.add(fmt::format("Channel {} ({})", c, names[c]), fmt::format("core_channel_{}.png", c),
          channel(card, c), "one channel of the test card as grey",
          fmt::format("viscomp channel core_test_card.png core_channel_{}.png --pick {}", c,
                      names[c][0]));
}

void line_pictures(DemoGallery& g) {
  // A star of lines through every octant, Bresenham and Wu side by side.
  const Index n = 257;
  Image<u8> hard = canvas(n, n), soft = canvas(n, n);
  const double c = 128;
  for (int k = 0; k < 48; ++k) {
    const double a = 2 * std::numbers::pi * k / 48;
    const Point end{Index(std::lround(c + 120 * std::cos(a))),
                    Index(std::lround(c + 120 * std::sin(a)))};
    const Colour col{255, double(80 + 3 * k), double(255 - 4 * k)};
    raster::draw_line(hard.view(), {Index(c), Index(c)}, end, col);
    raster::draw_line_aa(soft.view(), PointF{c, c},
                         PointF{c + 120 * std::cos(a), c + 120 * std::sin(a)}, col);
  }
  g.add("Bresenham lines of all slopes", "raster_lines.png", hard.clone(),
        "48 lines from the centre, 7.5 degrees apart: integer steps along the long axis");
  g.add("Xiaolin Wu anti-aliased lines", "raster_lines_aa.png", soft.clone(),
        "the same star; each column splits the line between two pixels by distance");
  // Close-up of one shallow line in both methods.
  Image<u8> zoom = canvas(64, 20, 255);
  raster::draw_line(zoom.view().sub({0, 0, 64, 10}), {2, 2}, {61, 8}, {0, 0, 0});
  raster::draw_line_aa(zoom.view().sub({0, 10, 64, 10}), PointF{2, 2}, PointF{61, 8}, {0, 0, 0});
  g.add("Close-up: Bresenham (top) and Wu (bottom)", "raster_lines_zoom.png",
        enlarge(zoom.cview(), 8), "slope 6/59, enlarged 8 times");
}

void circle_pictures(DemoGallery& g) {
  Image<u8> img = canvas(257, 257);
  for (Index r = 8; r <= 120; r += 16)
    raster::fill_circle(img.view(), {128, 128}, r - 8, {double(r), 40, 90});
  for (Index r = 8; r <= 128; r += 8)
    raster::draw_circle(img.view(), {128, 128}, r, {255, 230, 120});
  g.add("Midpoint circles", "raster_circles.png", std::move(img),
        "outlines of radius 8..128 (the nearest pixel to the circle in each column) over "
        "filled discs");
}

void polygon_pictures(DemoGallery& g) {
  // A pentagram and two overlapping squares: the fill rules differ where the winding number
  // is 2.
  std::vector<raster::Contour> shapes(1);
  for (int k = 0; k < 5; ++k) {
    const double a = -std::numbers::pi / 2 + 2 * std::numbers::pi * (2 * k % 5) / 5;
    shapes[0].push_back({100 + 90 * std::cos(a), 105 + 90 * std::sin(a)});
  }
  // Two overlapping squares running the same way round: winding number 2 where they overlap.
  shapes.push_back({{205, 20}, {295, 20}, {295, 110}, {205, 110}});
  shapes.push_back({{245, 75}, {325, 75}, {325, 195}, {245, 195}});
  for (auto rule : {raster::FillRule::EvenOdd, raster::FillRule::NonZero}) {
    Image<u8> img = canvas(340, 215, 250);
    raster::fill_polygon(img.view(), shapes, rule, {40, 110, 200});
    const bool eo = rule == raster::FillRule::EvenOdd;
    g.add(eo ? "Scanline fill, even-odd rule" : "Scanline fill, non-zero winding rule",
          eo ? "raster_fill_evenodd.png" : "raster_fill_nonzero.png", std::move(img),
          eo ? "inside where a ray crosses the boundary an odd number of times"
             : "inside where the winding number is not zero: the centre of the star and the "
               "overlap are filled");
  }
}

void clip_pictures(DemoGallery& g) {
  Image<u8> img = canvas(320, 240, 20);
  const raster::ClipWindow w{70, 50, 250, 190};
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> ux(0, 319), uy(0, 239);
  for (int i = 0; i < 40; ++i) {
    const PointF a{ux(rng), uy(rng)}, b{ux(rng), uy(rng)};
    raster::draw_line_aa(img.view(), a, b, {90, 90, 90});  // the whole segment, dim
    if (const auto s = raster::clip_line_liang_barsky(a, b, w))
      raster::draw_line_aa(img.view(), s->a, s->b, {255, 210, 60});  // the part inside
  }
  raster::draw_rect(img.view(), {70, 50, 181, 141}, {80, 200, 255});
  g.add("Line clipping (Liang-Barsky)", "raster_clip_lines.png", img.clone(),
        "random segments in grey, the parts inside the blue window in yellow (Cohen-Sutherland "
        "gives the same)");

  Image<u8> poly = canvas(320, 240, 20);
  std::vector<PointF> star;
  for (int k = 0; k < 10; ++k) {
    const double a = 2 * std::numbers::pi * k / 10, r = k % 2 ? 50 : 115;
    star.push_back({170 + r * std::cos(a), 110 + r * std::sin(a)});
  }
  const std::vector<raster::Contour> whole{star};
  raster::fill_polygon(poly.view(), whole, raster::FillRule::NonZero, {70, 70, 70});
  const std::vector<raster::Contour> clipped{raster::clip_polygon(star, w)};
  raster::fill_polygon(poly.view(), clipped, raster::FillRule::NonZero, {230, 120, 60});
  raster::draw_rect(poly.view(), {70, 50, 181, 141}, {80, 200, 255});
  g.add("Polygon clipping (Sutherland-Hodgman)", "raster_clip_polygon.png", std::move(poly),
        fmt::format("a concave star clipped to the window: {} vertices in, {} out", star.size(),
                    clipped[0].size()));
}

const bool registered =
    register_demo_section({"Core: images, conversion and 2D raster", 10, [](DemoGallery& g) {
                             core_pictures(g);
                             line_pictures(g);
                             circle_pictures(g);
                             polygon_pictures(g);
                             clip_pictures(g);
                           }});

}  // namespace
}  // namespace vc::cli::demo_core
