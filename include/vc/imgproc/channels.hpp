#pragma once
// Channel split, merge and extraction, and alpha compositing.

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

// Porter & Duff (1984) "over": fg (RGBA, straight alpha) over bg (RGB or RGBA, same size):
//   out = fg × a + bg × (1 - a),  a = fg.alpha / M  (alpha of an RGBA result: a + bg_a (1 - a))
// computed in float and rounded. dst has bg's channel count; dst may be bg (in place).
template <class T>
void alpha_compose(ImageView<const T> fg, ImageView<const T> bg, ImageView<T> dst);
template <class T>
Image<T> alpha_compose(ImageView<const T> fg, ImageView<const T> bg);

}  // namespace vc::imgproc
