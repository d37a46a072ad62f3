#pragma once
// Contrast-limited adaptive histogram equalisation (Zuiderveld, "Contrast Limited Adaptive
// Histogram Equalization", Graphics Gems IV, 1994), computed as cv::CLAHE does:
//  * the image is cut into tiles_x × tiles_y tiles (padded by reflect-101 at the right and
//    bottom when its size is not a multiple of the tile count);
//  * each tile's histogram is clipped at max(int(clip_limit × tile_pixels / 256), 1) counts,
//    the clipped excess spread evenly over all bins (the remainder one count at a time, every
//    256 / remainder bins from bin 0), and its cdf scaled by 255 / tile_pixels into a table;
//  * each pixel blends the tables of the four nearest tile centres bilinearly (in float).
// u8, 1–4 channels (each channel on its own). clip_limit > 0 finite (OpenCV's default 40);
// tiles_x, tiles_y in 1..256 and at most the image size. Not in place.

#include "vc/core/image.hpp"

namespace vc::imgproc {

struct ClaheOptions {
  double clip_limit = 40.0;
  int tiles_x = 8;
  int tiles_y = 8;
};

void clahe(ImageView<const u8> src, ImageView<u8> dst, const ClaheOptions& options = {});
Image<u8> clahe(ImageView<const u8> src, const ClaheOptions& options = {});

namespace detail {
// The scalar reference of clahe (the blend one pixel at a time); the SIMD blend of
// one-channel images is tested against it bit for bit.
void clahe_reference(ImageView<const u8> src, ImageView<u8> dst, const ClaheOptions& options = {});
}  // namespace detail

}  // namespace vc::imgproc
