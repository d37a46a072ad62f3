// flood_fill (flood_fill.hpp): a breadth-first search over pixels, the region's pixels kept in
// order of discovery (the queue is the region), painted once the search ends so that every
// comparison sees original values.
#include "vc/imgproc/flood_fill.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "checks.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc {

namespace {

// Per channel: one value for all, or one each; `what` names the argument.
std::vector<double> per_channel(const char* op, const char* what, std::span<const double> v, int ch,
                                double fallback) {
  if (v.empty()) return std::vector<double>(std::size_t(ch), fallback);
  check_arg(v.size() == 1 || v.size() == std::size_t(ch), op, what,
            "needs 1 value or one per channel (" + std::to_string(ch) + ")");
  std::vector<double> out(static_cast<std::size_t>(ch));
  for (int c = 0; c < ch; ++c) {
    out[std::size_t(c)] = v[v.size() == 1 ? 0 : std::size_t(c)];
    detail::check_finite(op, what, out[std::size_t(c)]);
  }
  return out;
}

// q − p within [−lo, up] in every channel, OpenCV's Diff* functors: integer differences against
// the floored bounds, f32 differences in float.
template <PixelType T>
class InRange {
 public:
  InRange(const std::vector<double>& lo, const std::vector<double>& up) {
    for (std::size_t c = 0; c < lo.size(); ++c) {
      if constexpr (std::is_same_v<T, f32>) {
        lo_f_.push_back(-float(lo[c]));
        up_f_.push_back(float(up[c]));
      } else {
        // Bounds past any difference of the type are the same as "any difference".
        lo_i_.push_back(-std::int64_t(std::min(std::floor(lo[c]), 1e12)));
        up_i_.push_back(std::int64_t(std::min(std::floor(up[c]), 1e12)));
      }
    }
  }
  bool operator()(const T* q, const T* p) const {
    if constexpr (std::is_same_v<T, f32>) {
      for (std::size_t c = 0; c < lo_f_.size(); ++c) {
        const float d = q[c] - p[c];
        if (!(lo_f_[c] <= d && d <= up_f_[c])) return false;
      }
    } else {
      for (std::size_t c = 0; c < lo_i_.size(); ++c) {
        const std::int64_t d = std::int64_t(q[c]) - std::int64_t(p[c]);
        if (d < lo_i_[c] || d > up_i_[c]) return false;
      }
    }
    return true;
  }

 private:
  std::vector<float> lo_f_, up_f_;
  std::vector<std::int64_t> lo_i_, up_i_;
};

}  // namespace

template <PixelType T>
FloodFillResult flood_fill(ImageView<T> image, raster::Point seed,
                           std::span<const double> new_value, const FloodFillOptions& options,
                           ImageView<u8> mask) {
  const char* op = "flood_fill";
  detail::check_not_empty(op, image, "image");
  detail::check_channels(op, image, 1, 4, "image");
  const Index w = image.width(), h = image.height();
  const int ch = image.channels();
  check_arg(
      seed.x >= 0 && seed.y >= 0 && seed.x < w && seed.y < h, op, "seed",
      "(" + std::to_string(seed.x) + ", " + std::to_string(seed.y) + ") is outside the image");
  if (!mask.empty()) detail::check_dst(op, image, mask, 1);
  check_arg(w * h < (Index(1) << 32), op, "image", "must have fewer than 2^32 pixels");
  const std::vector<double> lo = per_channel(op, "lo", options.lo, ch, 0);
  const std::vector<double> up = per_channel(op, "up", options.up, ch, 0);
  for (int c = 0; c < ch; ++c)
    check_arg(lo[std::size_t(c)] >= 0 && up[std::size_t(c)] >= 0, op, "lo/up",
              "must be non-negative");
  check_arg(!new_value.empty() || options.mask_only, op, "new_value", "is empty");
  const std::vector<double> nv =
      options.mask_only ? std::vector<double>() : per_channel(op, "new_value", new_value, ch, 0);

  FloodFillResult result;
  auto barrier = [&](Index x, Index y) { return !mask.empty() && mask.at(x, y) != 0; };
  if (barrier(seed.x, seed.y)) return result;

  const InRange<T> in_range(lo, up);
  std::vector<std::uint8_t> seen(std::size_t(w * h), 0);
  std::vector<std::uint32_t> region;  // the queue: pixels in order of discovery
  const std::vector<T> seed_value(image.row(seed.y) + seed.x * ch,
                                  image.row(seed.y) + (seed.x + 1) * ch);
  region.push_back(std::uint32_t(seed.y * w + seed.x));
  seen[std::size_t(seed.y * w + seed.x)] = 1;
  const bool eight = options.connectivity == Connectivity::Eight;
  static constexpr int kDx[8] = {-1, 1, 0, 0, -1, 1, -1, 1};
  static constexpr int kDy[8] = {0, 0, -1, 1, -1, -1, 1, 1};
  for (std::size_t head = 0; head < region.size(); ++head) {
    const Index px = Index(region[head] % std::uint32_t(w)),
                py = Index(region[head] / std::uint32_t(w));
    const T* p = options.fixed_range ? seed_value.data() : image.row(py) + px * ch;
    for (int k = 0; k < (eight ? 8 : 4); ++k) {
      const Index qx = px + kDx[k], qy = py + kDy[k];
      if (qx < 0 || qy < 0 || qx >= w || qy >= h) continue;
      const std::size_t qi = std::size_t(qy * w + qx);
      if (seen[qi] || barrier(qx, qy) || !in_range(image.row(qy) + qx * ch, p)) continue;
      seen[qi] = 1;
      region.push_back(std::uint32_t(qi));
    }
  }

  Index x0 = w, y0 = h, x1 = -1, y1 = -1;
  std::vector<T> fill(static_cast<std::size_t>(ch));
  for (int c = 0; c < ch && !options.mask_only; ++c)
    fill[std::size_t(c)] = saturate<T>(nv[std::size_t(c)]);
  for (const std::uint32_t i : region) {
    const Index x = Index(i % std::uint32_t(w)), y = Index(i / std::uint32_t(w));
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    if (!options.mask_only) std::copy(fill.begin(), fill.end(), image.row(y) + x * ch);
    if (!mask.empty()) mask.at(x, y) = options.mask_value;
  }
  result.area = Index(region.size());
  result.rect = {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
  return result;
}

#define VC_FLOOD_FILL(T)                                                                       \
  template FloodFillResult flood_fill<T>(ImageView<T>, raster::Point, std::span<const double>, \
                                         const FloodFillOptions&, ImageView<u8>);
VC_FLOOD_FILL(u8)
VC_FLOOD_FILL(u16)
VC_FLOOD_FILL(s16)
VC_FLOOD_FILL(s32)
VC_FLOOD_FILL(f32)

}  // namespace vc::imgproc
