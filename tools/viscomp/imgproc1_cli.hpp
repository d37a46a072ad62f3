#pragma once
// Shared pieces of the imgproc1 subcommands (point ops, histograms, thresholds, colour,
// geometry): IN/OUT options, typed dispatch over the image's depth, and list parsing.
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "command.hpp"
#include "vc/core/border.hpp"
#include "vc/imgproc/interpolation.hpp"
#include "vc/imgproc/warp.hpp"

namespace vc::cli::ip1 {

struct IoOptions {
  std::string in, out;
  CommonOptions common;
};

inline void add_io(CLI::App& app, IoOptions& o, bool out_required = true) {
  app.add_option("IN", o.in, "Input image ('-' for stdin)")->required();
  auto* out = app.add_option("OUT", o.out, "Output image ('-' for stdout)");
  if (out_required) out->required();
  add_common_options(app, o.common);
}

// Calls f(view) with the typed read-only view of a u8, u16 or f32 image; s16 images are
// Unsupported. f returns an Image<T> (or AnyImage).
template <class F>
AnyImage apply_typed(const std::string& op, const AnyImage& image, F&& f) {
  return image.visit([&](const auto& img) -> AnyImage {
    using T = typename std::decay_t<decltype(img)>::value_type;
    if constexpr (std::is_same_v<T, s16>) {
      throw Error(ErrorCode::Unsupported, op, "IN", "signed 16-bit images are not supported");
    } else {
      return AnyImage(f(img.view()));
    }
  });
}

// Reads the input, runs fn under --bench timing, writes the output.
template <class F>
void run_image_command(const std::string& name, const IoOptions& o, F&& fn) {
  apply_common_options(o.common);
  const AnyImage image = read_input(o.in);
  AnyImage result = run_timed(name, o.common, [&] { return fn(image); });
  write_output(o.out, result);
}

// "a,b,c" -> the finite numbers, or UsageError naming the option.
inline std::vector<double> parse_numbers(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(x))
      throw UsageError(option + ": '" + item + "' is not a finite number");
    v.push_back(x);
  }
  return v;
}

// "a,b,c" -> exactly n finite numbers, or UsageError naming the option.
inline std::vector<double> parse_list(const std::string& text, std::size_t n,
                                      const std::string& option) {
  const std::vector<double> v = parse_numbers(text, option);
  if (v.size() != n)
    throw UsageError(option + " wants " + std::to_string(n) + " comma-separated numbers, got " +
                     std::to_string(v.size()));
  return v;
}

// "WxH" -> size, or UsageError.
inline Size2 parse_size(const std::string& text, const std::string& option) {
  const auto x = text.find_first_of("xX");
  try {
    if (x != std::string::npos) {
      std::size_t a = 0, b = 0;
      const long w = std::stol(text.substr(0, x), &a), h = std::stol(text.substr(x + 1), &b);
      if (a == x && b == text.size() - x - 1 && w > 0 && h > 0 && w <= 65536 && h <= 65536)
        return {Index(w), Index(h)};
    }
  } catch (const std::exception&) {
  }
  throw UsageError(option + " wants WxH with 1..65536 each, got '" + text + "'");
}

inline imgproc::Interpolation parse_interp_option(const std::string& name) {
  const auto i = imgproc::parse_interpolation(name);
  if (!i) throw UsageError("unknown --interp '" + name + "' (nearest|linear|cubic|lanczos|area)");
  return *i;
}
inline Border parse_border_option(const std::string& name) {
  const auto b = parse_border(name);
  if (!b)
    throw UsageError("unknown --border '" + name +
                     "' (constant|replicate|reflect|reflect101|wrap)");
  return *b;
}

// Registers a geometric-transform subcommand with two numbers (e.g. --kx/--ky, --dx/--dy),
// --interp and --border: warp(view, a, b, options) makes the output image.
struct NumberOption {
  const char* flag;
  const char* help;
  bool required;
};
template <class Warp>
bool register_warp_command(const char* name, const char* summary, const char* example,
                           NumberOption a, NumberOption b, Warp warp) {
  struct Options : IoOptions {
    double a = 0, b = 0;
    std::string interp = "linear", border = "constant";
  };
  return register_command(
      {name, Chapter::Geometry, summary, example, [=](CLI::App& app) -> Runner {
         auto o = std::make_shared<Options>();
         add_io(app, *o);
         app.add_option(a.flag, o->a, a.help)->required(a.required);
         app.add_option(b.flag, o->b, b.help)->required(b.required);
         app.add_option("--interp", o->interp, "nearest, linear (default), cubic, lanczos");
         app.add_option("--border", o->border, "Border mode (default constant)");
         return [o, name, warp] {
           imgproc::WarpOptions wo;
           wo.interp = parse_interp_option(o->interp);
           wo.border = parse_border_option(o->border);
           run_image_command(name, *o, [&](const AnyImage& img) {
             return apply_typed(name, img, [&](auto v) { return warp(v, o->a, o->b, wo); });
           });
         };
       }});
}

}  // namespace vc::cli::ip1
