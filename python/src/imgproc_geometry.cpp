// viscomp.imgproc, geometry: resize, flips, rotations, affine and perspective warps, remap
// (vc::imgproc's resize, geometry, warp, remap).
#include <array>
#include <cmath>
#include <string>

#include "arrays.hpp"
#include "vc/core/border.hpp"
#include "vc/imgproc/geometry.hpp"
#include "vc/imgproc/remap.hpp"
#include "vc/imgproc/resize.hpp"
#include "vc/imgproc/warp.hpp"

namespace vc::python {

namespace {

ip::Interpolation interp_named(const std::string& name, std::string_view op) {
  return parse_name<ip::Interpolation>(ip::parse_interpolation, name, op, "interp",
                                       "nearest, linear, cubic, lanczos4, area");
}

// A 2×3 or 3×3 matrix (nested sequences or an array) as a Mat3d (last row 0 0 1 for 2×3).
math::Mat3d matrix_of(py::handle m, std::string_view op) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(m);
  if (!a || a.ndim() != 2 || a.shape(1) != 3 || (a.shape(0) != 2 && a.shape(0) != 3))
    throw_invalid(op, "m", "must be a 2×3 or 3×3 matrix");
  math::Mat3d out(1.0);
  for (int r = 0; r < int(a.shape(0)); ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = a.at(r, c);
  return out;
}

std::array<double, 4> border_value_of(py::handle v) {
  std::array<double, 4> out{};
  if (py::isinstance<py::sequence>(v)) {
    auto s = v.cast<std::vector<double>>();
    for (std::size_t i = 0; i < s.size() && i < 4; ++i) out[i] = s[i];
  } else {
    out.fill(v.cast<double>());
  }
  return out;
}

ip::WarpOptions warp_options(std::string_view op, const std::string& interp,
                             const std::string& border, py::handle border_value, py::handle size,
                             bool inverse_map) {
  ip::WarpOptions o;
  o.interp = interp_named(interp, op);
  o.border = border_named(border, op);
  o.border_value = border_value_of(border_value);
  if (!size.is_none()) {
    auto s = size.cast<std::pair<Index, Index>>();
    o.size = {s.first, s.second};
  }
  o.inverse_map = inverse_map;
  return o;
}

// warp_affine and warp_perspective: one signature.
template <class Op>
void def_warp(py::module_& m, const char* name, Op op, const char* doc) {
  m.def(
      name,
      [name, op](py::object img, py::object mat, py::object size, const std::string& interp,
                 const std::string& border, py::object border_value, bool inverse_map) {
        InputImage in(img, name);
        math::Mat3d mm = matrix_of(mat, name);
        auto o = warp_options(name, interp, border, border_value, size, inverse_map);
        return dispatch<u8, u16, f32>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] { return op(v, mm, o); }), in);
        });
      },
      "img"_a, "m"_a, "size"_a = py::none(), py::kw_only(), "interp"_a = "linear",
      "border"_a = "constant", "border_value"_a = 0.0, "inverse_map"_a = false, doc);
}

}  // namespace

void bind_imgproc_geometry(py::module_& m) {
  m.def(
      "resize",
      [](py::object img, std::pair<Index, Index> size, const std::string& interp) {
        InputImage in(img, "resize");
        auto ii = interp_named(interp, "resize");
        return dispatch<u8, u16, f32>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] {
                              return ip::resize(v, Size2{size.first, size.second}, ii);
                            }),
                            in);
        });
      },
      "img"_a, "size"_a, "interp"_a = "linear",
      R"(Resizes to size = (width, height), as cv2.resize(img, (width, height), interpolation=...): interp "nearest", "linear", "cubic", "lanczos4" or "area". uint8, uint16, float32.

>>> small = viscomp.imgproc.resize(img, (320, 240), interp="area"))");
  m.def(
      "flip",
      [](py::object img, const std::string& mode) {
        InputImage in(img, "flip");
        const auto f = choose<ip::FlipMode>(mode, "flip", "mode",
                                            {{"horizontal", ip::FlipMode::Horizontal},
                                             {"vertical", ip::FlipMode::Vertical},
                                             {"both", ip::FlipMode::Both}});
        return dispatch<u8, u16, f32>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] { return ip::flip(v, f); }), in);
        });
      },
      "img"_a, "mode"_a = "horizontal",
      "Mirror image: \"horizontal\" (cv2.flip code 1), \"vertical\" (0) or \"both\" (-1).\n\n>>> "
      "mirrored = viscomp.imgproc.flip(img)");
  m.def(
      "rotate",
      [](py::object img, double angle_deg, py::object center, bool expand,
         const std::string& interp, const std::string& border, py::object border_value) {
        InputImage in(img, "rotate");
        ip::RotateOptions o;
        o.warp = warp_options("rotate", interp, border, border_value, py::none(), false);
        if (!center.is_none()) {
          auto c = center.cast<std::pair<double, double>>();
          o.cx = c.first;
          o.cy = c.second;
        }
        o.expand = expand;
        return dispatch<u8, u16, f32>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] { return ip::rotate(v, angle_deg, o); }), in);
        });
      },
      "img"_a, "angle_deg"_a, py::kw_only(), "center"_a = py::none(), "expand"_a = false,
      "interp"_a = "linear", "border"_a = "constant", "border_value"_a = 0.0,
      "Rotation by angle_deg counter-clockwise about center (default: the image centre); "
      "expand=True grows the output to hold it all.\n\n>>> turned = viscomp.imgproc.rotate(img, "
      "30, expand=True)");
  def_warp(
      m, "warp_affine",
      [](auto v, const math::Mat3d& mm, const ip::WarpOptions& o) {
        return ip::warp_affine(v, mm, o);
      },
      R"(Affine warp by the 2×3 (or 3×3) forward matrix m, as cv2.warpAffine(img, m, size); size = (width, height), default the source's. Border "constant" (border_value per channel) or another mode; interp nearest, linear, cubic, lanczos4. uint8, uint16, float32.

>>> out = viscomp.imgproc.warp_affine(img, [[1, 0, 10], [0, 1, 5]]))");
  def_warp(
      m, "warp_perspective",
      [](auto v, const math::Mat3d& mm, const ip::WarpOptions& o) {
        return ip::warp_perspective(v, mm, o);
      },
      R"(Perspective warp by the 3×3 homography m, as cv2.warpPerspective(img, m, size).

>>> out = viscomp.imgproc.warp_perspective(img, h, (640, 480)))");
  m.def(
      "remap",
      [](py::object img, py::object map_x, py::object map_y, const std::string& interp,
         const std::string& border, py::object border_value) {
        InputImage in(img, "remap"), mx(map_x, "remap", "map_x"), my(map_y, "remap", "map_y");
        if (mx.depth() != Depth::F32) throw_dtype(mx, {Depth::F32});
        if (my.depth() != Depth::F32) throw_dtype(my, {Depth::F32});
        ip::RemapOptions o;
        o.interp = interp_named(interp, "remap");
        o.border = border_named(border, "remap");
        o.border_value = border_value_of(border_value);
        return dispatch<u8, u16, f32>(in, [&](auto v) -> py::object {
          return like_input(nogil([&] { return ip::remap(v, mx.view<f32>(), my.view<f32>(), o); }),
                            in);
        });
      },
      "img"_a, "map_x"_a, "map_y"_a, py::kw_only(), "interp"_a = "linear", "border"_a = "constant",
      "border_value"_a = 0.0,
      "dst(x, y) = src(map_x(x, y), map_y(x, y)) with float32 maps of the output's size, as "
      "cv2.remap.\n\n>>> out = viscomp.imgproc.remap(img, mx, my)");
}

}  // namespace vc::python
