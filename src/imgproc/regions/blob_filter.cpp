// filter_blobs and fill_holes: one labelling, a decision per component, one pass to write.
#include "vc/imgproc/blob_filter.hpp"

#include <vector>

#include "checks.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc {

namespace {

// out(x, y) = 255 where keep[label(x, y)] or src(x, y) != 0 when or_src, else 0.
Image<u8> write_mask(ImageView<const u8> src, ImageView<const s32> labels,
                     const std::vector<unsigned char>& keep, bool or_src) {
  Image<u8> out(src.width(), src.height(), 1);
  parallel_rows(src.height(), src.width(), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const u8* s = src.row(y);
      const s32* l = labels.row(y);
      u8* d = out.row(y);
      for (Index x = 0; x < src.width(); ++x)
        d[x] = (or_src && s[x]) || keep[std::size_t(l[x])] ? 255 : 0;
    }
  });
  return out;
}

void check_mask(const char* op, ImageView<const u8> src) {
  detail::check_not_empty(op, src);
  detail::check_channels(op, src, 1, 1);
}

}  // namespace

Image<u8> filter_blobs(ImageView<const u8> src, Index min_area, Index max_area,
                       Connectivity connectivity) {
  const char* op = "filter_blobs";
  check_mask(op, src);
  check_arg(min_area >= 0, op, "min_area", "must be >= 0");
  check_arg(max_area >= min_area, op, "max_area", "must be >= min_area");
  Image<s32> labels(src.width(), src.height(), 1);
  std::vector<ComponentStats> stats;
  const Index n = connected_components<s32>(src, labels.view(), connectivity, &stats);
  std::vector<unsigned char> keep(std::size_t(n), 0);
  for (Index i = 1; i < n; ++i) {
    const Index a = stats[std::size_t(i)].area;
    keep[std::size_t(i)] = a >= min_area && a <= max_area;
  }
  return write_mask(src, labels.view(), keep, false);
}

Image<u8> fill_holes(ImageView<const u8> src, Connectivity background) {
  const char* op = "fill_holes";
  check_mask(op, src);
  const Index w = src.width(), h = src.height();
  Image<u8> inverse(w, h, 1);
  parallel_rows(h, w, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const u8* s = src.row(y);
      u8* d = inverse.row(y);
      for (Index x = 0; x < w; ++x) d[x] = s[x] ? 0 : 255;
    }
  });
  Image<s32> labels(w, h, 1);
  std::vector<ComponentStats> stats;
  const Index n = connected_components<s32>(inverse.view(), labels.view(), background, &stats);
  // A background component is a hole when its bounding box stays off the image's edge.
  std::vector<unsigned char> hole(std::size_t(n), 0);
  for (Index i = 1; i < n; ++i) {
    const ComponentStats& c = stats[std::size_t(i)];
    hole[std::size_t(i)] = c.left > 0 && c.top > 0 && c.left + c.width < w && c.top + c.height < h;
  }
  return write_mask(src, labels.view(), hole, true);
}

}  // namespace vc::imgproc
