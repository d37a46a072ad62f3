#pragma once
// Our images as cv::Mat headers for the OpenCV oracle tests: the OpenCV depth of a pixel type
// and a view wrapped without a copy (same rows, same stride; the Mat must not outlive it).
#include <cstddef>
#include <opencv2/core.hpp>
#include <type_traits>

#include "vc/core/image.hpp"

namespace vc::test {

template <PixelType T>
constexpr int cv_depth() {
  if constexpr (std::is_same_v<T, u8>)
    return CV_8U;
  else if constexpr (std::is_same_v<T, u16>)
    return CV_16U;
  else if constexpr (std::is_same_v<T, s16>)
    return CV_16S;
  else if constexpr (std::is_same_v<T, s32>)
    return CV_32S;
  else
    return CV_32F;
}

template <PixelType T>
cv::Mat as_mat(ImageView<T> v) {
  using U = std::remove_const_t<T>;
  return cv::Mat(int(v.height()), int(v.width()), CV_MAKETYPE(cv_depth<U>(), v.channels()),
                 const_cast<U*>(v.data()), std::size_t(v.stride_bytes()));
}
template <PixelType T>
cv::Mat as_mat(Image<T>& img) {
  return as_mat(img.view());
}
template <PixelType T>
cv::Mat as_mat(const Image<T>& img) {
  return as_mat(img.view());
}

}  // namespace vc::test
