// viscomp blur IN OUT (--box K | --gaussian SIGMA [--ksize K] | --median K |
//                      --bilateral D,SIGMA_COLOUR,SIGMA_SPACE): the smoothing filters.
#include <memory>
#include <sstream>

#include "command.hpp"
#include "vc/imgproc/filter.hpp"

namespace vc::cli::cmd_blur {
namespace {

struct BlurOptions {
  std::string in, out, bilateral, border = "reflect101";
  int box = 0, median = 0, ksize = 0;
  double gaussian = 0;
  CommonOptions common;
};

const bool registered = register_command(
    {"blur", Chapter::Filters, "Smooth an image: box, Gaussian, median or bilateral filter",
     "viscomp blur in.png out.png --gaussian 2   |  --box 5  |  --median 3  |  --bilateral 9,75,75",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<BlurOptions>();
       app.add_option("IN", o->in, "Input image ('-' for stdin)")->required();
       app.add_option("OUT", o->out, "Output image ('-' for stdout)")->required();
       auto* box = app.add_option("--box", o->box, "Mean over a K × K window (running sums)");
       auto* gauss =
           app.add_option("--gaussian", o->gaussian, "Gaussian blur with this sigma (pixels)");
       app.add_option("--ksize", o->ksize,
                      "Gaussian kernel size (odd; default from sigma as OpenCV)");
       auto* med = app.add_option("--median", o->median, "Median of a K × K window (K odd)");
       auto* bil = app.add_option("--bilateral", o->bilateral,
                                  "Bilateral filter: diameter,sigma_colour,sigma_space (u8)");
       app.add_option("--border", o->border,
                      "Border for box/Gaussian: constant, replicate, "
                      "reflect, reflect101 (default), wrap");
       add_common_options(app, o->common);
       return [o, box, gauss, med, bil] {
         apply_common_options(o->common);
         const int chosen = int(box->count() > 0) + int(gauss->count() > 0) +
                            int(med->count() > 0) + int(bil->count() > 0);
         if (chosen != 1)
           throw UsageError("give exactly one of --box, --gaussian, --median, --bilateral");
         const auto border = parse_border(o->border);
         if (!border) throw UsageError("unknown --border '" + o->border + "'");
         int d = 0;
         double sc = 0, ss = 0;
         if (bil->count()) {
           std::istringstream is(o->bilateral);
           char c1 = 0, c2 = 0;
           if (!(is >> d >> c1 >> sc >> c2 >> ss) || c1 != ',' || c2 != ',' || !is.eof())
             throw UsageError("--bilateral wants D,SIGMA_COLOUR,SIGMA_SPACE, got '" + o->bilateral +
                              "'");
         }
         AnyImage image = read_input(o->in);
         AnyImage result = run_timed("blur", o->common, [&] {
           return image.visit([&](const auto& img) -> AnyImage {
             using T = typename std::decay_t<decltype(img)>::value_type;
             if (box->count()) {
               check_arg(o->box >= 1, "blur", "box", "size must be >= 1");
               return imgproc::box_blur<T>(img.view(), o->box, *border);
             }
             if (gauss->count()) {
               Image<T> out(img.width(), img.height(), img.channels());
               imgproc::gaussian_blur<T>(
                   img.view(), out.view(),
                   imgproc::GaussianParams{o->gaussian, o->ksize, 0, 0, *border});
               return out;
             }
             if (med->count()) return imgproc::median_blur<T>(img.view(), o->median);
             if constexpr (std::is_same_v<T, u8>) {
               return imgproc::bilateral_filter(img.view(), d, sc, ss, *border);
             } else {
               throw Error(ErrorCode::Unsupported, "blur", "bilateral", "takes 8-bit images only");
             }
           });
         });
         write_output(o->out, result);
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_blur
