#pragma once
// Shared pieces of the blob and morphology subcommands: a binary mask from any image.
#include <type_traits>

#include "command.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/channels.hpp"
#include "vc/imgproc/colour.hpp"

namespace vc::cli::regions {

// 255 where any channel of the pixel is non-zero, else 0 (u8, one channel): the foreground of
// the blob commands, whatever the depth and channel count of the file.
inline Image<u8> foreground_mask(const AnyImage& image) {
  return image.visit([](const auto& img) {
    const int ch = img.channels();
    Image<u8> m(img.width(), img.height(), 1);
    parallel_rows(img.height(), img.width(), [&](Index y0, Index y1) {
      for (Index y = y0; y < y1; ++y) {
        const auto* s = img.row(y);
        u8* d = m.row(y);
        for (Index x = 0; x < img.width(); ++x) {
          bool on = false;
          for (int c = 0; c < ch; ++c) on |= s[x * ch + c] != 0;
          d[x] = on ? 255 : 0;
        }
      }
    });
    return m;
  });
}

// The picture results are drawn on: an 8-bit input as RGB (or RGBA; grey and grey + alpha
// become RGB).
inline Image<u8> canvas(const Image<u8>& in) {
  if (in.channels() >= 3) return in.clone();
  if (in.channels() == 1) return imgproc::grey_to_rgb(in.view());
  return imgproc::grey_to_rgb(imgproc::extract_channel(in.view(), 0).cview());
}

}  // namespace vc::cli::regions
