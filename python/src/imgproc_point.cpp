// viscomp.imgproc, pixel by pixel: point operations, thresholds, colour spaces, histograms,
// channels, compositing, equalisation, noise (vc::imgproc's point_ops, threshold, colour,
// histogram, channels, composite, equalize, clahe, in_range, noise).
#include <cstdint>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "vc/imgproc/channels.hpp"
#include "vc/imgproc/clahe.hpp"
#include "vc/imgproc/colour.hpp"
#include "vc/imgproc/composite.hpp"
#include "vc/imgproc/equalize.hpp"
#include "vc/imgproc/histogram.hpp"
#include "vc/imgproc/in_range.hpp"
#include "vc/imgproc/noise.hpp"
#include "vc/imgproc/point_ops.hpp"
#include "vc/imgproc/threshold.hpp"

namespace vc::python {

namespace {

// The C++ names ("inverse", "truncate", "tozero-inverse", with _ for -) and cv2's
// (THRESH_BINARY_INV: "binary_inv", "trunc", "tozero_inv").
std::optional<ip::ThresholdMode> threshold_mode_named(std::string_view name) {
  const std::string_view n = name;
  if (n == "binary-inv") return ip::ThresholdMode::BinaryInverse;
  if (n == "trunc") return ip::ThresholdMode::Truncate;
  if (n == "tozero-inv") return ip::ThresholdMode::ToZeroInverse;
  return ip::parse_threshold_mode(n);
}

ip::ThresholdMode threshold_mode(const std::string& name, std::string_view op) {
  return parse_name<ip::ThresholdMode>(
      threshold_mode_named, name, op, "mode",
      "binary, inverse, truncate, tozero, tozero_inverse; or cv2's binary_inv, trunc, tozero_inv");
}

ip::ColourSpace colour_space(const std::string& name, std::string_view arg) {
  return parse_name<ip::ColourSpace>(ip::parse_colour_space, name, "convert_colour", arg,
                                     "rgb, grey, hsv, hls, ycrcb, lab, xyz");
}

// One or several per-channel bounds of in_range.
std::vector<double> bounds(py::handle b) {
  if (py::isinstance<py::sequence>(b)) return b.cast<std::vector<double>>();
  return {b.cast<double>()};
}

py::array histogram_array(const ip::Histogram& h) {
  py::array_t<std::uint64_t> out({py::ssize_t(h.channels()), py::ssize_t(h.bins)});
  auto r = out.mutable_unchecked<2>();
  for (int c = 0; c < h.channels(); ++c)
    for (int i = 0; i < h.bins; ++i) r(c, i) = h.counts[std::size_t(c)][std::size_t(i)];
  return out;
}

// The point operations share one shape: img plus one number (with a default where C++ has
// one: stretch's percentile).
template <class Op>
void def_point(py::module_& m, const char* name, const char* param, Op op, const char* doc,
               std::optional<double> default_value = std::nullopt) {
  auto f = [name, op](py::object img, double p) {
    InputImage in(img, name);
    return dispatch<u8, u16, f32>(
        in, [&](auto v) -> py::object { return like_input(nogil([&] { return op(v, p); }), in); });
  };
  if (default_value)
    m.def(name, f, "img"_a, py::arg(param) = *default_value, doc);
  else
    m.def(name, f, "img"_a, py::arg(param), doc);
}

}  // namespace

void bind_imgproc_point(py::module_& m) {
  m.def(
      "negate",
      [](py::object img) {
        InputImage in(img, "negate");
        return dispatch<u8, u16, f32>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] { return ip::negate<elem_t<decltype(v)>>(v); }), in);
        });
      },
      "img"_a,
      "The negative M - I (M: 255, 65535 or 1.0). uint8, uint16, float32.\n\n>>> neg = "
      "viscomp.imgproc.negate(img)");
  def_point(
      m, "brightness", "b", [](auto v, double b) { return ip::brightness(v, b); },
      "clip(I + b), b in the units of the dtype. uint8, uint16, float32.\n\n>>> brighter = "
      "viscomp.imgproc.brightness(img, 40)");
  def_point(
      m, "gamma", "gamma", [](auto v, double g) { return ip::gamma(v, g); },
      "M × (I / M)^gamma (gamma < 1 brightens the shadows). uint8, uint16, float32.\n\n>>> out = "
      "viscomp.imgproc.gamma(img, 0.5)");
  def_point(
      m, "solarise", "threshold", [](auto v, double t) { return ip::solarise(v, t); },
      "I > threshold ? M - I : I (the Sabattier effect). uint8, uint16, float32.\n\n>>> out = "
      "viscomp.imgproc.solarise(img, 128)");
  def_point(
      m, "stretch", "percentile", [](auto v, double p) { return ip::stretch(v, p); },
      "Linear stretch of each channel between its percentile-th and (100 - percentile)-th "
      "percentiles (0: min–max).\n\n>>> out = viscomp.imgproc.stretch(img, 1.0)",
      0.0);
  def_point(
      m, "quantise", "levels", [](auto v, double l) { return ip::quantise(v, int(l)); },
      "Quantisation to `levels` evenly spaced grey levels.\n\n>>> out = "
      "viscomp.imgproc.quantise(img, 4)");
  m.def(
      "contrast",
      [](py::object img, double gain, double bias) {
        InputImage in(img, "contrast");
        return dispatch<u8, u16, f32>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] { return ip::contrast(v, gain, bias); }), in);
        });
      },
      "img"_a, "gain"_a, "bias"_a = 0.0,
      "clip(gain × I + bias). uint8, uint16, float32.\n\n>>> out = viscomp.imgproc.contrast(img, "
      "1.5, -20)");

  m.def(
      "threshold",
      [](py::object img, double value, double max_value, const std::string& mode) {
        InputImage in(img, "threshold");
        auto md = threshold_mode(mode, "threshold");
        return dispatch<u8, u16, f32>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] { return ip::threshold(v, value, max_value, md); }), in);
        });
      },
      "img"_a, "value"_a, "max_value"_a, "mode"_a = "binary",
      R"(Fixed-level threshold of every channel, as cv2.threshold: mode "binary" (I > value ? max_value : 0), "inverse", "truncate", "tozero", "tozero_inverse" (or cv2's "binary_inv", "trunc", "tozero_inv"). uint8, uint16, float32.

>>> mask = viscomp.imgproc.threshold(grey, 128, 255))");
  m.def(
      "otsu_threshold",
      [](py::object img) {
        InputImage in(img, "otsu_threshold");
        check_channels(in, 1, 1);
        return dispatch<u8>(in, [&](auto v) -> py::object {
          return py::int_(nogil([&] { return ip::otsu_threshold(v); }));
        });
      },
      "img"_a,
      "Otsu's threshold of a grey uint8 image (the level that maximises the between-class "
      "variance).\n\n>>> t = viscomp.imgproc.otsu_threshold(grey)");
  m.def(
      "triangle_threshold",
      [](py::object img) {
        InputImage in(img, "triangle_threshold");
        check_channels(in, 1, 1);
        return dispatch<u8>(in, [&](auto v) -> py::object {
          return py::int_(nogil([&] { return ip::triangle_threshold(v); }));
        });
      },
      "img"_a,
      "Zack's triangle threshold of a grey uint8 image.\n\n>>> t = "
      "viscomp.imgproc.triangle_threshold(grey)");
  m.def(
      "adaptive_threshold",
      [](py::object img, double max_value, const std::string& method, const std::string& mode,
         int block, double c) {
        InputImage in(img, "adaptive_threshold");
        check_channels(in, 1, 1);
        const auto am = choose<ip::AdaptiveMethod>(
            method, "adaptive_threshold", "method",
            {{"mean", ip::AdaptiveMethod::Mean}, {"gaussian", ip::AdaptiveMethod::Gaussian}});
        auto md = threshold_mode(mode, "adaptive_threshold");
        return dispatch<u8>(in, [&](auto v) -> py::object {
          return like_input(
              nogil([&] { return ip::adaptive_threshold(v, max_value, am, md, block, c); }), in);
        });
      },
      "img"_a, "max_value"_a = 255.0, "method"_a = "mean", "mode"_a = "binary", "block"_a = 11,
      "c"_a = 2.0,
      R"(Threshold against the mean (or Gaussian-weighted mean) of each pixel's block × block neighbourhood minus c, as cv2.adaptiveThreshold. Grey uint8.

>>> mask = viscomp.imgproc.adaptive_threshold(grey, 255, "gaussian", block=15, c=4))");

  m.def(
      "rgb_to_grey",
      [](py::object img, bool bgr) {
        InputImage in(bgr ? swap_red_blue(img) : img, "rgb_to_grey");
        return dispatch<u8, u16, f32>(in, [&](auto v) -> py::object {
          return to_numpy(nogil([&] { return ip::rgb_to_grey(v); }));
        });
      },
      "img"_a, py::kw_only(), "bgr"_a = false,
      R"(Luma Y = 0.299 R + 0.587 G + 0.114 B of an RGB(A) image (as cv2.COLOR_RGB2GRAY); bgr=True for cv2's channel order. Returns H×W. uint8, uint16, float32.

>>> grey = viscomp.imgproc.rgb_to_grey(img))");
  m.def(
      "grey_to_rgb",
      [](py::object img) {
        InputImage in(img, "grey_to_rgb");
        return dispatch<u8, u16, f32>(in, [&](auto v) -> py::object {
          return to_numpy(nogil([&] { return ip::grey_to_rgb(v); }));
        });
      },
      "img"_a,
      "The grey value copied to R, G and B.\n\n>>> rgb = viscomp.imgproc.grey_to_rgb(grey)");
  m.def(
      "convert_colour",
      [](py::object img, const std::string& from, const std::string& to, bool bgr) {
        auto f = colour_space(from, "from"), t = colour_space(to, "to");
        InputImage in(bgr && f == ip::ColourSpace::Rgb ? swap_red_blue(img) : img,
                      "convert_colour");
        py::object out = dispatch<u8, u16, f32>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] { return ip::convert_colour(v, f, t); }), in);
        });
        return bgr && t == ip::ColourSpace::Rgb ? swap_red_blue(out) : out;
      },
      "img"_a, "from_"_a, "to"_a, py::kw_only(), "bgr"_a = false,
      R"(Colour-space conversion between "rgb", "grey", "hsv", "hls", "ycrcb", "lab" and "xyz", with OpenCV's scalings for each dtype (uint8 hue in 0..180). bgr=True reads and writes the RGB side in cv2's order.

>>> hsv = viscomp.imgproc.convert_colour(img, "rgb", "hsv"))");

  m.def(
      "histogram",
      [](py::object img, int bins, double lo, double hi, bool cumulative) {
        InputImage in(img, "histogram");
        return dispatch<u8, u16, f32>(in, [&](auto v) -> py::object {
          auto h = nogil([&] {
            auto r = ip::histogram(v, bins, lo, hi);
            return cumulative ? ip::cumulative(r) : r;
          });
          return histogram_array(h);
        });
      },
      "img"_a, "bins"_a = 256, "lo"_a = 0.0, "hi"_a = 0.0, "cumulative"_a = false,
      R"(Counts per channel and bin as a (channels, bins) uint64 array, binned as cv2.calcHist over [lo, hi) (default: the dtype's range). cumulative=True gives running sums.

>>> h = viscomp.imgproc.histogram(grey, 256)[0])");
  m.def(
      "equalize_hist",
      [](py::object img) {
        InputImage in(img, "equalize_hist");
        return dispatch<u8, u16>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] { return ip::equalize_hist(v); }), in);
        });
      },
      "img"_a,
      "Histogram equalisation of each channel, as cv2.equalizeHist. uint8, uint16.\n\n>>> eq = "
      "viscomp.imgproc.equalize_hist(grey)");
  m.def(
      "clahe",
      [](py::object img, double clip_limit, int tiles_x, int tiles_y) {
        InputImage in(img, "clahe");
        ip::ClaheOptions o{clip_limit, tiles_x, tiles_y};
        return dispatch<u8>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] { return ip::clahe(v, o); }), in);
        });
      },
      "img"_a, "clip_limit"_a = 40.0, "tiles_x"_a = 8, "tiles_y"_a = 8,
      "Contrast-limited adaptive histogram equalisation, as cv2.createCLAHE(clip_limit, (tiles_x, "
      "tiles_y)).apply. Grey uint8.\n\n>>> out = viscomp.imgproc.clahe(grey, 2.0)");
  m.def(
      "in_range",
      [](py::object img, py::object lower, py::object upper) {
        InputImage in(img, "in_range");
        auto lo = bounds(lower), hi = bounds(upper);
        return dispatch<u8, u16, s16, f32>(in, [&](auto v) -> py::object {
          return to_numpy(nogil([&] {
            return ip::in_range(v, std::span<const double>(lo), std::span<const double>(hi));
          }));
        });
      },
      "img"_a, "lower"_a, "upper"_a,
      "255 where lower[c] <= I(c) <= upper[c] for every channel, else 0, as cv2.inRange; bounds "
      "per channel or one for all.\n\n>>> mask = viscomp.imgproc.in_range(hsv, (100, 50, 50), "
      "(130, 255, 255))");

  m.def(
      "split_channels",
      [](py::object img) {
        InputImage in(img, "split_channels");
        return dispatch<u8, u16, f32>(in, [&](auto v) -> py::object {
          auto planes = nogil([&] { return ip::split_channels(v); });
          py::list out;
          for (auto& p : planes) out.append(to_numpy(std::move(p)));
          return out;
        });
      },
      "img"_a,
      "The channels as a list of H×W arrays, as cv2.split.\n\n>>> r, g, b = "
      "viscomp.imgproc.split_channels(img)");
  m.def(
      "merge_channels",
      [](const py::sequence& planes) {
        std::vector<InputImage> ins;
        for (py::handle p : planes) ins.emplace_back(p, "merge_channels", "planes");
        check_arg(!ins.empty(), "merge_channels", "planes", "needs at least one plane");
        return dispatch<u8, u16, f32>(ins[0], [&](auto v0) -> py::object {
          using T = elem_t<decltype(v0)>;
          std::vector<ImageView<const T>> views;
          for (auto& i : ins) {
            if (i.depth() != ins[0].depth())
              throw TypeMismatch("merge_channels: argument 'planes': planes of different dtypes");
            views.push_back(i.view<T>());
          }
          return to_numpy(nogil([&] { return ip::merge_channels<T>(views); }));
        });
      },
      "planes"_a,
      "One image from a list of planes of the same size and dtype, as cv2.merge.\n\n>>> img = "
      "viscomp.imgproc.merge_channels([r, g, b])");
  m.def(
      "extract_channel",
      [](py::object img, int c) {
        InputImage in(img, "extract_channel");
        return dispatch<u8, u16, f32>(in, [&](auto v) -> py::object {
          return to_numpy(nogil([&] { return ip::extract_channel(v, c); }));
        });
      },
      "img"_a, "c"_a,
      "Channel c as an H×W array.\n\n>>> alpha = viscomp.imgproc.extract_channel(rgba, 3)");
  m.def(
      "composite",
      [](py::object a, py::object b, const std::string& op, std::pair<int, int> at,
         const std::string& alpha) {
        InputImage ia(a, "composite", "a"), ib(b, "composite", "b");
        auto cop = parse_name<ip::CompositeOp>(ip::parse_composite_op, op, "composite", "op",
                                               "clear, src, dst, over, dst_over, in, dst_in, out, "
                                               "dst_out, atop, dst_atop, xor, plus");
        const auto am = choose<ip::AlphaMode>(alpha, "composite", "alpha",
                                              {{"straight", ip::AlphaMode::Straight},
                                               {"premultiplied", ip::AlphaMode::Premultiplied}});
        return dispatch<u8, u16, f32>(ia, [&](auto v) -> py::object {
          using T = elem_t<decltype(v)>;
          if (ib.depth() != ia.depth()) throw_dtype(ib, {ia.depth()});
          return like_input(nogil([&] {
                              return ip::composite<T>(v, ib.view<T>(), cop,
                                                      raster::Point{at.first, at.second}, am);
                            }),
                            ib);
        });
      },
      "a"_a, "b"_a, "op"_a = "over", py::kw_only(), "at"_a = std::pair<int, int>{0, 0},
      "alpha"_a = "straight",
      R"(Porter–Duff compositing a OP b (op "over", "in", "out", "atop", "xor", "plus", "src", "dst", "dst_over", ..., as pixman and Cairo), a placed with its top-left corner at `at` = (x, y) in b's frame. Grey, grey+alpha, RGB or RGBA; alpha "straight" or "premultiplied". The result has b's size. uint8, uint16, float32.

>>> out = viscomp.imgproc.composite(logo_rgba, photo, "over", at=(10, 10)))");

  for (const bool pre : {true, false})
    m.def(
        pre ? "premultiply" : "unpremultiply",
        [pre](py::object img) {
          const char* op = pre ? "premultiply" : "unpremultiply";
          InputImage in(img, op);
          return dispatch<u8, u16, f32>(in, [&](auto v) -> py::object {
            using T = elem_t<decltype(v)>;
            Image<T> out(v.width(), v.height(), v.channels());
            nogil([&] {
              if (pre)
                ip::premultiply<T>(v, out.view());
              else
                ip::unpremultiply<T>(v, out.view());
              return 0;
            });
            return like_input(std::move(out), in);
          });
        },
        "img"_a,
        pre ? "Straight to premultiplied alpha (grey+alpha or RGBA): colour x alpha / M rounded "
              "to nearest, as pixman (cv2.COLOR_RGBA2mRGBA rounds 128 of the 65536 u8 pairs "
              "up).\n\n>>> p = viscomp.imgproc.premultiply(rgba)"
            : "Premultiplied to straight alpha: colour x M / alpha rounded, 0 where alpha is 0, "
              "as cv2.COLOR_mRGBA2RGBA.\n\n>>> s = viscomp.imgproc.unpremultiply(p)");

  m.def(
      "add_salt_pepper",
      [](py::object img, double probability, std::uint64_t seed) {
        InputImage in(img, "add_salt_pepper");
        return dispatch<u8, u16, s16, f32>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] { return ip::add_salt_pepper(v, probability, seed); }), in);
        });
      },
      "img"_a, "probability"_a, "seed"_a = 0,
      "Impulse noise: each pixel becomes 0 or M with the given probability (reproducible from "
      "seed).\n\n>>> noisy = viscomp.imgproc.add_salt_pepper(img, 0.05, seed=1)");
  m.def(
      "add_gaussian_noise",
      [](py::object img, double sigma, std::uint64_t seed) {
        InputImage in(img, "add_gaussian_noise");
        return dispatch<u8, u16, s16, f32>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] { return ip::add_gaussian_noise(v, sigma, seed); }), in);
        });
      },
      "img"_a, "sigma"_a, "seed"_a = 0,
      "Additive Gaussian noise of standard deviation sigma (reproducible from seed).\n\n>>> noisy "
      "= viscomp.imgproc.add_gaussian_noise(img, 10, seed=1)");
}

}  // namespace vc::python
