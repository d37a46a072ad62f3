// viscomp warp IN OUT (--affine a,b,c,d,e,f | --perspective h11,…,h33) [--size WxH]
//                     [--interp …] [--border …]
// The matrix is the forward map (source -> destination), as cv::warpAffine takes it.
#include "imgproc1_cli.hpp"
#include "vc/imgproc/warp.hpp"

namespace vc::cli::cmd_warp {
namespace {
struct Options : ip1::IoOptions {
  std::string affine, perspective, size, interp = "linear", border = "constant";
};
const bool registered = register_command(
    {"warp", Chapter::Geometry,
     "Affine or perspective warp by a forward 2×3 / 3×3 matrix (reverse mapping)",
     "viscomp warp in.png out.png --affine 1,0.2,0,0,1,0   |   --perspective 1,0,0,0,1,0,0.001,0,1",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<Options>();
       ip1::add_io(app, *o);
       auto* aff = app.add_option("--affine", o->affine, "a,b,c,d,e,f: x' = ax+by+c, y' = dx+ey+f");
       auto* per = app.add_option("--perspective", o->perspective,
                                  "h11,…,h33 row by row (source -> destination)");
       app.add_option("--size", o->size, "Output WxH (default: the input's)");
       app.add_option("--interp", o->interp, "nearest, linear (default), cubic, lanczos");
       app.add_option("--border", o->border, "Border mode (default constant)");
       return [o, aff, per] {
         if ((aff->count() > 0) == (per->count() > 0))
           throw UsageError("give exactly one of --affine, --perspective");
         const auto v = aff->count() ? ip1::parse_list(o->affine, 6, "--affine")
                                     : ip1::parse_list(o->perspective, 9, "--perspective");
         math::Mat3d m = math::Mat3d::identity();
         for (std::size_t i = 0; i < v.size(); ++i) m(int(i / 3), int(i % 3)) = v[i];
         imgproc::WarpOptions wo;
         wo.interp = ip1::parse_interp_option(o->interp);
         wo.border = ip1::parse_border_option(o->border);
         if (!o->size.empty()) wo.size = ip1::parse_size(o->size, "--size");
         const bool affine = aff->count() > 0;
         ip1::run_image_command("warp", *o, [&](const AnyImage& img) {
           return ip1::apply_typed("warp", img, [&](auto view) {
             using T = typename decltype(view)::element_type;
             return affine ? imgproc::warp_affine<T>(view, m, wo)
                           : imgproc::warp_perspective<T>(view, m, wo);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_warp
