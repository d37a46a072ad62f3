#pragma once
// Canvas<T>: the pixel writes of the OpenCV-style drawing functions (drawing.hpp), for any
// element type and 1-4 channels: set a pixel, fill a row span, blend by an 8-bit coverage.
// Every write is clipped to the image here, so the shape algorithms never index outside it.
// Private to vc::raster.
#include <algorithm>
#include <cstring>

#include "vc/core/image.hpp"
#include "vc/core/saturate.hpp"
#include "vc/raster/draw.hpp"

namespace vc::raster::detail {

template <PixelType T>
class Canvas {
 public:
  Canvas(ImageView<T> image, const Colour& colour) : image_(image), channels_(image.channels()) {
    for (int c = 0; c < 4; ++c) value_[c] = saturate<T>(colour[std::size_t(c)]);
  }

  Index width() const { return image_.width(); }
  Index height() const { return image_.height(); }
  int channels() const { return channels_; }
  bool contains(Index x, Index y) const {
    return x >= 0 && y >= 0 && x < image_.width() && y < image_.height();
  }

  void set(Index x, Index y) const {
    if (contains(x, y)) put(image_.row(y) + x * channels_);
  }

  // Pixels x0..x1 (both included) of row y, clipped to the image.
  void hline(Index y, Index x0, Index x1) const {
    if (y < 0 || y >= image_.height()) return;
    x0 = std::max<Index>(x0, 0);
    x1 = std::min<Index>(x1, image_.width() - 1);
    if (x0 > x1) return;
    T* px = image_.row(y) + x0 * channels_;
    const Index n = (x1 - x0 + 1) * channels_;
    if (channels_ == 1) {
      std::fill(px, px + n, value_[0]);
      return;
    }
    // The first pixel, then copies of what is written so far, doubling (few calls for long runs).
    put(px);
    Index done = channels_;
    while (done < n) {
      const Index k = std::min(done, n - done);
      std::memcpy(px + done, px, std::size_t(k) * sizeof(T));
      done += k;
    }
  }

  // One anti-aliasing sample of weight a / 256 (0 <= a <= 255): OpenCV's 8-bit blend
  // v += ((colour - v) a + 127) >> 8, which cv::line applies twice per sample (LINE_AA in
  // OpenCV 4.6), so the pixel ends at coverage 1 - (1 - a/256)^2. Integer element types use
  // the same integer blend (in 64 bits, saturated); f32 blends exactly in double.
  void blend(Index x, Index y, int a) const {
    if (contains(x, y)) blend_at(image_.row(y) + x * channels_, a);
  }

  // The same on a pixel known to be inside.
  void blend_at(T* px, int a) const {
    switch (channels_) {
      case 1:
        blend_n<1>(px, a);
        break;
      case 3:
        blend_n<3>(px, a);
        break;
      case 4:
        blend_n<4>(px, a);
        break;
      default:
        blend_n<2>(px, a);
        break;
    }
  }
  T* pixel(Index x, Index y) const { return image_.row(y) + x * channels_; }

 private:
  template <int C>
  void blend_n(T* px, int a) const {
    for (int c = 0; c < C; ++c) {
      if constexpr (std::is_same_v<T, f32>) {
        double v = double(px[c]);
        const double w = a / 256.0;
        v += (double(value_[c]) - v) * w;
        v += (double(value_[c]) - v) * w;
        px[c] = f32(v);
      } else if constexpr (std::is_same_v<T, u8>) {
        int v = px[c];
        const int target = value_[c];
        v += ((target - v) * a + 127) >> 8;
        v += ((target - v) * a + 127) >> 8;
        px[c] = u8(v);
      } else {
        long long v = px[c];
        const long long target = value_[c];
        v += ((target - v) * a + 127) >> 8;
        v += ((target - v) * a + 127) >> 8;
        px[c] = saturate<T>(v);
      }
    }
  }

  void put(T* px) const {
    switch (channels_) {
      case 1:
        px[0] = value_[0];
        break;
      case 3:
        px[0] = value_[0], px[1] = value_[1], px[2] = value_[2];
        break;
      case 4:
        px[0] = value_[0], px[1] = value_[1], px[2] = value_[2], px[3] = value_[3];
        break;
      default:
        px[0] = value_[0], px[1] = value_[1];
        break;
    }
  }

  ImageView<T> image_;
  int channels_;
  T value_[4];
};

}  // namespace vc::raster::detail
