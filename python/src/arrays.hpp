#pragma once
// NumPy arrays in and out of viscomp.
//
// In: an H×W or H×W×C array (C = 1..4) of uint8, uint16, int16, int32 or float32 is viewed
// in place whenever an ImageView can describe it: pixels interleaved with no gap (channel
// stride = item size, pixel stride = C × item size), any row stride (negative too), aligned.
// Anything else (a channel slice, a column step, a byte-swapped dtype, a misaligned buffer)
// is copied once into a C-contiguous array first. No viscomp kernel needs the 64-byte row
// layout of vc::Image, so no view is ever copied for alignment.
//
// Out: a result Image<T> is moved into a capsule that is the array's base, so the array owns
// viscomp's buffer (no copy) and frees it when the array goes.
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "pch.hpp"
#include "vc/core/border.hpp"
#include "vc/core/image.hpp"

namespace vc::imgproc {}

namespace vc::python {

namespace py = pybind11;
namespace ip = vc::imgproc;
using namespace pybind11::literals;

// The element type of an ImageView, in the generic lambdas of dispatch().
template <class V>
using elem_t = typename V::element_type;

// A dtype or array kind the operation does not take; Python sees viscomp.DTypeError (a
// TypeError).
class TypeMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InputImage {
 public:
  // Throws TypeMismatch or vc::Error (InvalidArgument) naming `op` and `arg`.
  InputImage(py::handle obj, std::string_view op, std::string_view arg = "img");

  Depth depth() const { return depth_; }
  Index width() const { return width_; }
  Index height() const { return height_; }
  int channels() const { return channels_; }
  // True for an H×W×C array (also C = 1): single-channel results keep the channel axis.
  bool channel_axis() const { return channel_axis_; }
  // True when the pixels are the caller's (no copy was needed).
  bool is_view() const { return is_view_; }
  std::string_view op() const { return op_; }
  std::string_view arg() const { return arg_; }

  template <PixelType T>
  ImageView<const T> view() const {
    return {static_cast<const T*>(data_), width_, height_, channels_, stride_};
  }

 private:
  py::array array_;  // keeps the pixels alive while the view is used
  std::string op_, arg_;
  const void* data_ = nullptr;
  Depth depth_ = Depth::U8;
  Index width_ = 0, height_ = 0, stride_ = 0;
  int channels_ = 1;
  bool channel_axis_ = false;
  bool is_view_ = true;
};

// Shape rule of a result: H×W×C, or H×W for one channel unless `channel_axis`.
py::array wrap_pixels(void* owner, void (*free_owner)(void*), Depth depth, void* data, Index width,
                      Index height, int channels, Index stride, bool channel_axis);

template <PixelType T>
py::array to_numpy(Image<T>&& img, bool channel_axis = false) {
  auto* owner = new Image<T>(std::move(img));
  return wrap_pixels(
      owner, [](void* p) { delete static_cast<Image<T>*>(p); }, depth_of<T>(), owner->data(),
      owner->width(), owner->height(), owner->channels(), owner->stride_bytes(), channel_axis);
}

// A result with the input's channel-axis rule (channel-preserving operations).
template <PixelType T>
py::array like_input(Image<T>&& img, const InputImage& in) {
  return to_numpy(std::move(img), in.channel_axis());
}

[[noreturn]] void throw_dtype(const InputImage& in, std::initializer_list<Depth> accepted);

// Calls f(ImageView<const T>) for the input's element type among Ts; TypeMismatch otherwise.
template <PixelType... Ts, class F>
py::object dispatch(const InputImage& in, F&& f) {
  py::object out;
  const bool done =
      ((in.depth() == depth_of<Ts>() ? (out = f(in.view<Ts>()), true) : false) || ...);
  if (!done) throw_dtype(in, {depth_of<Ts>()...});
  return out;
}

// The `dtype` argument of operations whose output type is chosen (None: `fallback`): a NumPy
// dtype, its name or a type such as numpy.float32.
Depth depth_arg(py::handle dtype, Depth fallback, std::string_view op);

// Calls f(std::type_identity<T>{}) for the output depth d among Ts; TypeMismatch otherwise.
template <PixelType... Ts, class F>
py::object dispatch_depth(Depth d, std::string_view op, F&& f) {
  py::object out;
  const bool done =
      ((d == depth_of<Ts>() ? (out = f(std::type_identity<Ts>{}), true) : false) || ...);
  if (!done)
    throw TypeMismatch(std::string(op) +
                       ": argument 'dtype': not an output type of this operation");
  return out;
}

// Runs f() with the GIL released: the kernels touch no Python object.
template <class F>
auto nogil(F&& f) {
  py::gil_scoped_release release;
  return f();
}

// BGR(A) <-> RGB(A) of an H×W×3 or H×W×4 array (a copy); any other object passes through.
py::object swap_red_blue(py::object arr);

// A channel count check for the operations that need one: vc::Error naming the argument.
void check_channels(const InputImage& in, int lo, int hi);

// An enum from its C++ name, also spelt with _ for - ("ccoeff_normed"); the list of names
// in the error.
template <class E, class Parse>
E parse_name(Parse parse, std::string_view name, std::string_view op, std::string_view arg,
             std::string_view choices) {
  std::string dashed(name);
  for (char& c : dashed) c = c == '_' ? '-' : c;
  if (std::optional<E> v = parse(name)) return *v;
  if (std::optional<E> v = parse(dashed)) return *v;
  throw_invalid(op, arg,
                "unknown name '" + std::string(name) + "' (one of " + std::string(choices) + ")");
}

// An enum from a fixed list of Python-side names, with the list in the error.
template <class E>
E choose(std::string_view name, std::string_view op, std::string_view arg,
         std::initializer_list<std::pair<std::string_view, E>> names) {
  std::string list;
  for (const auto& [n, v] : names) {
    if (n == name) return v;
    list += (list.empty() ? "" : ", ") + std::string(n);
  }
  throw_invalid(op, arg, "unknown name '" + std::string(name) + "' (one of " + list + ")");
}

// A border mode by its C++ name (vc::parse_border).
Border border_named(const std::string& name, std::string_view op);

// Binders, one per file.
void bind_io(py::module_& m);
void bind_io_compression(py::module_ m);
void bind_channel_order(py::module_& m);  // in io.cpp
void bind_imgproc_point(py::module_& m);
void bind_imgproc_filter(py::module_& m);
void bind_imgproc_geometry(py::module_& m);
void bind_imgproc_regions(py::module_& m);
void bind_scene(py::module_& m);

}  // namespace vc::python
