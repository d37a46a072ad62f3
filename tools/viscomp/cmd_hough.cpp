// viscomp hough IN OUT.png --lines | --segments | --circles [...]: the Hough transforms for
// lines, segments and circles, as cv::HoughLines, cv::HoughLinesP and cv::HoughCircles, drawn
// over the input and printed (--csv, circles also --json); the accumulator of the standard
// transform as a picture (--accumulator).
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "imgproc1_cli.hpp"
#include "regions_cli.hpp"
#include "vc/imgproc/canny.hpp"
#include "vc/imgproc/channels.hpp"
#include "vc/imgproc/colour.hpp"
#include "vc/imgproc/hough_circles.hpp"
#include "vc/imgproc/hough_lines.hpp"
#include "vc/imgproc/hough_lines_p.hpp"
#include "vc/io/image_io.hpp"
#include "vc/raster/drawing.hpp"

namespace vc::cli::cmd_hough {
namespace {

struct Options {
  ip1::IoOptions io;
  bool lines = false, segments = false, circles = false, alt = false, csv = false;
  double rho = 1, theta_deg = 1;
  int threshold = -1;  // -1: 100 for lines, 50 for segments
  double min_theta_deg = 0, max_theta_deg = 180, srn = 0, stn = 0;
  double min_length = 0, max_gap = 0;
  std::uint64_t seed = imgproc::kOpenCVSeed;
  double dp = 1, min_dist = 0, param1 = 100, param2 = -1;  // min_dist 0: h / 8; param2 -1: default
  int min_radius = 0, max_radius = 0;
  std::string canny, accumulator, json, colour = "255,0,0";
  int thickness = 1;
};

constexpr double kDeg = 3.14159265358979323846 / 180;

// The edge points: Canny of the grey input with --canny LOW,HIGH, else the non-zero pixels.
Image<u8> edge_map(const AnyImage& input, const std::string& canny) {
  if (canny.empty()) return regions::foreground_mask(input);
  const Image<u8>& in = input.get<u8>();
  const std::vector<double> t = ip1::parse_list(canny, 2, "--canny");
  if (in.channels() == 1) return imgproc::canny(in.view(), t[0], t[1]);
  const Image<u8> grey =
      in.channels() >= 3 ? imgproc::rgb_to_grey(in.view()) : imgproc::extract_channel(in.view(), 0);
  return imgproc::canny(grey.view(), t[0], t[1]);
}

// The grey picture cv::HoughCircles takes: the input itself, its luma, or its first channel.
Image<u8> grey_of(const Image<u8>& in) {
  if (in.channels() == 1) return in.clone();
  if (in.channels() >= 3) return imgproc::rgb_to_grey(in.view());
  return imgproc::extract_channel(in.view(), 0);
}

// The circles as a JSON array of {x, y, r, votes}, the floats with their shortest digits.
std::string circles_json(const std::vector<imgproc::HoughCircle>& circles) {
  auto num = [](float v) { return std::strtod(fmt::format("{}", v).c_str(), nullptr); };
  nlohmann::json j = nlohmann::json::array();
  for (const auto& c : circles)
    j.push_back({{"x", num(c.x)}, {"y", num(c.y)}, {"r", num(c.r)}, {"votes", c.votes}});
  return j.dump(1) + "\n";
}

// The two ends of a polar line, far outside the picture (drawing clips them).
std::pair<raster::Point, raster::Point> line_ends(const imgproc::PolarLine& l, Index w, Index h) {
  const double c = std::cos(double(l.theta)), s = std::sin(double(l.theta));
  const double x0 = double(l.rho) * c, y0 = double(l.rho) * s, far = 2.0 * double(w + h);
  return {{Index(std::lround(x0 - far * s)), Index(std::lround(y0 + far * c))},
          {Index(std::lround(x0 + far * s)), Index(std::lround(y0 - far * c))}};
}

void run(const Options& o) {
  apply_common_options(o.io.common);
  if (int(o.lines) + int(o.segments) + int(o.circles) != 1)
    throw UsageError("give one of --lines, --segments and --circles");
  if (o.csv && o.io.out == "-")
    throw UsageError("--csv prints to stdout: OUT cannot be '-' as well");
  if (!o.accumulator.empty() && !o.lines)
    throw UsageError("--accumulator is the standard transform's: it needs --lines");
  if (!o.lines && (o.srn != 0 || o.stn != 0 || o.min_theta_deg != 0 || o.max_theta_deg != 180))
    throw UsageError("--srn, --stn, --min-theta and --max-theta are options of --lines");
  if (o.circles && (!o.canny.empty() || o.threshold >= 0))
    throw UsageError(
        "--circles takes a grey picture and --param1/--param2, not --canny or --threshold");
  if (!o.circles && (o.alt || !o.json.empty()))
    throw UsageError("--alt and --json are options of --circles");
  const std::vector<double> rgb = ip1::parse_list(o.colour, 3, "--colour");
  const AnyImage input = read_input(o.io.in);
  if (!input.holds<u8>())
    throw Error(ErrorCode::Unsupported, "hough", o.io.in, "needs an 8-bit image");
  const Image<u8>& in = input.get<u8>();
  const Image<u8> edges = o.circles ? Image<u8>() : edge_map(input, o.canny);
  Image<u8> out = regions::canvas(in);
  const raster::Colour colour{rgb[0], rgb[1], rgb[2], 255};
  const raster::Stroke stroke{o.thickness, raster::LineType::AntiAliased, 0};
  std::string csv;
  Image<u8> acc_picture;
  std::string json;
  std::size_t found = 0;
  if (o.lines) {
    imgproc::HoughLinesOptions h;
    h.rho = o.rho;
    h.theta = o.theta_deg * kDeg;
    h.threshold = o.threshold < 0 ? 100 : o.threshold;
    h.srn = o.srn;
    h.stn = o.stn;
    h.min_theta = o.min_theta_deg * kDeg;
    h.max_theta = o.max_theta_deg * kDeg;
    const auto lines =
        run_timed("hough", o.io.common, [&] { return imgproc::hough_lines(edges.view(), h); });
    if (!o.accumulator.empty())
      acc_picture = imgproc::accumulator_picture(imgproc::hough_line_accumulator(edges.view(), h),
                                                 h.srn == 0 && h.stn == 0
                                                     ? std::span<const imgproc::PolarLine>(lines)
                                                     : std::span<const imgproc::PolarLine>());
    csv = "rho,theta,votes\n";
    for (const imgproc::PolarLine& l : lines) {
      const auto [a, b] = line_ends(l, out.width(), out.height());
      raster::line(out.view(), a, b, colour, stroke);
      csv += fmt::format("{},{},{}\n", l.rho, l.theta, l.votes);
    }
    found = lines.size();
  } else if (o.circles) {
    imgproc::HoughCirclesOptions c;
    c.method =
        o.alt ? imgproc::HoughCirclesMethod::GradientAlt : imgproc::HoughCirclesMethod::Gradient;
    c.dp = o.dp;
    c.min_dist = o.min_dist > 0 ? o.min_dist : std::max(1.0, double(in.height()) / 8);
    c.param1 = o.param1;
    c.param2 = o.param2 >= 0 ? o.param2 : (o.alt ? 0.9 : 100);
    c.min_radius = o.min_radius;
    c.max_radius = o.max_radius;
    const Image<u8> grey = grey_of(in);
    const auto circles =
        run_timed("hough", o.io.common, [&] { return imgproc::hough_circles(grey.view(), c); });
    csv = "x,y,r,votes\n";
    for (const imgproc::HoughCircle& h : circles) {
      const raster::Point centre{Index(std::lround(h.x)), Index(std::lround(h.y))};
      raster::circle(out.view(), centre, Index(std::lround(h.r)), colour, stroke);
      raster::circle(out.view(), centre, 1, colour, {.thickness = raster::kFilled});
      csv += fmt::format("{},{},{},{}\n", h.x, h.y, h.r, h.votes);
    }
    if (!o.json.empty()) json = circles_json(circles);
    found = circles.size();
  } else {
    imgproc::HoughLinesPOptions p;
    p.rho = o.rho;
    p.theta = o.theta_deg * kDeg;
    p.threshold = o.threshold < 0 ? 50 : o.threshold;
    p.min_length = o.min_length;
    p.max_gap = o.max_gap;
    p.seed = o.seed;
    const auto segs =
        run_timed("hough", o.io.common, [&] { return imgproc::hough_lines_p(edges.view(), p); });
    csv = "x0,y0,x1,y1\n";
    for (const imgproc::Segment& s : segs) {
      raster::line(out.view(), {s.x0, s.y0}, {s.x1, s.y1}, colour, stroke);
      csv += fmt::format("{},{},{},{}\n", s.x0, s.y0, s.x1, s.y1);
    }
    found = segs.size();
  }
  // Everything is computed before anything is written: a failure leaves no output behind.
  write_output(o.io.out, AnyImage(std::move(out)));
  if (!o.accumulator.empty()) write_output(o.accumulator, AnyImage(std::move(acc_picture)));
  if (!o.json.empty())
    io::write_file_atomic(o.json, std::as_bytes(std::span<const char>(json.data(), json.size())));
  if (o.csv)
    std::cout << csv;
  else
    report_stream(o.io.out) << (o.lines     ? "lines: "
                                : o.circles ? "circles: "
                                            : "segments: ")
                            << found << "\n";
}

const bool registered = register_command(
    {"hough", Chapter::Features,
     "Hough transforms for lines (cv::HoughLines), segments (cv::HoughLinesP) and circles "
     "(cv::HoughCircles), drawn over the input; --csv prints them, --accumulator saves the "
     "(rho, theta) votes as a picture",
     "viscomp hough photo.jpg lines.png --lines --canny 50,150 --threshold 120 "
     "--accumulator acc.png --csv > lines.csv\n"
     "  viscomp hough coins.png found.png --circles --dp 1.5 --min-dist 15 --param1 120 "
     "--param2 25 --min-radius 10 --max-radius 40 --json circles.json",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, o->io);
       app.add_flag("--lines", o->lines,
                    "Standard transform: lines rho = x cos(theta) + y sin(theta)");
       app.add_flag("--segments", o->segments, "Probabilistic transform: line segments");
       app.add_flag("--circles", o->circles,
                    "Circles by the gradient method (cv::HoughCircles, HOUGH_GRADIENT) of the "
                    "grey input");
       app.add_flag("--alt", o->alt,
                    "With --circles: OpenCV's HOUGH_GRADIENT_ALT (--param2 is then the "
                    "perfectness, below 1; default 0.9)");
       app.add_option("--dp", o->dp, "Image pixels per accumulator cell (--circles; default 1)");
       app.add_option("--min-dist", o->min_dist,
                      "Least distance between centres, pixels (--circles; default height / 8)");
       app.add_option("--param1", o->param1, "Canny's high threshold (--circles; default 100)");
       app.add_option("--param2", o->param2,
                      "Votes a centre and a circle must exceed (--circles; default 100)");
       app.add_option("--min-radius", o->min_radius, "Smallest radius, pixels (--circles; 0)");
       app.add_option("--max-radius", o->max_radius,
                      "Largest radius, pixels (--circles; 0: the image's larger side, -1: centres "
                      "only)");
       app.add_option("--json", o->json,
                      "Write the circles to a JSON file: [{x, y, r, votes}, ...] (--circles)");
       app.add_option("--rho", o->rho, "Distance step, pixels (default 1)");
       app.add_option("--theta", o->theta_deg, "Angle step, degrees (default 1)");
       app.add_option("--threshold", o->threshold,
                      "Votes a line must exceed (--lines, default 100) or reach (--segments, "
                      "default 50)")
           ->check(CLI::NonNegativeNumber);
       app.add_option("--min-theta", o->min_theta_deg, "Smallest angle, degrees (--lines; 0)");
       app.add_option("--max-theta", o->max_theta_deg, "Largest angle, degrees (--lines; 180)");
       app.add_option("--srn", o->srn, "Multi-scale distance divisor (--lines; with --stn)");
       app.add_option("--stn", o->stn, "Multi-scale angle divisor (--lines; with --srn)");
       app.add_option("--min-length", o->min_length, "Shortest segment kept, pixels (--segments)");
       app.add_option("--max-gap", o->max_gap, "Longest gap bridged, pixels (--segments)");
       app.add_option("--seed", o->seed,
                      "Random order of the points (--segments; default OpenCV's, whose segments "
                      "come out)");
       app.add_option("--canny", o->canny,
                      "LOW,HIGH: Canny edges of the grey input are the edge points (default: "
                      "the non-zero pixels of IN)");
       app.add_option("--accumulator", o->accumulator,
                      "Write the accumulator as a picture: theta across, rho down, the lines "
                      "ringed (--lines)");
       app.add_option("--colour", o->colour, "r,g,b of the drawn lines (default 255,0,0)");
       app.add_option("--thickness", o->thickness, "Of the drawn lines, pixels (default 1)")
           ->check(CLI::Range(1, 64));
       app.add_flag("--csv", o->csv,
                    "Print to stdout a header and one row per result: rho,theta,votes (theta in "
                    "radians, OpenCV's order), x0,y0,x1,y1 or x,y,r,votes");
       app.footer(app.get_footer() +
                  "\n\nAn 8-bit input. For lines and segments, edge points are the pixels with any "
                  "channel non-zero, or with --canny the Canny edges of its grey version; for "
                  "circles the input is a grey picture (colour is converted to grey), as "
                  "cv::HoughCircles takes it. The results are drawn over the input (grey "
                  "becomes RGB); circles with a dot at the centre. Without --csv the count is "
                  "printed.");
       return [o] { run(*o); };
     }});

}  // namespace
}  // namespace vc::cli::cmd_hough
