// viscomp contrast IN OUT --gain K [--bias B]: I' = clip(K I + B).
#include "imgproc1_cli.hpp"
#include "vc/imgproc/point_ops.hpp"

namespace vc::cli::cmd_contrast {
namespace {
struct Options : ip1::IoOptions {
  double gain = 1, bias = 0;
};
const bool registered = register_command(
    {"contrast", Chapter::Point, "Scale every pixel by K and add B, clipped to the range",
     "viscomp contrast in.png out.png --gain 1.5 --bias -20", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--gain", o->gain, "K >= 0")->required();
       app.add_option("--bias", o->bias, "B, in the image's units (default 0)");
       return [o] {
         ip1::run_image_command("contrast", *o, [&](const AnyImage& img) {
           return ip1::apply_typed("contrast", img, [&](auto v) {
             using T = typename decltype(v)::element_type;
             return imgproc::contrast<T>(v, o->gain, o->bias);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_contrast
