// viscomp rotate IN OUT --angle DEG [--center x,y] [--interp …] [--border …] [--expand]
#include "imgproc1_cli.hpp"
#include "vc/imgproc/geometry.hpp"

namespace vc::cli::cmd_rotate {
namespace {
struct Options : ip1::IoOptions {
  double angle = 0;
  std::string center, interp = "linear", border = "constant";
  bool expand = false;
};
const bool registered = register_command(
    {"rotate", Chapter::Geometry,
     "Rotate counter-clockwise by DEG degrees about a point (reverse mapping)",
     "viscomp rotate in.png out.png --angle 30 --expand --interp cubic",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--angle", o->angle, "Degrees, counter-clockwise on screen")->required();
       app.add_option("--center", o->center, "Centre x,y in pixels (default: the image centre)");
       app.add_option("--interp", o->interp, "nearest, linear (default), cubic, lanczos");
       app.add_option("--border", o->border,
                      "constant (default, black), replicate, reflect, reflect101, wrap");
       app.add_flag("--expand", o->expand, "Grow the output to hold the whole rotated image");
       return [o] {
         imgproc::RotateOptions ro;
         ro.warp.interp = ip1::parse_interp_option(o->interp);
         ro.warp.border = ip1::parse_border_option(o->border);
         ro.expand = o->expand;
         if (!o->center.empty()) {
           const auto c = ip1::parse_list(o->center, 2, "--center");
           ro.cx = c[0], ro.cy = c[1];
         }
         if (!std::isfinite(o->angle)) throw UsageError("--angle must be a finite number");
         ip1::run_image_command("rotate", *o, [&](const AnyImage& img) {
           return ip1::apply_typed("rotate", img, [&](auto v) {
             using T = typename decltype(v)::element_type;
             return imgproc::rotate<T>(v, o->angle, ro);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_rotate
