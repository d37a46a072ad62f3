// Channel split, merge and extract.
#include "vc/imgproc/channels.hpp"

#include "checks.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc {

template <class T>
void extract_channel(ImageView<const T> src, ImageView<T> dst, int c) {
  detail::check_not_empty("extract_channel", src);
  check_arg(c >= 0 && c < src.channels(), "extract_channel", "c",
            "channel index is outside the image's channels");
  detail::check_dst("extract_channel", src, dst, 1);
  const int ch = src.channels();
  parallel_rows(src.height(), src.width(), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const T* s = src.row(y) + c;
      T* d = dst.row(y);
      for (Index x = 0; x < src.width(); ++x) d[x] = s[x * ch];
    }
  });
}
template <class T>
Image<T> extract_channel(ImageView<const T> src, int c) {
  Image<T> out(src.width(), src.height(), 1);
  extract_channel<T>(src, out.view(), c);
  return out;
}

template <class T>
std::vector<Image<T>> split_channels(ImageView<const T> src) {
  detail::check_not_empty("split_channels", src);
  std::vector<Image<T>> out;
  for (int c = 0; c < src.channels(); ++c) out.push_back(extract_channel<T>(src, c));
  return out;
}

template <class T>
Image<T> merge_channels(std::span<const ImageView<const T>> planes) {
  check_arg(!planes.empty() && planes.size() <= 4, "merge_channels", "planes", "needs 1..4 planes");
  for (const auto& p : planes) {
    detail::check_not_empty("merge_channels", p, "planes");
    detail::check_channels("merge_channels", p, 1, 1, "planes");
    check_arg(p.size() == planes[0].size(), "merge_channels", "planes",
              "must all have the same size");
  }
  const int ch = int(planes.size());
  Image<T> out(planes[0].width(), planes[0].height(), ch);
  parallel_rows(out.height(), out.width(), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      T* d = out.row(y);
      for (int c = 0; c < ch; ++c) {
        const T* s = planes[std::size_t(c)].row(y);
        for (Index x = 0; x < out.width(); ++x) d[x * ch + c] = s[x];
      }
    }
  });
  return out;
}

#define VC_INSTANTIATE_CHANNELS(T)                                                      \
  template void extract_channel<T>(ImageView<const T>, ImageView<T>, int);              \
  template Image<T> extract_channel<T>(ImageView<const T>, int);                        \
  template std::vector<Image<T>> split_channels<T>(ImageView<const T>);                 \
  template Image<T> merge_channels<T>(std::span<const ImageView<const T>>);
VC_INSTANTIATE_CHANNELS(u8)
VC_INSTANTIATE_CHANNELS(u16)
VC_INSTANTIATE_CHANNELS(f32)

}  // namespace vc::imgproc
