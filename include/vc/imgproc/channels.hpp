#pragma once
// Channel split, merge and extraction (compositing: composite.hpp).

#include <span>
#include <vector>

#include "vc/core/image.hpp"

namespace vc::imgproc {

// One single-channel image per channel of src (cv::split).
template <class T>
std::vector<Image<T>> split_channels(ImageView<const T> src);
// Interleaves 1..4 single-channel planes of equal size into one image (cv::merge).
template <class T>
Image<T> merge_channels(std::span<const ImageView<const T>> planes);
// Channel c (0-based, < channels) of src as a single-channel image (cv::extractChannel).
template <class T>
void extract_channel(ImageView<const T> src, ImageView<T> dst, int c);
template <class T>
Image<T> extract_channel(ImageView<const T> src, int c);

}  // namespace vc::imgproc
