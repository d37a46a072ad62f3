// viscomp brightness IN OUT --add B: I' = clip(I + B).
#include "imgproc1_cli.hpp"
#include "vc/imgproc/point_ops.hpp"

namespace vc::cli::cmd_brightness {
namespace {
struct Options : ip1::IoOptions {
  double add = 0;
};
const bool registered = register_command(
    {"brightness", Chapter::Point, "Add B to every pixel, clipped to the range",
     "viscomp brightness in.png out.png --add 40", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--add", o->add, "B, in the image's units (e.g. -255..255 for 8-bit)")
           ->required();
       return [o] {
         ip1::run_image_command("brightness", *o, [&](const AnyImage& img) {
           return ip1::apply_typed("brightness", img, [&](auto v) {
             using T = typename decltype(v)::element_type;
             return imgproc::brightness<T>(v, o->add);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_brightness
