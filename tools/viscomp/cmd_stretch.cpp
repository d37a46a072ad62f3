// viscomp stretch IN OUT [--percentile P]: linear min–max (or percentile) stretch.
#include "imgproc1_cli.hpp"
#include "vc/imgproc/point_ops.hpp"

namespace vc::cli::cmd_stretch {
namespace {
struct Options : ip1::IoOptions {
  double percentile = 0;
};
const bool registered = register_command(
    {"stretch", Chapter::Point,
     "Stretch each channel linearly so its min..max (or P..100-P percentiles) fill "
     "the range",
     "viscomp stretch in.png out.png --percentile 1", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       app.add_option("--percentile", o->percentile,
                      "P in [0, 50): ignore the P % darkest and "
                      "brightest pixels (default 0: min–max)");
       return [o] {
         ip1::run_image_command("stretch", *o, [&](const AnyImage& img) {
           return ip1::apply_typed("stretch", img, [&](auto v) {
             using T = typename decltype(v)::element_type;
             return imgproc::stretch<T>(v, o->percentile);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_stretch
