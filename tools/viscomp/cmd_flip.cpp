// viscomp flip IN OUT (--horizontal | --vertical | --both)
#include "imgproc1_cli.hpp"
#include "vc/imgproc/geometry.hpp"

namespace vc::cli::cmd_flip {
namespace {
struct Options : ip1::IoOptions {
  bool horizontal = false, vertical = false, both = false;
};
const bool registered = register_command(
    {"flip", Chapter::Geometry, "Mirror left-right (--horizontal), top-bottom (--vertical) or both",
     "viscomp flip in.png out.png --horizontal", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_flag("--horizontal", o->horizontal, "Mirror left and right");
       app.add_flag("--vertical", o->vertical, "Mirror top and bottom");
       app.add_flag("--both", o->both, "Both (a 180° rotation)");
       return [o] {
         if (int(o->horizontal) + int(o->vertical) + int(o->both) != 1)
           throw UsageError("give exactly one of --horizontal, --vertical, --both");
         const auto mode = o->horizontal ? imgproc::FlipMode::Horizontal
                           : o->vertical ? imgproc::FlipMode::Vertical
                                         : imgproc::FlipMode::Both;
         ip1::run_image_command("flip", *o, [&](const AnyImage& img) {
           return ip1::apply_typed("flip", img, [&](auto v) {
             using T = typename decltype(v)::element_type;
             return imgproc::flip<T>(v, mode);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_flip
