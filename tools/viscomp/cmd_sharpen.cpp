// viscomp sharpen IN OUT --amount A --sigma S: unsharp masking.
#include <memory>

#include "command.hpp"
#include "vc/imgproc/sharpen.hpp"

namespace vc::cli::cmd_sharpen {
namespace {

struct SharpenOptions {
  std::string in, out;
  double amount = 1, sigma = 1;
  CommonOptions common;
};

const bool registered = register_command(
    {"sharpen", Chapter::Filters, "Unsharp mask: I + amount · (I - Gaussian_sigma(I))",
     "viscomp sharpen in.png out.png --amount 1.5 --sigma 2", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<SharpenOptions>();
       app.add_option("IN", o->in, "Input image ('-' for stdin)")->required();
       app.add_option("OUT", o->out, "Output image ('-' for stdout)")->required();
       app.add_option("--amount", o->amount, "Strength (>= 0, default 1)");
       app.add_option("--sigma", o->sigma, "Gaussian sigma in pixels (> 0, default 1)");
       add_common_options(app, o->common);
       return [o] {
         apply_common_options(o->common);
         AnyImage image = read_input(o->in);
         AnyImage result = run_timed("sharpen", o->common, [&] {
           return image.visit([&](const auto& img) -> AnyImage {
             using T = typename std::decay_t<decltype(img)>::value_type;
             return imgproc::unsharp_mask<T>(img.view(), o->amount, o->sigma);
           });
         });
         write_output(o->out, result);
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_sharpen
