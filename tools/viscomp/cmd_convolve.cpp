// viscomp convolve IN OUT --kernel "1,2,1;2,4,2;1,2,1": 2D linear filtering with any kernel.
// Convolution by default (the kernel is flipped); --correlate for correlation (what OpenCV's
// filter2D computes). --normalise divides the output by the sum of the weights.
#include <memory>

#include "command.hpp"
#include "vc/imgproc/convolve.hpp"
#include "vc/imgproc/kernel.hpp"

namespace vc::cli::cmd_convolve {
namespace {

struct ConvolveOptions {
  std::string in, out, kernel, border = "reflect101";
  bool normalise = false, correlate = false;
  double delta = 0;
  CommonOptions common;
};

const bool registered = register_command(
    {"convolve", Chapter::Filters,
     "Convolve (or correlate) with a kernel given as rows 'a,b,c;d,e,f;...'",
     "viscomp convolve in.png out.png --kernel \"1,2,1;2,4,2;1,2,1\" --normalise",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<ConvolveOptions>();
       app.add_option("IN", o->in, "Input image ('-' for stdin)")->required();
       app.add_option("OUT", o->out, "Output image ('-' for stdout)")->required();
       app.add_option("--kernel", o->kernel, "Weights: rows separated by ';', weights by ','")
           ->required();
       app.add_flag("--normalise,--normalize", o->normalise,
                    "Divide the result by the sum of the weights (one rounding at the end)");
       app.add_flag("--correlate", o->correlate,
                    "Correlation (no kernel flip, as OpenCV's filter2D) instead of convolution");
       app.add_option("--border", o->border,
                      "constant, replicate, reflect, reflect101 (default), wrap");
       app.add_option("--delta", o->delta, "Added to every result");
       add_common_options(app, o->common);
       return [o] {
         apply_common_options(o->common);
         const auto border = parse_border(o->border);
         if (!border) throw UsageError("unknown --border '" + o->border + "'");
         const imgproc::Kernel k = imgproc::parse_kernel(o->kernel);
         imgproc::FilterOptions f;
         f.border = *border;
         f.delta = o->delta;
         if (o->normalise) {
           const double s = imgproc::kernel_sum(k);
           check_arg(s != 0, "convolve", "kernel", "weights sum to zero, cannot --normalise");
           f.scale = 1.0 / s;
         }
         AnyImage image = read_input(o->in);
         AnyImage result = run_timed("convolve", o->common, [&] {
           return image.visit([&](const auto& img) -> AnyImage {
             using T = typename std::decay_t<decltype(img)>::value_type;
             return o->correlate ? imgproc::correlate<T, T>(img.view(), k, f)
                                 : imgproc::convolve<T, T>(img.view(), k, f);
           });
         });
         write_output(o->out, result);
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_convolve
