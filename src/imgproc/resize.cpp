// Resize (resize.hpp): validation and the choice of path (resize_plan.hpp): nearest,
// integer or fractional area, or the separable kernels.
#include "vc/imgproc/resize.hpp"

#include "checks.hpp"
#include "resize_plan.hpp"

namespace vc::imgproc {
namespace {

using namespace detail;

template <class T>
void resize_as(ImageView<const T> src, ImageView<T> dst, Interpolation interp, bool simd) {
  detail::check_not_empty("resize", src);
  detail::check_channels("resize", src, 1, 4);
  check_arg(!dst.empty() && dst.channels() == src.channels(), "resize", "dst",
            "must be non-empty with the source's channels");
  check_arg(dst.width() <= 65536 && dst.height() <= 65536, "resize", "size",
            "must be at most 65536 each way");
  check_arg(src.data() != dst.data(), "resize", "dst", "must not be the source (not in place)");
  const Index sw = src.width(), sh = src.height(), dw = dst.width(), dh = dst.height();
  const bool int_x = sw % dw == 0, int_y = sh % dh == 0;
  if (interp == Interpolation::Nearest) return resize_nearest(src, dst, simd);
  if (interp == Interpolation::Linear && int_x && int_y && sw == 2 * dw && sh == 2 * dh)
    return resize_area_blocks(src, dst, 2, 2, simd);
  if (interp == Interpolation::Area && sw >= dw && sh >= dh) {
    if (int_x && int_y) return resize_area_blocks(src, dst, int(sw / dw), int(sh / dh), simd);
    return resize_area_fractional(src, dst, simd);
  }
  resize_separable(src, dst, interp, simd);
}

}  // namespace

template <class T>
void resize(ImageView<const T> src, ImageView<T> dst, Interpolation interp) {
  resize_as<T>(src, dst, interp, true);
}

namespace detail {
template <class T>
void resize_reference(ImageView<const T> src, ImageView<T> dst, Interpolation interp) {
  resize_as<T>(src, dst, interp, false);
}
template void resize_reference<u8>(ImageView<const u8>, ImageView<u8>, Interpolation);
template void resize_reference<u16>(ImageView<const u16>, ImageView<u16>, Interpolation);
template void resize_reference<f32>(ImageView<const f32>, ImageView<f32>, Interpolation);
}  // namespace detail

template <class T>
Image<T> resize(ImageView<const T> src, Size2 size, Interpolation interp) {
  check_arg(size.width >= 1 && size.height >= 1 && size.width <= 65536 && size.height <= 65536,
            "resize", "size", "must be within 1..65536 each way");
  Image<T> out(size.width, size.height, src.channels());
  resize<T>(src, out.view(), interp);
  return out;
}

template void resize<u8>(ImageView<const u8>, ImageView<u8>, Interpolation);
template void resize<u16>(ImageView<const u16>, ImageView<u16>, Interpolation);
template void resize<f32>(ImageView<const f32>, ImageView<f32>, Interpolation);
template Image<u8> resize<u8>(ImageView<const u8>, Size2, Interpolation);
template Image<u16> resize<u16>(ImageView<const u16>, Size2, Interpolation);
template Image<f32> resize<f32>(ImageView<const f32>, Size2, Interpolation);

}  // namespace vc::imgproc
