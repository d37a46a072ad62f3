// viscomp canny IN OUT --low L --high H [--ksize K] [--l2]: Canny edges as OpenCV
// (aperture 3 and the L1 gradient by default). 8-bit input; 255 = edge.
#include <memory>

#include "command.hpp"
#include "vc/imgproc/canny.hpp"

namespace vc::cli::cmd_canny {
namespace {

struct CannyCliOptions {
  std::string in, out;
  double low = 0, high = 0;
  int ksize = 3;
  bool l2 = false;
  CommonOptions common;
};

const bool registered = register_command(
    {"canny", Chapter::Edges, "Canny edge detector (Sobel, NMS, hysteresis) as OpenCV's cv::Canny",
     "viscomp canny in.png edges.png --low 50 --high 150", [](CLI::App& app) -> Runner {
       auto o = std::make_shared<CannyCliOptions>();
       app.add_option("IN", o->in, "Input image, 8-bit ('-' for stdin)")->required();
       app.add_option("OUT", o->out, "Output edge map ('-' for stdout)")->required();
       app.add_option("--low", o->low, "Lower hysteresis threshold")->required();
       app.add_option("--high", o->high, "Upper hysteresis threshold")->required();
       app.add_option("--ksize", o->ksize, "Sobel aperture: 3 (default), 5 or 7");
       app.add_flag("--l2", o->l2, "L2 gradient magnitude (default L1: |dx| + |dy|)");
       add_common_options(app, o->common);
       return [o] {
         apply_common_options(o->common);
         AnyImage image = read_input(o->in);
         if (!image.holds<u8>())
           throw Error(ErrorCode::Unsupported, "canny", o->in, "needs an 8-bit image");
         AnyImage result = run_timed("canny", o->common, [&] {
           return AnyImage(imgproc::canny(image.get<u8>().view(), o->low, o->high,
                                          imgproc::CannyOptions{o->ksize, o->l2}));
         });
         write_output(o->out, result);
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_canny
