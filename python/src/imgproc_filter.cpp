// viscomp.imgproc, neighbourhoods: smoothing, sharpening, derivatives, edges and general
// correlation (vc::imgproc's gaussian, median, box, bilateral, sharpen, gradient, canny,
// edges, convolve).
#include <string>
#include <vector>

#include "arrays.hpp"
#include "vc/core/border.hpp"
#include "vc/imgproc/bilateral.hpp"
#include "vc/imgproc/box.hpp"
#include "vc/imgproc/canny.hpp"
#include "vc/imgproc/convolve.hpp"
#include "vc/imgproc/edges.hpp"
#include "vc/imgproc/gaussian.hpp"
#include "vc/imgproc/gradient.hpp"
#include "vc/imgproc/median.hpp"
#include "vc/imgproc/sharpen.hpp"

namespace vc::python {

namespace {

// A 2-D array of weights as an ip::Kernel (any numeric dtype, converted to float32).
ip::Kernel kernel_of(py::handle k, std::string_view op) {
  auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(k);
  if (!a || a.ndim() != 2 || a.size() == 0)
    throw_invalid(op, "kernel", "must be a non-empty 2-D array of numbers");
  ip::Kernel out(Index(a.shape(1)), Index(a.shape(0)),
                 std::vector<float>(a.data(), a.data() + a.size()));
  return out;
}

// sobel, scharr and laplacian: the same arguments, output dtype chosen (default float32).
template <class Op>
py::object derivative(const char* op, py::object img, py::handle dtype, const ip::DerivOptions& o,
                      Op f) {
  InputImage in(img, op);
  return dispatch<u8, u16, s16, f32>(in, [&](auto v) -> py::object {
    return dispatch_depth<s16, f32>(
        depth_arg(dtype, Depth::F32, op), op,
        [&](auto d) -> py::object { return like_input(nogil([&] { return f(d, v, o); }), in); });
  });
}

}  // namespace

void bind_imgproc_filter(py::module_& m) {
  m.def(
      "gaussian_blur",
      [](py::object img, double sigma, int ksize, double sigma_y, const std::string& border) {
        InputImage in(img, "gaussian_blur");
        ip::GaussianParams p{sigma, ksize, sigma_y, 0, border_named(border, "gaussian_blur")};
        return dispatch<u8, u16, s16, f32>(in, [&](auto v) -> py::object {
          using T = elem_t<decltype(v)>;
          return like_input(nogil([&] {
                              Image<T> out(v.width(), v.height(), v.channels());
                              ip::gaussian_blur<T>(v, out.view(), p);
                              return out;
                            }),
                            in);
        });
      },
      "img"_a, "sigma"_a, "ksize"_a = 0, py::kw_only(), "sigma_y"_a = 0.0,
      "border"_a = "reflect101",
      R"(Gaussian blur, as cv2.GaussianBlur(img, (ksize, ksize), sigma): ksize odd, or 0 to derive it from sigma; sigma_y = 0 means sigma. Border "reflect101" (cv2's default), "constant", "replicate", "reflect", "wrap". uint8, uint16, int16, float32; the array is read in place.

>>> soft = viscomp.imgproc.gaussian_blur(img, 2.0))");
  m.def(
      "median_blur",
      [](py::object img, int k) {
        InputImage in(img, "median_blur");
        return dispatch<u8, u16, s16, f32>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] { return ip::median_blur(v, k); }), in);
        });
      },
      "img"_a, "k"_a,
      "Median of each k × k neighbourhood (k odd), as cv2.medianBlur. uint8, uint16, int16, "
      "float32.\n\n>>> clean = viscomp.imgproc.median_blur(img, 5)");
  m.def(
      "box_filter",
      [](py::object img, Index ksize_x, Index ksize_y, bool normalise, const std::string& border,
         py::object dtype) {
        InputImage in(img, "box_filter");
        Border b = border_named(border, "box_filter");
        return dispatch<u8, u16, s16, f32>(in, [&](auto v) -> py::object {
          return dispatch_depth<u8, u16, s16, f32>(
              depth_arg(dtype, in.depth(), "box_filter"), "box_filter", [&](auto d) -> py::object {
                using D = typename decltype(d)::type;
                return like_input(
                    nogil([&] { return ip::box_filter<D>(v, ksize_x, ksize_y, normalise, b); }),
                    in);
              });
        });
      },
      "img"_a, "ksize_x"_a, "ksize_y"_a, "normalise"_a = true, py::kw_only(),
      "border"_a = "reflect101", "dtype"_a = py::none(),
      "Box filter (mean with normalise=True, sum otherwise), as cv2.boxFilter; dtype of the result "
      "(default: the input's).\n\n>>> mean = viscomp.imgproc.box_filter(img, 5, 5)");
  m.def(
      "bilateral_filter",
      [](py::object img, int diameter, double sigma_colour, double sigma_space,
         const std::string& border) {
        InputImage in(img, "bilateral_filter");
        Border b = border_named(border, "bilateral_filter");
        return dispatch<u8>(in, [&](auto v) -> py::object {
          return like_input(
              nogil(
                  [&] { return ip::bilateral_filter(v, diameter, sigma_colour, sigma_space, b); }),
              in);
        });
      },
      "img"_a, "diameter"_a, "sigma_colour"_a, "sigma_space"_a, py::kw_only(),
      "border"_a = "reflect101",
      "Edge-preserving bilateral filter, as cv2.bilateralFilter. uint8, 1 or 3 channels.\n\n>>> "
      "smooth = viscomp.imgproc.bilateral_filter(img, 9, 75, 75)");
  m.def(
      "unsharp_mask",
      [](py::object img, double amount, double sigma) {
        InputImage in(img, "unsharp_mask");
        return dispatch<u8, u16, s16, f32>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] { return ip::unsharp_mask(v, amount, sigma); }), in);
        });
      },
      "img"_a, "amount"_a, "sigma"_a,
      "Sharpening I + amount × (I - gaussian_blur(I, sigma)).\n\n>>> sharp = "
      "viscomp.imgproc.unsharp_mask(img, 1.0, 2.0)");

  m.def(
      "sobel",
      [](py::object img, int dx, int dy, int ksize, double scale, double delta,
         const std::string& border, py::object dtype) {
        ip::DerivOptions o{scale, delta, border_named(border, "sobel")};
        return derivative("sobel", img, dtype, o, [&](auto d, auto v, const ip::DerivOptions& opt) {
          return ip::sobel<typename decltype(d)::type>(v, dx, dy, ksize, opt);
        });
      },
      "img"_a, "dx"_a, "dy"_a, "ksize"_a = 3, py::kw_only(), "scale"_a = 1.0, "delta"_a = 0.0,
      "border"_a = "reflect101", "dtype"_a = "float32",
      "Sobel derivative of order (dx, dy), as cv2.Sobel(img, ddepth, dx, dy, ksize); dtype int16 "
      "or float32 (default).\n\n>>> gx = viscomp.imgproc.sobel(grey, 1, 0)");
  m.def(
      "scharr",
      [](py::object img, int dx, int dy, double scale, double delta, const std::string& border,
         py::object dtype) {
        ip::DerivOptions o{scale, delta, border_named(border, "scharr")};
        return derivative("scharr", img, dtype, o,
                          [&](auto d, auto v, const ip::DerivOptions& opt) {
                            return ip::scharr<typename decltype(d)::type>(v, dx, dy, opt);
                          });
      },
      "img"_a, "dx"_a, "dy"_a, py::kw_only(), "scale"_a = 1.0, "delta"_a = 0.0,
      "border"_a = "reflect101", "dtype"_a = "float32",
      "Scharr 3 × 3 derivative, as cv2.Scharr; dtype int16 or float32 (default).\n\n>>> gy = "
      "viscomp.imgproc.scharr(grey, 0, 1)");
  m.def(
      "laplacian",
      [](py::object img, int ksize, double scale, double delta, const std::string& border,
         py::object dtype) {
        ip::DerivOptions o{scale, delta, border_named(border, "laplacian")};
        return derivative("laplacian", img, dtype, o,
                          [&](auto d, auto v, const ip::DerivOptions& opt) {
                            return ip::laplacian<typename decltype(d)::type>(v, ksize, opt);
                          });
      },
      "img"_a, "ksize"_a = 1, py::kw_only(), "scale"_a = 1.0, "delta"_a = 0.0,
      "border"_a = "reflect101", "dtype"_a = "float32",
      "Laplacian, as cv2.Laplacian(img, ddepth, ksize=ksize); dtype int16 or float32 "
      "(default).\n\n>>> lap = viscomp.imgproc.laplacian(grey, 3)");
  m.def(
      "canny",
      [](py::object img, double low, double high, int aperture, bool l2) {
        InputImage in(img, "canny");
        check_channels(in, 1, 1);
        ip::CannyOptions o{aperture, l2};
        return dispatch<u8>(in, [&](auto v) -> py::object {
          return to_numpy(nogil([&] { return ip::canny(v, low, high, o); }));
        });
      },
      "img"_a, "low"_a, "high"_a, py::kw_only(), "aperture"_a = 3, "l2"_a = false,
      "Canny edges (255 on edges, 0 elsewhere) of a grey uint8 image, as cv2.Canny(img, low, high, "
      "apertureSize=aperture, L2gradient=l2).\n\n>>> edges = viscomp.imgproc.canny(grey, 50, 150)");
  m.def(
      "edge_map",
      [](py::object img, const std::string& op, double threshold, int ksize) {
        InputImage in(img, "edge_map");
        const auto e = choose<ip::EdgeOperator>(op, "edge_map", "op",
                                                {{"roberts", ip::EdgeOperator::Roberts},
                                                 {"prewitt", ip::EdgeOperator::Prewitt},
                                                 {"sobel", ip::EdgeOperator::Sobel},
                                                 {"scharr", ip::EdgeOperator::Scharr}});
        return dispatch<u8, u16, s16, f32>(in, [&](auto v) -> py::object {
          return to_numpy(nogil([&] { return ip::edge_map(v, e, threshold, ksize); }));
        });
      },
      "img"_a, "op"_a = "sobel", "threshold"_a = 100.0, "ksize"_a = 3,
      "255 where the gradient magnitude of the operator (roberts, prewitt, sobel, scharr) exceeds "
      "threshold.\n\n>>> e = viscomp.imgproc.edge_map(grey, \"prewitt\", 60)");
  auto def_correlate = [&m](const char* name, bool flip, const char* doc) {
    m.def(
        name,
        [name, flip](py::object img, py::object kernel, double scale, double delta,
                     const std::string& border, py::object dtype) {
          InputImage in(img, name);
          ip::Kernel k = kernel_of(kernel, name);
          ip::FilterOptions o;
          o.border = border_named(border, name);
          o.scale = scale;
          o.delta = delta;
          return dispatch<u8, u16, s16, f32>(in, [&](auto v) -> py::object {
            return dispatch_depth<u8, u16, s16, f32>(
                depth_arg(dtype, in.depth(), name), name, [&](auto d) -> py::object {
                  using D = typename decltype(d)::type;
                  return like_input(nogil([&] {
                                      return flip ? ip::convolve<D>(v, k, o)
                                                  : ip::correlate<D>(v, k, o);
                                    }),
                                    in);
                });
          });
        },
        "img"_a, "kernel"_a, py::kw_only(), "scale"_a = 1.0, "delta"_a = 0.0,
        "border"_a = "reflect101", "dtype"_a = py::none(), doc);
  };
  def_correlate("correlate", false,
                "Correlation with a 2-D kernel (anchor at its centre), as cv2.filter2D; dtype of "
                "the result (default: the input's).\n\n>>> out = viscomp.imgproc.correlate(img, "
                "numpy.ones((3, 3)) / 9)");
  def_correlate("convolve", true,
                "Convolution with a 2-D kernel (the kernel flipped, then correlate).\n\n>>> out = "
                "viscomp.imgproc.convolve(img, k)");
}

}  // namespace vc::python
