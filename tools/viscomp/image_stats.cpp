#include "image_stats.hpp"

#include <algorithm>
#include <cstdint>
#include <type_traits>

namespace vc::cli {

template <PixelType T>
static std::vector<ChannelStats> stats_of(const Image<T>& img) {
  const int ch = img.channels();
  std::vector<ChannelStats> out(static_cast<std::size_t>(ch));
  if (img.empty()) return out;
  using Sum = std::conditional_t<std::is_integral_v<T>, std::int64_t, double>;
  std::vector<Sum> sum(std::size_t(ch), 0);
  std::vector<T> lo(static_cast<std::size_t>(ch)), hi(static_cast<std::size_t>(ch));
  for (int c = 0; c < ch; ++c) lo[std::size_t(c)] = hi[std::size_t(c)] = img.at(0, 0, c);
  for (Index y = 0; y < img.height(); ++y) {
    const T* row = img.row(y);
    for (Index x = 0; x < img.width(); ++x)
      for (int c = 0; c < ch; ++c) {
        const T v = row[x * ch + c];
        sum[std::size_t(c)] += Sum(v);
        lo[std::size_t(c)] = std::min(lo[std::size_t(c)], v);
        hi[std::size_t(c)] = std::max(hi[std::size_t(c)], v);
      }
  }
  const double n = double(img.width()) * double(img.height());
  for (int c = 0; c < ch; ++c) {
    const std::size_t i = std::size_t(c);
    out[i] = {double(lo[i]), double(hi[i]), double(sum[i]) / n};
  }
  return out;
}

std::vector<ChannelStats> channel_stats(const AnyImage& image) {
  return image.visit([](const auto& img) { return stats_of(img); });
}

}  // namespace vc::cli
