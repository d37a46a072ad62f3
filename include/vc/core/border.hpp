#pragma once
// Border modes: how a coordinate outside [0, n) maps back into the image, as OpenCV names them
// (pixels "abcdefgh", | marks the image edge):
//   Constant    iiiiii|abcdefgh|iiiiiii   (a given value)
//   Replicate   aaaaaa|abcdefgh|hhhhhhh
//   Reflect     fedcba|abcdefgh|hgfedcb   (edge pixel repeated)
//   Reflect101  gfedcb|abcdefgh|gfedcba   (edge pixel not repeated; OpenCV's default)
//   Wrap        cdefgh|abcdefgh|abcdefg

#include <optional>
#include <string_view>

#include "vc/core/pixel.hpp"

namespace vc {

enum class Border { Constant, Replicate, Reflect, Reflect101, Wrap };

// Maps i into [0, n) for the mode; returns -1 for Constant when i is outside. n must be > 0.
// Handles any distance outside, also offsets larger than n.
constexpr Index border_index(Index i, Index n, Border mode) {
  if (i >= 0 && i < n) return i;
  switch (mode) {
    case Border::Constant: return -1;
    case Border::Replicate: return i < 0 ? 0 : n - 1;
    case Border::Wrap: {
      Index r = i % n;
      return r < 0 ? r + n : r;
    }
    case Border::Reflect: {
      const Index period = 2 * n;
      Index r = i % period;
      if (r < 0) r += period;
      return r < n ? r : period - 1 - r;
    }
    case Border::Reflect101: {
      if (n == 1) return 0;
      const Index period = 2 * n - 2;
      Index r = i % period;
      if (r < 0) r += period;
      return r < n ? r : period - r;
    }
  }
  return -1;
}

std::string_view to_string(Border mode);
// Parses "constant", "replicate", "reflect", "reflect101" (or "reflect-101"), "wrap".
std::optional<Border> parse_border(std::string_view name);

}  // namespace vc
