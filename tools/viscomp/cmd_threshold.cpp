// viscomp threshold IN OUT (--value T | --otsu | --percentile P | --triangle |
//                           --adaptive mean|gaussian --block B --c C)
//                          [--mode binary|inverse|truncate|tozero|tozero-inverse] [--max V]
// Prints the threshold chosen ("threshold: T = 117") on stdout (stderr when OUT is '-').
#include <ostream>

#include "imgproc1_cli.hpp"
#include "vc/imgproc/threshold.hpp"

namespace vc::cli::cmd_threshold {
namespace {
struct Options : ip1::IoOptions {
  double value = 0, percentile = 0, max = NAN, c = 0;
  bool otsu = false, triangle = false, bright = false;
  std::string adaptive, mode = "binary";
  int block = 11;
};
const bool registered = register_command(
    {"threshold", Chapter::Point, "Threshold: fixed, p-tile, Otsu, triangle or adaptive; prints T",
     "viscomp grey in.png - | viscomp threshold - mask.png --otsu", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       auto* value = app.add_option("--value", o->value, "Fixed threshold T");
       auto* otsu = app.add_flag("--otsu", o->otsu, "Otsu's threshold (8-bit, one channel)");
       auto* pct = app.add_option("--percentile", o->percentile,
                                  "p-tile: the object covers P % of the pixels (dark objects)");
       app.add_flag("--bright-object", o->bright, "p-tile: the object is the bright part");
       auto* tri = app.add_flag("--triangle", o->triangle, "Triangle threshold (Zack 1977)");
       auto* ad = app.add_option("--adaptive", o->adaptive, "Adaptive: mean or gaussian");
       app.add_option("--block", o->block, "Adaptive block size (odd, >= 3; default 11)");
       app.add_option("--c", o->c, "Adaptive constant C subtracted from the mean (default 0)");
       app.add_option("--mode", o->mode,
                      "binary (default), inverse, truncate, tozero, tozero-inverse");
       app.add_option("--max", o->max, "Value of 'on' pixels (default: the type's maximum)");
       return [o, value, otsu, pct, tri, ad] {
         apply_common_options(o->common);
         const int chosen = int(value->count() > 0) + int(otsu->count() > 0) +
                            int(pct->count() > 0) + int(tri->count() > 0) + int(ad->count() > 0);
         if (chosen != 1)
           throw UsageError(
               "give exactly one of --value, --otsu, --percentile, --triangle, "
               "--adaptive");
         const auto mode = imgproc::parse_threshold_mode(o->mode);
         if (!mode) throw UsageError("unknown --mode '" + o->mode + "'");
         imgproc::AdaptiveMethod method = imgproc::AdaptiveMethod::Mean;
         if (ad->count()) {
           if (o->adaptive == "gaussian")
             method = imgproc::AdaptiveMethod::Gaussian;
           else if (o->adaptive != "mean")
             throw UsageError("--adaptive wants mean or gaussian, got '" + o->adaptive + "'");
         }
         const AnyImage image = read_input(o->in);
         double chosen_t = o->value;
         const bool automatic = otsu->count() || pct->count() || tri->count() || ad->count();
         if (automatic && !image.holds<u8>())
           throw Error(ErrorCode::Unsupported, "threshold", "IN",
                       "automatic thresholds take 8-bit images");
         if (automatic && image.channels() != 1)
           throw Error(ErrorCode::InvalidArgument, "threshold", "IN",
                       "automatic thresholds take one channel (run `viscomp grey` first)");
         AnyImage result = run_timed("threshold", o->common, [&]() -> AnyImage {
           if (ad->count()) {
             const auto& g = image.get<u8>();
             return AnyImage(imgproc::adaptive_threshold(
                 g.view(), std::isnan(o->max) ? 255 : o->max, method, *mode, o->block, o->c));
           }
           if (otsu->count()) chosen_t = imgproc::otsu_threshold(image.get<u8>().view());
           if (tri->count()) chosen_t = imgproc::triangle_threshold(image.get<u8>().view());
           if (pct->count()) {
             check_arg(std::isfinite(o->percentile) && o->percentile > 0 && o->percentile < 100,
                       "threshold", "percentile", "must be in (0, 100)");
             chosen_t = imgproc::percentile_threshold(image.get<u8>().view(), o->percentile / 100,
                                                      o->bright);
           }
           return ip1::apply_typed("threshold", image, [&](auto v) {
             using T = typename decltype(v)::element_type;
             const double mx = std::isnan(o->max) ? full_scale<T>() : o->max;
             return imgproc::threshold<T>(v, chosen_t, mx, *mode);
           });
         });
         write_output(o->out, result);
         if (ad->count())
           report_stream(o->out) << "threshold: adaptive " << o->adaptive << " block " << o->block
                                 << " c " << o->c << "\n";
         else
           report_stream(o->out) << "threshold: T = " << chosen_t << "\n";
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_threshold
