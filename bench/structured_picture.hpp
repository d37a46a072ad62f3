#pragma once
// The grey test picture of imgproc2_bench and regions_bench: structure (a gradient, discs,
// text-like bars) plus noise, deterministic.
#include <algorithm>
#include <random>

#include "vc/core/image.hpp"

namespace vc::bench {

inline Image<u8> structured_picture(Index w, Index h) {
  Image<u8> img(w, h, 1);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> noise(-12, 12);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x) {
      int v = int(60 + 120 * x / w);
      const Index cx = x % 256 - 128, cy = y % 256 - 128;
      if (cx * cx + cy * cy < 60 * 60) v = 220;
      if ((x / 16 + y / 64) % 7 == 0) v = 30;
      v += noise(rng);
      img.at(x, y) = u8(std::clamp(v, 0, 255));
    }
  return img;
}

}  // namespace vc::bench
