// viscomp shear IN OUT --kx A [--ky B]: x' = x + A y, y' = B x + y, output sized to fit.
#include "imgproc1_cli.hpp"
#include "vc/imgproc/geometry.hpp"

namespace vc::cli {
namespace {
struct Options : ip1::IoOptions {
  double kx = 0, ky = 0;
  std::string interp = "linear", border = "constant";
};
const bool registered = register_command(
    {"shear", "Shear: x' = x + kx y, y' = ky x + y (output grown to fit)",
     "viscomp shear in.png out.png --kx 0.3", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--kx", o->kx, "Horizontal shear A")->required();
       app.add_option("--ky", o->ky, "Vertical shear B (default 0)");
       app.add_option("--interp", o->interp, "nearest, linear (default), cubic, lanczos");
       app.add_option("--border", o->border, "Border mode (default constant)");
       return [o] {
         imgproc::WarpOptions wo;
         wo.interp = ip1::parse_interp_option(o->interp);
         wo.border = ip1::parse_border_option(o->border);
         ip1::run_image_command("shear", *o, [&](const AnyImage& img) {
           return ip1::apply_typed("shear", img, [&](auto v) {
             using T = typename decltype(v)::element_type;
             return imgproc::shear<T>(v, o->kx, o->ky, wo);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli
