// viscomp negate IN OUT: I' = M - I.
#include "imgproc1_cli.hpp"
#include "vc/imgproc/point_ops.hpp"

namespace vc::cli::cmd_negate {
namespace {
const bool registered =
    register_command({"negate", Chapter::Point, "Invert every pixel: I' = max - I",
                      "viscomp negate in.png out.png", [](CLI::App& app) -> Runner {
                        auto o = std::make_shared<ip1::IoOptions>();
                        ip1::add_io(app, *o);
                        return [o] {
                          ip1::run_image_command("negate", *o, [](const AnyImage& img) {
                            return ip1::apply_typed("negate", img, [](auto v) {
                              using T = typename decltype(v)::element_type;
                              return imgproc::negate<T>(v);
                            });
                          });
                        };
                      }});
}  // namespace
}  // namespace vc::cli::cmd_negate
