// Histogram equalisation through a per-channel table (see equalize.hpp for the formula).
#include "vc/imgproc/equalize.hpp"

#include <vector>

#include "checks.hpp"
#include "vc/core/saturate.hpp"
#include "vc/imgproc/histogram.hpp"
#include "vc/imgproc/lut.hpp"

namespace vc::imgproc {

template <class T>
void equalize_hist(ImageView<const T> src, ImageView<T> dst) {
  static_assert(std::is_same_v<T, u8> || std::is_same_v<T, u16>);
  detail::check_not_empty("equalize_hist", src);
  detail::check_channels("equalize_hist", src, 1, 4);
  check_same_shape("equalize_hist", src, dst);
  const Histogram h = histogram(src, int(full_scale<T>()) + 1);
  const int ch = src.channels();
  const std::size_t n = std::size_t(h.bins);
  std::vector<T> table(n * std::size_t(ch));
  const std::uint64_t total = std::uint64_t(src.width()) * std::uint64_t(src.height());
  for (int c = 0; c < ch; ++c) {
    const auto& cnt = h.counts[std::size_t(c)];
    std::size_t i = 0;
    while (cnt[i] == 0) ++i;
    if (cnt[i] == total) {  // constant channel: identity
      for (std::size_t v = 0; v < n; ++v) table[v * ch + c] = T(v);
      continue;
    }
    // Float scale as equalizeHist computes it; the product rounds to nearest even.
    const float scale = float(full_scale<T>()) / float(total - cnt[i]);
    for (std::size_t v = 0; v <= i; ++v) table[v * ch + c] = 0;
    std::uint64_t sum = 0;
    for (++i; i < n; ++i) {
      sum += cnt[i];
      table[i * ch + c] = saturate<T>(float(sum) * scale);
    }
  }
  apply_lut(src, dst, std::span<const T>(table));
}

template <class T>
Image<T> equalize_hist(ImageView<const T> src) {
  Image<T> out(src.width(), src.height(), src.channels());
  equalize_hist<T>(src, out.view());
  return out;
}

template void equalize_hist<u8>(ImageView<const u8>, ImageView<u8>);
template Image<u8> equalize_hist<u8>(ImageView<const u8>);
template void equalize_hist<u16>(ImageView<const u16>, ImageView<u16>);
template Image<u16> equalize_hist<u16>(ImageView<const u16>);

}  // namespace vc::imgproc
