// viscomp gamma IN OUT --gamma G: I' = M (I / M)^G.
#include "imgproc1_cli.hpp"
#include "vc/imgproc/point_ops.hpp"

namespace vc::cli::cmd_gamma {
namespace {
struct Options : ip1::IoOptions {
  double gamma = 1;
};
const bool registered = register_command(
    {"gamma", Chapter::Point, "Gamma correction: I' = max (I / max)^G",
     "viscomp gamma in.png out.png --gamma 0.5", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--gamma", o->gamma, "G > 0 (< 1 brightens shadows)")->required();
       return [o] {
         ip1::run_image_command("gamma", *o, [&](const AnyImage& img) {
           return ip1::apply_typed("gamma", img, [&](auto v) {
             using T = typename decltype(v)::element_type;
             return imgproc::gamma<T>(v, o->gamma);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_gamma
