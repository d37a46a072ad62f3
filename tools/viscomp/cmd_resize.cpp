// viscomp resize IN OUT (--size WxH | --scale S) [--interp nearest|linear|cubic|lanczos|area]
#include "imgproc1_cli.hpp"
#include "vc/imgproc/resize.hpp"

namespace vc::cli::cmd_resize {
namespace {
struct Options : ip1::IoOptions {
  std::string size, interp = "linear";
  double scale = 0;
};
const bool registered = register_command(
    {"resize", Chapter::Geometry,
     "Resize by reverse mapping (as cv::resize): nearest, linear, cubic, lanczos, area",
     "viscomp resize in.png out.png --scale 0.5 --interp area", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       auto* size = app.add_option("--size", o->size, "Output size WxH");
       auto* scale = app.add_option("--scale", o->scale, "Scale factor S > 0 (both axes)");
       app.add_option("--interp", o->interp, "nearest, linear (default), cubic, lanczos, area");
       return [o, size, scale] {
         if ((size->count() > 0) == (scale->count() > 0))
           throw UsageError("give exactly one of --size, --scale");
         const auto interp = ip1::parse_interp_option(o->interp);
         if (scale->count() && !(std::isfinite(o->scale) && o->scale > 0))
           throw UsageError("--scale must be a positive number");
         const Size2 fixed = size->count() ? ip1::parse_size(o->size, "--size") : Size2{};
         ip1::run_image_command("resize", *o, [&](const AnyImage& img) {
           Size2 s = fixed;
           if (scale->count()) {
             const double w = std::round(double(img.width()) * o->scale);
             const double h = std::round(double(img.height()) * o->scale);
             check_arg(w >= 1 && h >= 1 && w <= 65536 && h <= 65536, "resize", "scale",
                       "gives an output size outside 1..65536");
             s = {Index(w), Index(h)};
           }
           return ip1::apply_typed("resize", img, [&](auto v) {
             using T = typename decltype(v)::element_type;
             return imgproc::resize<T>(v, s, interp);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_resize
