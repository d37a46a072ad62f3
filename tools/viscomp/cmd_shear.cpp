// viscomp shear IN OUT --kx A [--ky B]: x' = x + A y, y' = B x + y, output sized to fit.
#include "imgproc1_cli.hpp"
#include "vc/imgproc/geometry.hpp"

namespace vc::cli::cmd_shear {
namespace {
const bool registered = ip1::register_warp_command(
    "shear", "Shear: x' = x + kx y, y' = ky x + y (output grown to fit)",
    "viscomp shear in.png out.png --kx 0.3", {"--kx", "Horizontal shear A", true},
    {"--ky", "Vertical shear B (default 0)", false},
    [](auto v, double kx, double ky, const imgproc::WarpOptions& wo) {
      using T = typename decltype(v)::element_type;
      return imgproc::shear<T>(v, kx, ky, wo);
    });
}  // namespace
}  // namespace vc::cli::cmd_shear
