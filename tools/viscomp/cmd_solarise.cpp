// viscomp solarise IN OUT [--threshold T]: I' = I > T ? M - I : I.
#include "imgproc1_cli.hpp"
#include "vc/imgproc/point_ops.hpp"

namespace vc::cli::cmd_solarise {
namespace {
struct Options : ip1::IoOptions {
  double threshold = NAN;
};
const bool registered = register_command(
    {"solarise", Chapter::Point, "Invert the pixels above T (default: half the range)",
     "viscomp solarise in.png out.png --threshold 128", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--threshold", o->threshold, "T in the image's units");
       return [o] {
         ip1::run_image_command("solarise", *o, [&](const AnyImage& img) {
           return ip1::apply_typed("solarise", img, [&](auto v) {
             using T = typename decltype(v)::element_type;
             const double half = std::is_same_v<T, f32> ? 0.5 : std::floor(full_scale<T>() / 2);
             return imgproc::solarise<T>(v, std::isnan(o->threshold) ? half : o->threshold);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_solarise
