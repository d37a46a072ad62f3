// The NumPy ↔ ImageView conversion (see arrays.hpp for the rules).
#include "arrays.hpp"

#include <cstdint>

#include "vc/core/error.hpp"

namespace vc::python {

namespace {

// The native dtype of each depth; nullopt for a dtype viscomp has no element type for.
std::optional<Depth> depth_of_dtype(const py::dtype& dt) {
  if (dt.equal(py::dtype::of<u8>())) return Depth::U8;
  if (dt.equal(py::dtype::of<u16>())) return Depth::U16;
  if (dt.equal(py::dtype::of<s16>())) return Depth::S16;
  if (dt.equal(py::dtype::of<s32>())) return Depth::S32;
  if (dt.equal(py::dtype::of<f32>())) return Depth::F32;
  return std::nullopt;
}

py::dtype dtype_of(Depth d) {
  switch (d) {
    case Depth::U8:
      return py::dtype::of<u8>();
    case Depth::U16:
      return py::dtype::of<u16>();
    case Depth::S16:
      return py::dtype::of<s16>();
    case Depth::S32:
      return py::dtype::of<s32>();
    case Depth::F32:
      break;
  }
  return py::dtype::of<f32>();
}

std::string_view numpy_name(Depth d) {
  switch (d) {
    case Depth::U8:
      return "uint8";
    case Depth::U16:
      return "uint16";
    case Depth::S16:
      return "int16";
    case Depth::S32:
      return "int32";
    case Depth::F32:
      break;
  }
  return "float32";
}

std::string where(std::string_view op, std::string_view arg) {
  return std::string(op) + ": argument '" + std::string(arg) + "': ";
}

}  // namespace

InputImage::InputImage(py::handle obj, std::string_view op, std::string_view arg)
    : op_(op), arg_(arg) {
  if (!py::isinstance<py::array>(obj))
    throw TypeMismatch(where(op, arg) + "expected a NumPy array, got " +
                       std::string(py::str(obj.get_type().attr("__name__"))));
  array_ = py::reinterpret_borrow<py::array>(obj);
  py::dtype dt = array_.dtype();
  auto depth = depth_of_dtype(dt);
  if (!depth) {
    // The same kind in the other byte order is converted; anything else is refused.
    py::dtype native = dt.attr("newbyteorder")("=");
    depth = depth_of_dtype(native);
    if (!depth)
      throw TypeMismatch(where(op, arg) + "dtype " + std::string(py::str(dt)) +
                         " is not an image type (uint8, uint16, int16, int32 or float32)");
  }
  depth_ = *depth;
  const py::ssize_t nd = array_.ndim();
  check_arg(nd == 2 || nd == 3, op, arg,
            "must be H×W or H×W×C, got " + std::to_string(nd) + " dimension(s)");
  height_ = array_.shape(0);
  width_ = array_.shape(1);
  check_arg(nd == 2 || (array_.shape(2) >= 1 && array_.shape(2) <= 4), op, arg,
            "has " + std::to_string(array_.shape(nd - 1)) + " channels, needs 1..4");
  channels_ = nd == 3 ? int(array_.shape(2)) : 1;
  channel_axis_ = nd == 3;
  check_arg(width_ > 0 && height_ > 0, op, arg, "image is empty");

  const auto item = py::ssize_t(depth_bytes(depth_));
  auto viewable = [&](const py::array& a) {
    if (!a.dtype().equal(dtype_of(depth_))) return false;
    if (reinterpret_cast<std::uintptr_t>(a.data()) % std::uintptr_t(item) != 0) return false;
    if (nd == 3 && channels_ > 1 && a.strides(2) != item) return false;
    if (width_ > 1 && a.strides(1) != item * channels_) return false;
    return height_ == 1 || a.strides(0) % item == 0;
  };
  if (!viewable(array_)) {
    array_ = py::module_::import("numpy").attr("ascontiguousarray")(array_, dtype_of(depth_));
    is_view_ = false;
  }
  data_ = array_.data();
  stride_ = height_ > 1 ? Index(array_.strides(0)) : Index(width_ * channels_ * item);
}

py::array wrap_pixels(void* owner, void (*free_owner)(void*), Depth depth, void* data, Index width,
                      Index height, int channels, Index stride, bool channel_axis) {
  py::capsule base(owner, free_owner);  // owns the image from here on, even if a throw follows
  const auto item = py::ssize_t(depth_bytes(depth));
  std::vector<py::ssize_t> shape{height, width}, strides{stride, item * channels};
  if (channels > 1 || channel_axis) {
    shape.push_back(channels);
    strides.push_back(item);
  }
  if (data == nullptr) return py::array(dtype_of(depth), shape);  // an empty result
  return py::array(dtype_of(depth), shape, strides, data, base);
}

// viscomp.rgb_to_bgr's channel swap (BGR(A) <-> RGB(A)); other arrays pass through.
py::object swap_red_blue(py::object arr) {
  py::array a = py::array::ensure(arr);
  if (!a || a.ndim() != 3 || a.shape(2) < 3) return arr;
  py::list order;
  for (int c : {2, 1, 0, 3}) {
    if (c < a.shape(2)) order.append(c);
  }
  return py::module_::import("numpy").attr("take")(a, order, py::arg("axis") = 2);
}

Depth depth_arg(py::handle dtype, Depth fallback, std::string_view op) {
  if (dtype.is_none()) return fallback;
  py::dtype dt = py::dtype::from_args(py::reinterpret_borrow<py::object>(dtype));
  if (auto d = depth_of_dtype(dt)) return *d;
  throw TypeMismatch(std::string(op) + ": argument 'dtype': " + std::string(py::str(dt)) +
                     " is not an image type (uint8, uint16, int16, int32 or float32)");
}

void throw_dtype(const InputImage& in, std::initializer_list<Depth> accepted) {
  std::string list;
  for (Depth d : accepted) list += (list.empty() ? "" : ", ") + std::string(numpy_name(d));
  throw TypeMismatch(where(in.op(), in.arg()) + "dtype " + std::string(numpy_name(in.depth())) +
                     " is not supported (takes " + list + ")");
}

Border border_named(const std::string& name, std::string_view op) {
  return parse_name<Border>(parse_border, name, op, "border",
                            "constant, replicate, reflect, reflect101, wrap");
}

void check_channels(const InputImage& in, int lo, int hi) {
  if (in.channels() < lo || in.channels() > hi) {
    std::string want =
        lo == hi ? std::to_string(lo) : std::to_string(lo) + ".." + std::to_string(hi);
    throw_invalid(in.op(), in.arg(),
                  "has " + std::to_string(in.channels()) + " channels, needs " + want);
  }
}

}  // namespace vc::python
