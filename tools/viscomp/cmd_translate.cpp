// viscomp translate IN OUT --dx X --dy Y: move the picture inside a same-size frame.
#include "imgproc1_cli.hpp"
#include "vc/imgproc/geometry.hpp"

namespace vc::cli::cmd_translate {
namespace {
const bool registered = ip1::register_warp_command(
    "translate", "Move the picture by (dx, dy) pixels (sub-pixel shifts interpolate)",
    "viscomp translate in.png out.png --dx 10 --dy -5.5", {"--dx", "Shift right in pixels", true},
    {"--dy", "Shift down in pixels", true},
    [](auto v, double dx, double dy, const imgproc::WarpOptions& wo) {
      using T = typename decltype(v)::element_type;
      return imgproc::translate<T>(v, dx, dy, wo);
    });
}  // namespace
}  // namespace vc::cli::cmd_translate
