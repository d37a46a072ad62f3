// viscomp compare A B: MSE, PSNR and SSIM (Wang et al. 2004) between two images.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "command.hpp"
#include "vc/imgproc/quality.hpp"

namespace vc::cli::cmd_compare {
namespace {

struct CompareOptions {
  std::string a, b;
  CommonOptions common;
};

const bool registered = register_command(
    {"compare", Chapter::Files,
     "Print MSE, PSNR (dB) and SSIM between two images of the same size and type",
     "viscomp compare original.png noisy.png", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<CompareOptions>();
       app.add_option("A", o->a, "First image ('-' for stdin)")->required();
       app.add_option("B", o->b, "Second image")->required();
       add_common_options(app, o->common);
       return [o] {
         apply_common_options(o->common);
         const AnyImage a = read_input(o->a);
         const AnyImage b = read_input(o->b);
         check_arg(a.depth() == b.depth(), "compare", "B", "has a different bit depth than A");
         check_arg(
             a.width() == b.width() && a.height() == b.height() && a.channels() == b.channels(),
             "compare", "B", "has a different size or channel count than A");
         struct R {
           double mse, psnr, ssim;
         };
         const R r = run_timed("compare", o->common, [&] {
           return a.visit([&](const auto& ia) -> R {
             using T = typename std::decay_t<decltype(ia)>::value_type;
             const auto& ib = b.get<T>();
             return {imgproc::mse<T>(ia.view(), ib.view()), imgproc::psnr<T>(ia.view(), ib.view()),
                     imgproc::ssim<T>(ia.view(), ib.view())};
           });
         });
         std::cout << fmt::format(
             "mse: {:.6f}\npsnr: {}\nssim: {:.6f}\n", r.mse,
             std::isinf(r.psnr) ? std::string("inf") : fmt::format("{:.4f}", r.psnr), r.ssim);
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_compare
