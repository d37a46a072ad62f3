// Erosion, dilation and morphologyEx's operations: validation, OpenCV's border constant and
// iteration rules, the compositions, the direct reference, and non-flat erosion and dilation.
#include "vc/imgproc/morphology.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "checks.hpp"
#include "morphology/morph_filter.hpp"
#include "scratch.hpp"
#include "vc/core/convert.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc {

namespace {

constexpr int kMaxIterations = 1 << 16;
constexpr Index kMaxGrownSize = Index(1) << 20;

// OpenCV's morphologyDefaultBorderValue() as createMorphologyFilter resolves it.
template <PixelType T>
T never_wins(bool dilate) {
  if constexpr (std::is_same_v<T, f32>)
    return dilate ? -FLT_MAX : FLT_MAX;
  else
    return dilate ? std::numeric_limits<T>::min() : std::numeric_limits<T>::max();
}

template <PixelType T>
T border_constant(const MorphBorder& b, bool dilate) {
  return b.value ? saturate<T>(*b.value) : never_wins<T>(dilate);
}

template <class S, class D>
bool overlaps(const S& src, const D& dst) {
  auto range = [](const auto& v) {
    const auto* a = reinterpret_cast<const std::byte*>(v.row(0));
    const auto* b = reinterpret_cast<const std::byte*>(v.row(v.height() - 1));
    const auto* lo = std::min(a, b);
    const auto* hi = std::max(a, b) + v.row_elements() * Index(sizeof(*v.data()));
    return std::pair{lo, hi};
  };
  const auto [s0, s1] = range(src);
  const auto [d0, d1] = range(dst);
  return s0 < d1 && d0 < s1;
}

template <PixelType T>
void check_args(const char* op, ImageView<const T> src, ImageView<T> dst,
                const StructuringElement& se, int iterations, const MorphBorder& border) {
  detail::check_not_empty(op, src);
  detail::check_channels(op, src, 1, 4);
  check_same_shape(op, src, dst);
  check_arg(!overlaps(src, dst), op, "dst", "must not overlap src");
  check_arg(se.width >= 1 && se.height >= 1 && se.width <= kMaxElementSize &&
                se.height <= kMaxElementSize &&
                se.values.size() == std::size_t(se.width * se.height),
            op, "element", "must be 1.." + std::to_string(kMaxElementSize) + " on a side");
  check_arg(
      se.anchor.x >= 0 && se.anchor.y >= 0 && se.anchor.x < se.width && se.anchor.y < se.height, op,
      "element", "anchor must be inside the element");
  check_arg(iterations >= 0 && iterations <= kMaxIterations, op, "iterations",
            "must be in 0.." + std::to_string(kMaxIterations));
  if (border.value) detail::check_finite(op, "border value", *border.value);
}

template <PixelType T>
void copy_view(ImageView<const T> src, ImageView<T> dst) {
  copy<T>(src, dst);
}

// An image the shape of like in the calling thread's scratch memory (scratch.hpp).
template <PixelType T, class V>
ImageView<T> scratch_image(detail::ScratchSlot slot, const V& like) {
  const Index row = like.width() * like.channels();
  T* p = detail::thread_scratch<T>(slot, std::size_t(row * like.height()));
  return ImageView<T>(p, like.width(), like.height(), like.channels());
}

// erode / dilate with OpenCV's rules: 0 iterations or a 1 × 1 element copy; a rectangle
// iterated n times is one pass of the grown rectangle; otherwise n passes.
template <PixelType T>
void erode_dilate(const char* op, ImageView<const T> src, ImageView<T> dst,
                  const StructuringElement& se, int iterations, const MorphBorder& border,
                  bool dilate) {
  if (iterations == 0 || se.width * se.height == 1) {
    copy_view(src, dst);
    return;
  }
  check_arg(se.count_nonzero() > 0, op, "element", "has no non-zero value");
  const T constant = border_constant<T>(border, dilate);
  if (iterations > 1 && se.is_rectangle()) {
    const Index w = se.width + (iterations - 1) * (se.width - 1);
    const Index h = se.height + (iterations - 1) * (se.height - 1);
    if (w > kMaxGrownSize || h > kMaxGrownSize)
      throw Error(ErrorCode::LimitExceeded, op, "iterations",
                  "the grown rectangle would be larger than 2^20 pixels on a side");
    StructuringElement g;
    g.width = w;
    g.height = h;
    g.values.assign(std::size_t(w * h), 1);
    g.anchor = {se.anchor.x * iterations, se.anchor.y * iterations};
    detail::morph_filter<T>(src, dst, g, dilate, border.mode, constant);
    return;
  }
  ImageView<T> tmp;
  if (iterations > 1) tmp = scratch_image<T>(detail::kScratchMorphIterate, src);
  // Passes alternate between dst and tmp so that the last one lands in dst.
  ImageView<const T> in = src;
  for (int i = 0; i < iterations; ++i) {
    const bool to_dst = (iterations - 1 - i) % 2 == 0;
    ImageView<T> out = to_dst ? dst : tmp;
    detail::morph_filter<T>(in, out, se, dilate, border.mode, constant);
    in = out;
  }
}

template <PixelType T>
void subtract_saturate(ImageView<const T> a, ImageView<const T> b, ImageView<T> dst) {
  parallel_rows(a.height(), a.row_elements(), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const T *pa = a.row(y), *pb = b.row(y);
      T* d = dst.row(y);
      for (Index i = 0; i < a.row_elements(); ++i) {
        if constexpr (std::is_same_v<T, f32>)
          d[i] = pa[i] - pb[i];
        else
          d[i] = saturate<T>(int(pa[i]) - int(pb[i]));
      }
    }
  });
}

StructuringElement select_values(const StructuringElement& se, std::int8_t v) {
  StructuringElement k = se;
  for (std::int8_t& x : k.values) x = x == v ? 1 : 0;
  return k;
}

}  // namespace

std::string_view to_string(MorphOp op) {
  switch (op) {
    case MorphOp::Erode:
      return "erode";
    case MorphOp::Dilate:
      return "dilate";
    case MorphOp::Open:
      return "open";
    case MorphOp::Close:
      return "close";
    case MorphOp::Gradient:
      return "gradient";
    case MorphOp::TopHat:
      return "tophat";
    case MorphOp::BlackHat:
      return "blackhat";
    case MorphOp::HitMiss:
      return "hitmiss";
    case MorphOp::Boundary:
      return "boundary";
  }
  return "?";
}

std::optional<MorphOp> parse_morph_op(std::string_view name) {
  for (MorphOp op :
       {MorphOp::Erode, MorphOp::Dilate, MorphOp::Open, MorphOp::Close, MorphOp::Gradient,
        MorphOp::TopHat, MorphOp::BlackHat, MorphOp::HitMiss, MorphOp::Boundary})
    if (name == to_string(op)) return op;
  return std::nullopt;
}

namespace {
template <PixelType T>
void checked_erode_dilate(const char* op, ImageView<const T> src, ImageView<T> dst,
                          const StructuringElement& se, int iterations, const MorphBorder& border,
                          bool dilate) {
  check_args(op, src, dst, se, iterations, border);
  erode_dilate<T>(op, src, dst, se, iterations, border, dilate);
  detail::trim_thread_scratch();
}
}  // namespace

template <PixelType T>
void erode(ImageView<const T> src, ImageView<T> dst, const StructuringElement& se, int iterations,
           MorphBorder border) {
  checked_erode_dilate<T>("erode", src, dst, se, iterations, border, false);
}

template <PixelType T>
void dilate(ImageView<const T> src, ImageView<T> dst, const StructuringElement& se, int iterations,
            MorphBorder border) {
  checked_erode_dilate<T>("dilate", src, dst, se, iterations, border, true);
}

template <PixelType T>
void morphology_op(ImageView<const T> src, ImageView<T> dst, MorphOp op,
                   const StructuringElement& se, int iterations, const MorphBorder& border);

template <PixelType T>
void morphology(ImageView<const T> src, ImageView<T> dst, MorphOp op, const StructuringElement& se,
                int iterations, MorphBorder border) {
  const char* name = "morphology";
  check_args(name, src, dst, se, iterations, border);
  morphology_op<T>(src, dst, op, se, iterations, border);
  detail::trim_thread_scratch();
}

template <PixelType T>
void morphology_op(ImageView<const T> src, ImageView<T> dst, MorphOp op,
                   const StructuringElement& se, int iterations, const MorphBorder& border) {
  const char* name = "morphology";
  auto image = [&] { return Image<T>(src.width(), src.height(), src.channels()); };
  auto temp1 = [&] { return scratch_image<T>(detail::kScratchMorphTemp1, src); };
  auto temp2 = [&] { return scratch_image<T>(detail::kScratchMorphTemp2, src); };
  auto ed = [&](ImageView<const T> in, ImageView<T> out, bool dil) {
    erode_dilate<T>(name, in, out, se, iterations, border, dil);
  };
  switch (op) {
    case MorphOp::Erode:
      ed(src, dst, false);
      return;
    case MorphOp::Dilate:
      ed(src, dst, true);
      return;
    case MorphOp::Open:
    case MorphOp::Close: {
      const ImageView<T> tmp = temp1();
      ed(src, tmp, op == MorphOp::Close);
      ed(tmp, dst, op == MorphOp::Open);
      return;
    }
    case MorphOp::Gradient: {
      const ImageView<T> e = temp1();
      ed(src, e, false);
      ed(src, dst, true);
      subtract_saturate<T>(ImageView<const T>(dst), e, dst);
      return;
    }
    case MorphOp::TopHat:
    case MorphOp::BlackHat: {
      const bool top = op == MorphOp::TopHat;
      const ImageView<T> a = temp1(), b = temp2();
      ed(src, a, !top);
      ed(a, b, top);
      if (top)
        subtract_saturate<T>(src, b, dst);
      else
        subtract_saturate<T>(b, src, dst);
      return;
    }
    case MorphOp::Boundary: {
      const ImageView<T> e = temp1();
      ed(src, e, false);
      subtract_saturate<T>(src, e, dst);
      return;
    }
    case MorphOp::HitMiss: {
      if constexpr (!std::is_same_v<T, u8>) {
        throw Error(ErrorCode::Unsupported, name, "src", "hit-or-miss takes u8 images");
      } else {
        detail::check_channels(name, src, 1, 1);
        if (se.count_nonzero() == 0) {
          copy_view(src, dst);
          return;
        }
        const StructuringElement hit = select_values(se, 1), miss = select_values(se, -1);
        // OpenCV: each half that has no cell is all 255.
        Image<u8> e1 = image(), e2 = image();
        if (hit.count_nonzero())
          erode_dilate<u8>(name, src, e1.view(), hit, iterations, border, false);
        else
          fill<u8>(e1.view(), 255.0);
        if (miss.count_nonzero()) {
          Image<u8> inv = image();
          for (Index y = 0; y < src.height(); ++y)
            for (Index x = 0; x < src.width(); ++x) inv.at(x, y) = u8(~src.at(x, y));
          erode_dilate<u8>(name, inv.view(), e2.view(), miss, iterations, border, false);
        } else {
          fill<u8>(e2.view(), 255.0);
        }
        for (Index y = 0; y < src.height(); ++y)
          for (Index x = 0; x < src.width(); ++x) dst.at(x, y) = e1.at(x, y) & e2.at(x, y);
      }
      return;
    }
  }
  throw_invalid(name, "op", "unknown operation");
}

template <PixelType T>
Image<T> morphology(ImageView<const T> src, MorphOp op, const StructuringElement& se,
                    int iterations, MorphBorder border) {
  detail::check_not_empty("morphology", src);
  Image<T> out(src.width(), src.height(), src.channels());
  morphology<T>(src, out.view(), op, se, iterations, border);
  return out;
}

namespace detail {

template <PixelType T>
void morph_reference(ImageView<const T> src, ImageView<T> dst, const StructuringElement& se,
                     bool dilate, MorphBorder border) {
  check_args("morph_reference", src, dst, se, 1, border);
  const T constant = border_constant<T>(border, dilate);
  const int ch = src.channels();
  for (Index y = 0; y < src.height(); ++y)
    for (Index x = 0; x < src.width(); ++x)
      for (int c = 0; c < ch; ++c) {
        bool any = false;
        T best{};
        for (Index j = 0; j < se.height; ++j)
          for (Index i = 0; i < se.width; ++i) {
            if (!se.at(i, j)) continue;
            const Index sx = border_index(x + i - se.anchor.x, src.width(), border.mode);
            const Index sy = border_index(y + j - se.anchor.y, src.height(), border.mode);
            const T v = sx < 0 || sy < 0 ? constant : src.at(sx, sy, c);
            if (!any || (dilate ? v > best : v < best)) best = v;
            any = true;
          }
        dst.at(x, y, c) = best;
      }
}

}  // namespace detail

// Non-flat erosion and dilation (scipy.ndimage's grey_erosion / grey_dilation with structure).
namespace {
template <PixelType T>
Image<T> grey_nonflat(const char* op, ImageView<const T> src, const StructuringElement& fp,
                      std::span<const float> heights, Border border, double cval, bool dilate) {
  detail::check_not_empty(op, src);
  detail::check_channels(op, src, 1, 1);
  check_arg(fp.width >= 1 && fp.height >= 1 && fp.width <= kMaxElementSize &&
                fp.height <= kMaxElementSize &&
                fp.values.size() == std::size_t(fp.width * fp.height),
            op, "footprint", "must be 1.." + std::to_string(kMaxElementSize) + " on a side");
  check_arg(heights.size() == fp.values.size(), op, "heights",
            "needs one value per cell of the footprint");
  check_arg(fp.count_nonzero() > 0, op, "footprint", "has no non-zero value");
  detail::check_finite(op, "cval", cval);
  Image<T> out(src.width(), src.height(), 1);
  const Index ax = fp.anchor.x, ay = fp.anchor.y;
  parallel_rows(src.height(), src.width() * fp.count_nonzero(), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y)
      for (Index x = 0; x < src.width(); ++x) {
        double best = dilate ? -INFINITY : INFINITY;
        for (Index j = 0; j < fp.height; ++j)
          for (Index i = 0; i < fp.width; ++i) {
            if (!fp.at(i, j)) continue;
            const Index px = dilate ? x - i + ax : x + i - ax;
            const Index py = dilate ? y - j + ay : y + j - ay;
            const Index sx = border_index(px, src.width(), border);
            const Index sy = border_index(py, src.height(), border);
            const double v = sx < 0 || sy < 0 ? cval : double(src.at(sx, sy));
            const double s = heights[std::size_t(j * fp.width + i)];
            best = dilate ? std::max(best, v + s) : std::min(best, v - s);
          }
        out.at(x, y) = saturate<T>(best);
      }
  });
  return out;
}
}  // namespace

template <PixelType T>
Image<T> grey_erode(ImageView<const T> src, const StructuringElement& footprint,
                    std::span<const float> heights, Border border, double cval) {
  return grey_nonflat<T>("grey_erode", src, footprint, heights, border, cval, false);
}
template <PixelType T>
Image<T> grey_dilate(ImageView<const T> src, const StructuringElement& footprint,
                     std::span<const float> heights, Border border, double cval) {
  return grey_nonflat<T>("grey_dilate", src, footprint, heights, border, cval, true);
}

#define VC_MORPHOLOGY(T)                                                                       \
  template void erode<T>(ImageView<const T>, ImageView<T>, const StructuringElement&, int,     \
                         MorphBorder);                                                         \
  template void dilate<T>(ImageView<const T>, ImageView<T>, const StructuringElement&, int,    \
                          MorphBorder);                                                        \
  template void morphology<T>(ImageView<const T>, ImageView<T>, MorphOp,                       \
                              const StructuringElement&, int, MorphBorder);                    \
  template Image<T> morphology<T>(ImageView<const T>, MorphOp, const StructuringElement&, int, \
                                  MorphBorder);                                                \
  template void detail::morph_reference<T>(ImageView<const T>, ImageView<T>,                   \
                                           const StructuringElement&, bool, MorphBorder);      \
  template Image<T> grey_erode<T>(ImageView<const T>, const StructuringElement&,               \
                                  std::span<const float>, Border, double);                     \
  template Image<T> grey_dilate<T>(ImageView<const T>, const StructuringElement&,              \
                                   std::span<const float>, Border, double);
VC_MORPHOLOGY(u8)
VC_MORPHOLOGY(u16)
VC_MORPHOLOGY(s16)
VC_MORPHOLOGY(f32)

}  // namespace vc::imgproc
