// viscomp translate IN OUT --dx X --dy Y: move the picture inside a same-size frame.
#include "imgproc1_cli.hpp"
#include "vc/imgproc/geometry.hpp"

namespace vc::cli {
namespace {
struct Options : ip1::IoOptions {
  double dx = 0, dy = 0;
  std::string interp = "linear", border = "constant";
};
const bool registered = register_command(
    {"translate", "Move the picture by (dx, dy) pixels (sub-pixel shifts interpolate)",
     "viscomp translate in.png out.png --dx 10 --dy -5.5", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--dx", o->dx, "Shift right in pixels")->required();
       app.add_option("--dy", o->dy, "Shift down in pixels")->required();
       app.add_option("--interp", o->interp, "nearest, linear (default), cubic, lanczos");
       app.add_option("--border", o->border, "Border mode (default constant)");
       return [o] {
         imgproc::WarpOptions wo;
         wo.interp = ip1::parse_interp_option(o->interp);
         wo.border = ip1::parse_border_option(o->border);
         ip1::run_image_command("translate", *o, [&](const AnyImage& img) {
           return ip1::apply_typed("translate", img, [&](auto v) {
             using T = typename decltype(v)::element_type;
             return imgproc::translate<T>(v, o->dx, o->dy, wo);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli
