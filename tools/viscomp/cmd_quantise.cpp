// viscomp quantise IN OUT --levels N: N evenly spaced grey levels.
#include "imgproc1_cli.hpp"
#include "vc/imgproc/point_ops.hpp"

namespace vc::cli::cmd_quantise {
namespace {
struct Options : ip1::IoOptions {
  int levels = 2;
};
const bool registered =
    register_command({"quantise", Chapter::Point, "Quantise each channel to N evenly spaced levels",
                      "viscomp quantise in.png out.png --levels 4", [](CLI::App& app) -> Runner {
                        auto o = std::make_shared<Options>();
                        ip1::add_io(app, *o);
                        app.add_option("--levels", o->levels, "N >= 2")->required();
                        return [o] {
                          ip1::run_image_command("quantise", *o, [&](const AnyImage& img) {
                            return ip1::apply_typed("quantise", img, [&](auto v) {
                              using T = typename decltype(v)::element_type;
                              return imgproc::quantise<T>(v, o->levels);
                            });
                          });
                        };
                      }});
}  // namespace
}  // namespace vc::cli::cmd_quantise
