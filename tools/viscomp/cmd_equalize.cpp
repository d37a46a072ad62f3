// viscomp equalize IN OUT: histogram equalisation of each channel.
#include "imgproc1_cli.hpp"
#include "vc/imgproc/equalize.hpp"

namespace vc::cli::cmd_equalize {
namespace {
const bool registered = register_command(
    {"equalize", Chapter::Point, "Histogram equalisation of each channel (as cv::equalizeHist)",
     "viscomp equalize in.png out.png", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<ip1::IoOptions>();
       ip1::add_io(app, *o);
       return [o] {
         ip1::run_image_command("equalize", *o, [](const AnyImage& img) {
           return ip1::apply_typed("equalize", img,
                                   [](auto v) -> Image<typename decltype(v)::element_type> {
                                     using T = typename decltype(v)::element_type;
                                     if constexpr (std::is_same_v<T, f32>)
                                       throw Error(ErrorCode::Unsupported, "equalize", "IN",
                                                   "takes 8- or 16-bit images");
                                     else
                                       return imgproc::equalize_hist<T>(v);
                                   });
         });
       };
     }});
}  // namespace
}  // namespace vc::cli::cmd_equalize
