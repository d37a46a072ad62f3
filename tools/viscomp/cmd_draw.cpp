// viscomp draw IN OUT --line ... --circle ... --text ... : shapes and text drawn over a picture,
// in the order given, with the OpenCV-style drawing of vc::raster (drawing.hpp, text.hpp).
#include <cmath>
#include <map>
#include <variant>

#include "imgproc1_cli.hpp"
#include "vc/raster/drawing.hpp"
#include "vc/raster/text.hpp"

namespace vc::cli::cmd_draw {
namespace {

using raster::Point;

// The pen: every style option changes it for the shape it follows (or, before the first
// shape, for all) and the shapes after it.
struct Pen {
  raster::Colour colour{255, 255, 255, 255};
  std::size_t colour_values = 1;  // how many --colour gave
  int thickness = 1;
  raster::LineType type = raster::LineType::Eight;
  bool fill = false;
  raster::FontChoice font;
  double scale = 1.0;
  Point at{10, 30};
};

struct Shape {
  std::string kind;  // the option name without "--"
  std::vector<double> values;
  std::string text;
  Pen pen;
};

struct Options {
  ip1::IoOptions io;
  std::map<std::string, std::vector<std::string>> values;  // per option, in order
  int aa = 0, fill = 0, outline = 0;
};

Index coord(double v, const std::string& option) {
  if (!(std::abs(v) <= double(raster::kMaxCoord)))
    throw UsageError(option + ": coordinates must be within +-2^29");
  return Index(std::llround(v));
}

std::vector<Point> points(const std::vector<double>& v, const std::string& option) {
  std::vector<Point> p;
  for (std::size_t i = 0; i + 1 < v.size(); i += 2)
    p.push_back({coord(v[i], option), coord(v[i + 1], option)});
  return p;
}

void want(bool ok, const std::string& option, const std::string& what) {
  if (!ok) throw UsageError(option + " wants " + what);
}

// The pen's colour in the image's channels: one value is grey in every channel; on a
// one-channel image r,g,b is its luma (Rec. 601).
raster::Colour colour_for(const raster::Colour& c, std::size_t given, int channels) {
  if (given == 1) return {c[0], c[0], c[0], c[0]};
  if (channels == 1) return {0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2], 0, 0, 0};
  return c;
}

// Reads the options in command-line order into shapes with the pen of their moment.
std::vector<Shape> collect(const Options& o, const CLI::App& app) {
  std::vector<Shape> shapes;
  Pen pen;
  std::map<std::string, std::size_t> used;
  for (const CLI::Option* opt : app.parse_order()) {
    const std::string name = opt->get_name().substr(2);
    const std::string option = "--" + name;
    if (name == "aa") {
      pen.type = raster::LineType::AntiAliased;
    } else if (name == "fill") {
      pen.fill = true;
    } else if (name == "outline") {
      pen.fill = false;
    } else {
      const auto it = o.values.find(name);
      if (it == o.values.end()) continue;  // IN, OUT, --threads, --bench
      const std::string& text = it->second.at(used[name]++);
      if (name == "text") {
        shapes.push_back({name, {}, text, pen});
        continue;
      }
      if (name == "font") {
        const auto font = raster::font_by_name(text);
        if (!font) throw UsageError("--font: unknown font '" + text + "' (see --help)");
        pen.font = *font;
        if (!shapes.empty()) shapes.back().pen = pen;
        continue;
      }
      const std::vector<double> v = ip1::parse_numbers(text, option);
      if (name == "colour") {
        want(v.size() == 1 || v.size() == 3 || v.size() == 4, option, "1, 3 or 4 values");
        pen.colour = {v[0], v.size() > 1 ? v[1] : v[0], v.size() > 2 ? v[2] : v[0],
                      v.size() > 3 ? v[3] : 255};
        pen.colour_values = v.size();
      } else if (name == "thickness") {
        want(
            v.size() == 1 && v[0] >= 1 && v[0] <= raster::kMaxThickness && v[0] == std::floor(v[0]),
            option, "a whole number in 1..32767");
        pen.thickness = int(v[0]);
      } else if (name == "scale") {
        want(v.size() == 1 && v[0] > 0 && v[0] <= 1000, option, "one number in (0, 1000]");
        pen.scale = v[0];
      } else if (name == "at") {
        want(v.size() == 2, option, "x,y");
        pen.at = points(v, option)[0];
      } else {
        // A shape: check its numbers now, so a bad one is a usage error before any drawing.
        const std::size_t n = v.size();
        if (name == "line" || name == "arrow" || name == "rect")
          want(n == 4, option, "x0,y0,x1,y1");
        else if (name == "circle")
          want(n == 3 && v[2] >= 0, option, "x,y,r with r >= 0");
        else if (name == "ellipse")
          want((n == 4 || n == 5 || n == 7) && v[2] >= 0 && v[3] >= 0, option,
               "x,y,a,b[,angle[,start,end]] with a, b >= 0");
        else if (name == "polygon" || name == "polyline")
          want(n >= 4 && n % 2 == 0, option, "x0,y0,x1,y1,... (two points or more)");
        else if (name == "marker")
          want(n == 2 || n == 3, option, "x,y[,size]");
        shapes.push_back({name, v, {}, pen});
        continue;
      }
    }
    // A style option also applies to the shape it follows.
    if (!shapes.empty()) shapes.back().pen = pen;
  }
  return shapes;
}

template <PixelType T>
void draw(ImageView<T> v, const Shape& s) {
  const raster::Colour c = colour_for(s.pen.colour, s.pen.colour_values, v.channels());
  const raster::Stroke stroke{s.pen.fill ? raster::kFilled : s.pen.thickness, s.pen.type, 0};
  const raster::Stroke line_stroke{s.pen.thickness, s.pen.type, 0};
  const std::string option = "--" + s.kind;
  const auto& x = s.values;
  if (s.kind == "line") {
    const auto p = points(x, option);
    raster::line(v, p[0], p[1], c, line_stroke);
  } else if (s.kind == "arrow") {
    const auto p = points(x, option);
    raster::arrowed_line(v, p[0], p[1], c, line_stroke);
  } else if (s.kind == "rect") {
    const auto p = points(x, option);
    raster::rectangle(v, p[0], p[1], c, stroke);
  } else if (s.kind == "circle") {
    raster::circle(v, {coord(x[0], option), coord(x[1], option)}, coord(x[2], option), c, stroke);
  } else if (s.kind == "ellipse") {
    const double angle = x.size() > 4 ? x[4] : 0, a0 = x.size() > 5 ? x[5] : 0,
                 a1 = x.size() > 6 ? x[6] : 360;
    raster::ellipse(v, {coord(x[0], option), coord(x[1], option)},
                    {coord(x[2], option), coord(x[3], option)}, angle, a0, a1, c, stroke);
  } else if (s.kind == "polygon" || s.kind == "polyline") {
    const std::vector<std::vector<Point>> contour{points(x, option)};
    if (s.kind == "polygon" && s.pen.fill)
      raster::fill_poly(v, contour, c, raster::FillRule::EvenOdd, s.pen.type);
    else
      raster::polylines(v, contour, s.kind == "polygon", c, line_stroke);
  } else if (s.kind == "marker") {
    raster::draw_marker(v, {coord(x[0], option), coord(x[1], option)}, c, raster::Marker::Cross,
                        x.size() > 2 ? int(std::clamp(x[2], 0.0, 1e6)) : 20, s.pen.thickness,
                        s.pen.type);
  } else if (s.kind == "text") {
    raster::put_text(v, s.text, s.pen.at, s.pen.font, s.pen.scale, c, s.pen.thickness, s.pen.type);
  }
}

const bool registered = register_command(
    {"draw", Chapter::Drawing,
     "Draw lines, circles, ellipses, rectangles, polygons, markers, arrows and text on a "
     "picture (as OpenCV's drawing functions), in the order given",
     "viscomp draw in.png out.png --line 10,10,200,80 --colour 255,0,0 --thickness 3 --aa "
     "--circle 120,90,40 --fill --text \"Hello\" --at 20,150 --font complex --scale 1.5",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, o->io);
       app.footer(
           app.get_footer() + "\n\n" +
           "Shapes are drawn in the order given. Style options (--colour, --thickness, --aa, "
           "--fill, --outline, --font, --scale, --at) apply to the shape they follow and to the "
           "shapes after it; given before the first shape they set the start. Coordinates are "
           "pixels, (0,0) the top-left pixel's centre. Fonts: " +
           [] {
             std::string names;
             for (const auto n : raster::font_names())
               names += (names.empty() ? "" : ", ") + std::string(n);
             return names;
           }() +
           ".");
       const std::pair<const char*, const char*> shapes[] = {
           {"--line", "x0,y0,x1,y1: a line"},
           {"--arrow", "x0,y0,x1,y1: an arrow from the first point to the second"},
           {"--rect", "x0,y0,x1,y1: a rectangle with these corners"},
           {"--circle", "x,y,r: a circle"},
           {"--ellipse", "x,y,a,b[,angle[,start,end]]: an ellipse or arc (degrees)"},
           {"--polygon", "x0,y0,x1,y1,...: a closed polygon (filled with --fill)"},
           {"--polyline", "x0,y0,x1,y1,...: an open polyline"},
           {"--marker", "x,y[,size]: a cross marker"},
           {"--text", "TEXT: text (UTF-8) at --at, in --font at --scale"},
           {"--colour", "v | r,g,b | r,g,b,a: the colour in the image's scale (default white)"},
           {"--thickness", "N: line thickness in pixels (default 1)"},
           {"--at", "x,y: where --text starts (the left end of its baseline)"},
           {"--font", "NAME: the font of --text (default simplex)"},
           {"--scale", "S: the font scale (default 1)"},
       };
       for (const auto& [name, help] : shapes)
         app.add_option(name, o->values[std::string(name).substr(2)], help)
             ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
             ->allow_extra_args(false);
       app.add_flag("--aa", o->aa, "Anti-aliased lines and text from here on");
       app.add_flag("--fill", o->fill, "Fill rectangles, circles, ellipses, polygons from here on");
       app.add_flag("--outline", o->outline, "Outline them again (the default)");
       return [o, &app] {
         const std::vector<Shape> shapes = collect(*o, app);
         ip1::run_image_command("draw", o->io, [&](const AnyImage& img) {
           AnyImage out = img.clone();
           out.visit([&](auto& im) {
             for (const Shape& s : shapes) draw(im.view(), s);
           });
           return out;
         });
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_draw
