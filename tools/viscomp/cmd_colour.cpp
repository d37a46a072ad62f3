// viscomp colour IN OUT --to hsv|hls|ycrcb|lab|xyz|rgb|grey [--from rgb|…]
#include "imgproc1_cli.hpp"
#include "vc/imgproc/colour.hpp"

namespace vc::cli::cmd_colour {
namespace {
struct Options : ip1::IoOptions {
  std::string to, from = "rgb";
};
const bool registered = register_command(
    {"colour", Chapter::Colour,
     "Convert between RGB and HSV, HLS, YCrCb, CIE L*a*b*, XYZ or grey (OpenCV's ranges)",
     "viscomp colour in.png hsv.png --to hsv   |   viscomp colour hsv.png back.png --from hsv --to "
     "rgb",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--to", o->to, "Target space: rgb, grey, hsv, hls, ycrcb, lab, xyz")
           ->required();
       app.add_option("--from", o->from, "Source space (default rgb); one side must be rgb");
       return [o] {
         const auto to = imgproc::parse_colour_space(o->to);
         const auto from = imgproc::parse_colour_space(o->from);
         if (!to) throw UsageError("unknown --to '" + o->to + "'");
         if (!from) throw UsageError("unknown --from '" + o->from + "'");
         ip1::run_image_command("colour", *o, [&](const AnyImage& img) {
           return ip1::apply_typed("colour", img, [&](auto v) {
             using T = typename decltype(v)::element_type;
             return imgproc::convert_colour<T>(v, *from, *to);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_colour
