// viscomp contours IN OUT [--mode M] [--method none|simple] [--json FILE] [--chain]: the borders
// of the non-zero pixels with their nesting, as cv::findContours finds them, drawn over the
// input; --json writes the points and the hierarchy.
#include <fmt/format.h>

#include <memory>
#include <nlohmann/json.hpp>

#include "regions_cli.hpp"
#include "vc/imgproc/chain_code.hpp"
#include "vc/imgproc/find_contours.hpp"
#include "vc/io/image_io.hpp"
#include "vc/raster/drawing.hpp"

namespace vc::cli::cmd_contours {
namespace {

struct Options {
  std::string in, out, mode = "tree", method = "none", json;
  bool chain = false;
  int thickness = 1;
  CommonOptions common;
};

std::string to_json(const imgproc::Contours& c, bool chain) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < c.contours.size(); ++i) {
    nlohmann::json pts = nlohmann::json::array();
    for (const raster::Point& p : c.contours[i]) pts.push_back({p.x, p.y});
    const imgproc::ContourLinks& h = c.hierarchy[i];
    nlohmann::json e = {{"points", std::move(pts)}, {"hole", bool(c.is_hole[i])}, {"next", h[0]},
                        {"previous", h[1]},         {"first_child", h[2]},        {"parent", h[3]}};
    if (chain) e["chain"] = imgproc::to_string(imgproc::chain_code(c.contours[i]));
    list.push_back(std::move(e));
  }
  return nlohmann::json{{"contours", std::move(list)}}.dump() + "\n";
}

void run(const Options& o) {
  apply_common_options(o.common);
  if (o.chain && o.json.empty()) throw UsageError("--chain is written into --json FILE");
  if (o.chain && o.method != "none")
    throw UsageError("--chain needs every border pixel: --method none");
  const AnyImage input = read_input(o.in);
  const Image<u8> mask = regions::foreground_mask(input);
  const imgproc::Contours c = run_timed("contours", o.common, [&] {
    return imgproc::find_contours(mask.view(), *imgproc::parse_contour_mode(o.mode),
                                  *imgproc::parse_contour_approx(o.method));
  });
  // Outer borders green, holes red, over the input (or the mask, for inputs deeper than 8 bits).
  Image<u8> out = regions::canvas(input.holds<u8>() ? input.get<u8>() : mask);
  const raster::Stroke stroke{o.thickness, raster::LineType::Eight, 0};
  for (std::size_t i = 0; i < c.contours.size(); ++i)
    raster::polylines(
        out.view(), std::span(&c.contours[i], 1), true,
        c.is_hole[i] ? raster::Colour{255, 0, 0, 255} : raster::Colour{0, 255, 0, 255}, stroke);
  const std::string json = o.json.empty() ? std::string() : to_json(c, o.chain);
  // Everything is computed before anything is written: a failure leaves no output behind.
  write_output(o.out, AnyImage(std::move(out)));
  if (!o.json.empty())
    io::write_file_atomic(o.json, std::as_bytes(std::span<const char>(json.data(), json.size())));
  std::size_t holes = 0;
  for (bool h : c.is_hole) holes += h;
  report_stream(o.out) << "contours: " << c.contours.size() << " (holes: " << holes << ")\n";
}

const bool registered = register_command(
    {"contours", Chapter::Regions,
     "Borders of the non-zero pixels and their nesting (cv::findContours: Suzuki-Abe), drawn "
     "over the image; --json writes points and hierarchy",
     "viscomp threshold coins.png - --otsu | viscomp contours - drawn.png --mode ccomp "
     "--method simple --json contours.json",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       app.add_option("IN", o->in, "Input image ('-' for stdin); non-zero pixels are foreground")
           ->required();
       app.add_option("OUT", o->out, "The borders drawn over the input ('-' for stdout)")
           ->required();
       app.add_option("--mode", o->mode,
                      "external (outermost outer borders), list (all, flat), ccomp (two "
                      "levels), tree (full nesting; default)")
           ->check(CLI::IsMember({"external", "list", "ccomp", "tree"}));
       app.add_option("--method", o->method,
                      "none (every border pixel; default) or simple (only where the border "
                      "turns)")
           ->check(CLI::IsMember({"none", "simple"}));
       app.add_option("--json", o->json,
                      "Write {\"contours\": [{\"points\": [[x, y], ...], \"hole\", \"next\", "
                      "\"previous\", \"first_child\", \"parent\"}, ...]} in OpenCV's order "
                      "(indices into the list, -1 for none)");
       app.add_flag("--chain", o->chain,
                    "Add each border's Freeman chain code (course convention: 0 = up, "
                    "clockwise) to the JSON as \"chain\" (--method none)");
       app.add_option("--thickness", o->thickness, "Of the drawn borders, pixels (default 1)")
           ->check(CLI::Range(1, 64));
       add_common_options(app, o->common);
       app.footer(app.get_footer() +
                  "\n\nOuter borders are drawn green, holes red. Prints the number of "
                  "contours.");
       return [o] { run(*o); };
     }});

}  // namespace
}  // namespace vc::cli::cmd_contours
