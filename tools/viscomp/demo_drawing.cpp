// The gallery's drawing section: every OpenCV-style primitive of vc::raster (drawing.hpp) and
// every font (font.hpp, text.hpp): the Hershey faces of cv::putText, GLUT's bitmap and stroke
// fonts, and the box drawn for a character a font lacks.
#include <fmt/format.h>

#include <string>
#include <vector>

#include "demo.hpp"
#include "vc/core/convert.hpp"
#include "vc/imgproc/resize.hpp"
#include "vc/raster/drawing.hpp"
#include "vc/raster/text.hpp"

namespace vc::cli::demo_drawing {
namespace {

using namespace vc::raster;

const Colour kInk{235, 235, 235, 255};
const Colour kLabel{160, 200, 255, 255};

Image<u8> dark_canvas(Index w, Index h) {
  Image<u8> img(w, h, 3);
  fill(img.view(), 28.0);
  return img;
}

void label(Image<u8>& img, const std::string& text, Point at) {
  put_text(img.view(), text, at, *font_by_name("helvetica-12"), 1, kLabel);
}

Image<u8> primitives() {
  Image<u8> img = dark_canvas(640, 480);
  const Stroke aa{1, LineType::AntiAliased, 0};
  // Lines: the three types, thicknesses 1, 3, 7.
  label(img, "line: LINE_4, LINE_8, LINE_AA; thickness 1, 3, 7", {10, 18});
  for (int t = 0; t < 3; ++t)
    for (int k = 0; k < 3; ++k) {
      const Index x = 10 + k * 70 + t * 210, th = std::array{1, 3, 7}[std::size_t(t)];
      line(img.view(), {x, 90}, {x + 55, 30}, {255, 120.0 + 60 * k, 60, 255},
           {int(th), LineType(k), 0});
    }
  // Circles and ellipses.
  label(img, "circle, ellipse, arcs: outline, thick, filled, anti-aliased", {10, 118});
  circle(img.view(), {50, 170}, 35, {90, 200, 255, 255});
  circle(img.view(), {130, 170}, 35, {90, 200, 255, 255}, {5, LineType::AntiAliased, 0});
  circle(img.view(), {210, 170}, 35, {90, 200, 255, 255}, {kFilled, LineType::AntiAliased, 0});
  ellipse(img.view(), {310, 170}, {50, 25}, 30, 0, 360, {255, 200, 80, 255}, {2});
  ellipse(img.view(), {420, 170}, {45, 35}, 0, 30, 300, {255, 200, 80, 255},
          {kFilled, LineType::AntiAliased, 0});
  ellipse(img.view(), {540, 170}, {60, 30}, -20, 200, 340, {255, 200, 80, 255},
          {3, LineType::AntiAliased, 0});
  // Rectangles, polylines, polygons.
  label(img, "rectangle, polylines, fill_poly (even-odd | non-zero), fill_convex_poly", {10, 230});
  rectangle(img.view(), Point{10, 245}, Point{90, 320}, {120, 255, 120, 255}, {3});
  rectangle(img.view(), Point{30, 265}, Point{70, 300}, {120, 255, 120, 255}, {kFilled});
  const std::vector<std::vector<Point>> zigzag{
      {{110, 320}, {130, 250}, {150, 320}, {170, 250}, {190, 320}}};
  polylines(img.view(), zigzag, false, {255, 255, 120, 255}, {2, LineType::AntiAliased, 0});
  const std::vector<Point> star{{280, 245}, {305, 320}, {240, 275}, {320, 275}, {255, 320}};
  for (int k = 0; k < 2; ++k) {
    std::vector<std::vector<Point>> s{star};
    for (Point& p : s[0]) p.x += 100 * k;
    fill_poly(img.view(), s, {255, 110, 110, 255}, k ? FillRule::NonZero : FillRule::EvenOdd,
              LineType::AntiAliased);
  }
  const std::vector<Point> hexagon{{500, 245}, {540, 260}, {540, 305},
                                   {500, 320}, {460, 305}, {460, 260}};
  fill_convex_poly(img.view(), hexagon, {200, 140, 255, 255}, LineType::AntiAliased);
  // Markers and arrows.
  label(img, "draw_marker (all seven), arrowed_line, sub-pixel (shift 4)", {10, 350});
  for (int m = 0; m < 7; ++m)
    draw_marker(img.view(), {Index(30 + 45 * m), 395}, {255, 255, 255, 255}, Marker(m), 24, 2,
                LineType::AntiAliased);
  for (int k = 0; k < 4; ++k)
    arrowed_line(img.view(), {340, Index(370 + 25 * k)}, {Index(420 + 30 * k), 380},
                 {255, 170, 60, 255}, aa, 0.2);
  for (int k = 0; k < 16; ++k)  // lines a sixteenth of a pixel apart
    line(img.view(), {Index(560 * 16), Index((362 + k) * 16 + k)},
         {Index(630 * 16), Index((362 + 40) * 16 + k * 3)}, kInk, {1, LineType::AntiAliased, 4});
  return img;
}

Image<u8> zoom(const Image<u8>& img, int k) {
  return imgproc::resize<u8>(img.cview(), {img.width() * k, img.height() * k},
                             imgproc::Interpolation::Nearest);
}

Image<u8> hershey_faces() {
  const std::vector<std::string_view> names = {
      "simplex",      "plain",          "duplex",         "complex",
      "triplex",      "complex-small",  "script-simplex", "script-complex",
      "plain-italic", "complex-italic", "triplex-italic", "complex-small-italic"};
  Image<u8> img = dark_canvas(720, 40 + 42 * Index(names.size()));
  Index y = 40;
  for (const auto name : names) {
    const FontChoice f = *font_by_name(name);
    label(img, std::string(name), {10, y - 8});
    put_text(img.view(), "The quick brown fox 0123456789 &?!", {180, y}, f, 0.8, kInk, 1,
             LineType::AntiAliased);
    y += 42;
  }
  return img;
}

Image<u8> bitmap_fonts() {
  const std::vector<std::string_view> names = {
      "8x13", "9x15", "times-10", "times-24", "helvetica-10", "helvetica-12", "helvetica-18"};
  Image<u8> img = dark_canvas(640, 30 + 34 * Index(names.size()));
  Index y = 30;
  for (const auto name : names) {
    const FontChoice f = *font_by_name(name);
    const BitmapFont font(f.bitmap_id);
    put_text(img.view(), std::string(name), {10, y}, f, 1, kLabel);
    put_text(img.view(), "GLUT bitmap: Hello, world! 0123 çé", {130, y}, f, 1, kInk);
    label(img, fmt::format("h={}", font.height()), {560, y});
    y += 34;
  }
  return img;
}

Image<u8> glut_stroke_fonts() {
  Image<u8> img = dark_canvas(720, 220);
  const std::string text = "GLUT Roman 123";
  for (int k = 0; k < 2; ++k) {
    const auto font = k ? GlutStrokeFont::MonoRoman : GlutStrokeFont::Roman;
    // GLUT's units (y up, cap height 100) scaled to 0.5 pixel, as glScalef would.
    const double s = 0.4, base_y = 80 + 100 * k;
    double pen = 10;
    for (const char c : text) {
      const auto g = glut_stroke_glyph(font, char32_t(c));
      std::vector<std::vector<Point>> strokes;
      for (const auto& st : g->strokes) {
        std::vector<Point> p;
        for (const PointF& q : st)
          p.push_back({Index(std::llround((pen + q.x * s) * 16)),
                       Index(std::llround((base_y - q.y * s) * 16))});
        strokes.push_back(std::move(p));
      }
      polylines(img.view(), strokes, false, kInk, {2, LineType::AntiAliased, 4});
      pen += g->advance * s;
    }
    label(img, k ? "GLUT_STROKE_MONO_ROMAN" : "GLUT_STROKE_ROMAN", {10, Index(base_y) + 22});
  }
  return img;
}

Image<u8> missing_glyphs() {
  Image<u8> img = dark_canvas(480, 110);
  put_text(img.view(), "naïve ∑ € 中文", {10, 45}, *font_by_name("complex"), 1.0, kInk, 1,
           LineType::AntiAliased);
  put_text(img.view(), "naïve ∑ € 中文", {10, 90}, *font_by_name("helvetica-18"), 1, kInk);
  return img;
}

const bool registered = register_demo_section(
    {"Drawing on images and fonts (vc::raster)", 15, [](DemoGallery& g) {
       const Image<u8> prim = primitives();
       g.add("OpenCV-style drawing", "drawing_primitives.png", prim.clone(),
             "line, circle, ellipse and arcs, rectangle, polylines, fill_poly, fill_convex_poly, "
             "markers, arrows: OpenCV 4.6's pixels byte for byte (tests/raster/"
             "drawing_oracle_test.cpp)");
       Image<u8> detail(120, 90, 3);
       for (Index y = 0; y < 90; ++y)
         for (Index x = 0; x < 120; ++x)
           for (int c = 0; c < 3; ++c) detail.at(x, y, c) = prim.at(x + 100, y + 10, c);
       g.add("Line types and thickness, enlarged 5x", "drawing_lines_zoom.png", zoom(detail, 5),
             "4-connected, 8-connected and anti-aliased (OpenCV's Gaussian filter, blended twice "
             "as OpenCV 4.6 does)");
       g.add("The Hershey faces of cv::putText", "drawing_hershey_faces.png", hershey_faces(),
             "put_text at scale 0.8, anti-aliased; plain and complex-small substitute glyphs "
             "Debian's Hershey data lack (docs/raster.md)");
       g.add("GLUT's bitmap fonts", "drawing_bitmap_fonts.png", bitmap_fonts(),
             "from the X11 core fonts freeglut's were captured from (xfonts-base, xfonts-75dpi)");
       g.add("GLUT's stroke fonts", "drawing_glut_stroke_fonts.png", glut_stroke_fonts(),
             "Hershey Roman Simplex in freeglut's units (cap height 100, glutStrokeHeight "
             "152.381), drawn at 0.4 pixel per unit");
       g.add("Characters a font lacks are boxes", "drawing_missing_glyphs.png", missing_glyphs(),
             "the Complex face has printable ASCII only; Helvetica 18 has ISO 8859-1");
     }});

}  // namespace
}  // namespace vc::cli::demo_drawing
