// viscomp edges IN OUT --op roberts|prewitt|sobel|scharr|laplacian|log|dog [--dx N --dy N]
//   [--ksize K] [--magnitude] [--threshold T]: gradient and edge images (8-bit output).
//   * no --magnitude, no --threshold: |∂^(dx+dy) I / ∂x^dx ∂y^dy| (Laplacian, LoG, DoG: |value|),
//     saturated to 0..255 (or 0..65535 for 16-bit input);
//   * --magnitude: sqrt(gx² + gy²) of the first derivatives;
//   * --threshold T: binary; with --magnitude, magnitude > T; for the first-derivative
//     operators without --magnitude, the course's rule |gx| > T OR |gy| > T; otherwise |value| > T.
#include <cmath>
#include <memory>

#include "command.hpp"
#include "vc/core/saturate.hpp"
#include "vc/imgproc/edges.hpp"
#include "vc/imgproc/gradient.hpp"

namespace vc::cli::cmd_edges {
namespace {

struct EdgesOptions {
  std::string in, out, op = "sobel";
  int dx = 1, dy = 0, ksize = 3;
  bool magnitude = false;
  double threshold = 0, sigma = 1.0, sigma2 = 0;
  CommonOptions common;
};

// |v| (or v > t as 255/0) into the input's type.
template <PixelType T>
Image<T> to_output(const Image<f32>& v, bool binary, double t) {
  Image<T> out(v.width(), v.height(), v.channels());
  for (Index y = 0; y < v.height(); ++y)
    for (Index i = 0; i < v.row_elements(); ++i) {
      const double a = std::abs(double(v.row(y)[i]));
      out.row(y)[i] = binary ? (a > t ? T(full_scale<T>()) : T(0)) : saturate<T>(a);
    }
  return out;
}

const bool registered = register_command(
    {"edges", Chapter::Edges,
     "Gradients and edges: Roberts, Prewitt, Sobel, Scharr, Laplacian, LoG, DoG",
     "viscomp edges in.png out.png --op sobel --magnitude --threshold 100",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<EdgesOptions>();
       app.add_option("IN", o->in, "Input image ('-' for stdin)")->required();
       app.add_option("OUT", o->out, "Output image ('-' for stdout)")->required();
       app.add_option("--op", o->op,
                      "roberts, prewitt, sobel (default), scharr, laplacian, log, dog")
           ->check(
               CLI::IsMember({"roberts", "prewitt", "sobel", "scharr", "laplacian", "log", "dog"}));
       app.add_option("--dx", o->dx, "Order of the x derivative (default 1)");
       app.add_option("--dy", o->dy, "Order of the y derivative (default 0)");
       app.add_option("--ksize", o->ksize, "Aperture of Sobel/Laplacian/LoG (1, 3, 5, 7)");
       app.add_flag("--magnitude", o->magnitude, "Gradient magnitude sqrt(gx² + gy²)");
       auto* thr = app.add_option("--threshold", o->threshold, "Make a binary edge map");
       app.add_option("--sigma", o->sigma, "Gaussian sigma of log and dog (default 1)");
       app.add_option("--sigma2", o->sigma2, "Second sigma of dog (default 1.6 · sigma)");
       add_common_options(app, o->common);
       return [o, thr] {
         apply_common_options(o->common);
         const bool binary = thr->count() > 0;
         const bool first =
             o->op == "roberts" || o->op == "prewitt" || o->op == "sobel" || o->op == "scharr";
         if (o->magnitude && !first)
           throw UsageError(
               "--magnitude needs a first-derivative --op (roberts, prewitt, sobel, scharr)");
         AnyImage image = read_input(o->in);
         AnyImage result = run_timed("edges", o->common, [&] {
           return image.visit([&](const auto& img) -> AnyImage {
             using T = typename std::decay_t<decltype(img)>::value_type;
             using namespace imgproc;
             const auto src = img.view();
             auto deriv = [&](int dx, int dy) -> Image<f32> {
               if (o->op == "roberts") return roberts<f32, T>(src, dx, dy);
               if (o->op == "prewitt") return prewitt<f32, T>(src, dx, dy);
               if (o->op == "scharr") return scharr<f32, T>(src, dx, dy);
               return sobel<f32, T>(src, dx, dy, o->ksize);
             };
             if (first && o->magnitude) {
               Image<f32> gx = deriv(1, 0), gy = deriv(0, 1);
               return to_output<T>(gradient_magnitude<f32>(gx.view(), gy.view()), binary,
                                   o->threshold);
             }
             if (first && binary) {
               const EdgeOperator op = o->op == "roberts"   ? EdgeOperator::Roberts
                                       : o->op == "prewitt" ? EdgeOperator::Prewitt
                                       : o->op == "scharr"  ? EdgeOperator::Scharr
                                                            : EdgeOperator::Sobel;
               return edge_map<T>(src, op, o->threshold, o->ksize);
             }
             if (first) return to_output<T>(deriv(o->dx, o->dy), false, 0);
             if (o->op == "laplacian")
               return to_output<T>(laplacian<f32, T>(src, o->ksize), binary, o->threshold);
             if (o->op == "log")
               return to_output<T>(laplacian_of_gaussian<T>(src, o->sigma, o->ksize), binary,
                                   o->threshold);
             const double s2 = o->sigma2 > 0 ? o->sigma2 : 1.6 * o->sigma;
             return to_output<T>(difference_of_gaussians<T>(src, o->sigma, s2), binary,
                                 o->threshold);
           });
         });
         write_output(o->out, result);
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_edges
