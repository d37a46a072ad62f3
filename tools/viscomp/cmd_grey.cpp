// viscomp grey IN OUT: RGB(A) to grey by the BT.601 weights (one-channel input passes).
#include "imgproc1_cli.hpp"
#include "vc/imgproc/channels.hpp"
#include "vc/imgproc/colour.hpp"

namespace vc::cli::cmd_grey {
namespace {
const bool registered = register_command(
    {"grey", Chapter::Colour,
     "RGB(A) to grey: Y = 0.299 R + 0.587 G + 0.114 B (BT.601, as cv::cvtColor)",
     "viscomp grey photo.jpg - | viscomp threshold - mask.png --otsu", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<ip1::IoOptions>();
       ip1::add_io(app, *o);
       return [o] {
         ip1::run_image_command("grey", *o, [](const AnyImage& img) {
           return ip1::apply_typed("grey", img, [](auto v) {
             using T = typename decltype(v)::element_type;
             // Grey stays grey; grey + alpha keeps the grey plane.
             if (v.channels() <= 2) return imgproc::extract_channel<T>(v, 0);
             return imgproc::rgb_to_grey<T>(v);
           });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_grey
