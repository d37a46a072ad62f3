// Porter–Duff compositing. Each row is brought to RGBA (a view of the row when it already is),
// composited by one kernel per type and alpha mode, and packed into dst's layout. The factors
// are written Fa = pa + qa·αB, Fb = pb + qb·αA, so one branch-free kernel serves every
// operator.
#include "vc/imgproc/composite.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "checks.hpp"
#include "composite_kernels.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc {
namespace {

struct OpInfo {
  CompositeOp op;
  std::string_view name;
  detail::Factors f;
};
constexpr std::array<OpInfo, 13> kOps{{
    {CompositeOp::Clear, "clear", {0, 0, 0, 0}},
    {CompositeOp::Src, "src", {1, 0, 0, 0}},
    {CompositeOp::Dst, "dst", {0, 0, 1, 0}},
    {CompositeOp::Over, "over", {1, 0, 1, -1}},
    {CompositeOp::DstOver, "dst-over", {1, -1, 1, 0}},
    {CompositeOp::In, "in", {0, 1, 0, 0}},
    {CompositeOp::DstIn, "dst-in", {0, 0, 0, 1}},
    {CompositeOp::Out, "out", {1, -1, 0, 0}},
    {CompositeOp::DstOut, "dst-out", {0, 0, 1, -1}},
    {CompositeOp::Atop, "atop", {0, 1, 1, -1}},
    {CompositeOp::DstAtop, "dst-atop", {1, -1, 0, 1}},
    {CompositeOp::Xor, "xor", {1, -1, 1, -1}},
    {CompositeOp::Plus, "plus", {1, 0, 1, 0}},
}};

const OpInfo& info(CompositeOp op) {
  for (const OpInfo& i : kOps)
    if (i.op == op) return i;
  throw_invalid("composite", "op", "is not a compositing operator");
}

// n pixels of a `ch`-channel row as RGBA (grey → R = G = B, no alpha → opaque).
template <class T>
void to_rgba(const T* s, int ch, Index n, T* d) {
  const T full = T(full_scale<T>());
  for (Index x = 0; x < n; ++x) {
    const T* p = s + x * ch;
    T* q = d + 4 * x;
    const bool grey = ch < 3;
    q[0] = p[0];
    q[1] = grey ? p[0] : p[1];
    q[2] = grey ? p[0] : p[2];
    q[3] = ch == 2 ? p[1] : ch == 4 ? p[3] : full;
  }
}

// RGBA into a `ch`-channel row (grey takes R: dst is grey only when both inputs are).
template <class T>
void from_rgba(const T* s, Index n, T* d, int ch) {
  for (Index x = 0; x < n; ++x) {
    const T* p = s + 4 * x;
    T* q = d + x * ch;
    if (ch < 3) {
      q[0] = p[0];
      if (ch == 2) q[1] = p[3];
    } else {
      q[0] = p[0], q[1] = p[1], q[2] = p[2];
      if (ch == 4) q[3] = p[3];
    }
  }
}

bool has_alpha(int channels) {
  return channels == 2 || channels == 4;
}

}  // namespace

std::optional<CompositeOp> parse_composite_op(std::string_view name) {
  for (const OpInfo& i : kOps)
    if (i.name == name) return i.op;
  return std::nullopt;
}

std::string_view composite_op_name(CompositeOp op) {
  return info(op).name;
}

int composite_channels(int a_channels, int b_channels, CompositeOp op) {
  // Over an opaque b these operators give αR = 1 whatever A is: no alpha channel needed.
  const bool colour = a_channels >= 3 || b_channels >= 3;
  const bool keeps_opaque = op == CompositeOp::Over || op == CompositeOp::DstOver ||
                            op == CompositeOp::Atop || op == CompositeOp::Dst ||
                            op == CompositeOp::Plus;
  const bool alpha = has_alpha(b_channels) || !keeps_opaque;
  return (colour ? 3 : 1) + (alpha ? 1 : 0);
}

template <class T>
void composite(ImageView<const T> a, ImageView<const T> b, ImageView<T> dst, CompositeOp op,
               raster::Point at, AlphaMode alpha) {
  constexpr const char* kOp = "composite";
  const OpInfo& o = info(op);
  detail::check_not_empty(kOp, a, "a");
  detail::check_not_empty(kOp, b, "b");
  detail::check_channels(kOp, a, 1, 4, "a");
  detail::check_channels(kOp, b, 1, 4, "b");
  const bool colour = a.channels() >= 3 || b.channels() >= 3;
  check_arg(dst.width() == b.width() && dst.height() == b.height() && !dst.empty(), kOp, "dst",
            "must have the size of b");
  if (colour)
    detail::check_channels(kOp, dst, 3, 4, "dst");
  else
    detail::check_channels(kOp, dst, 1, 2, "dst");
  const int dch = dst.channels();
  const bool over_black = !has_alpha(dch);

  const Index W = b.width(), H = b.height();
  // The columns of b that a covers: [x0, x1), a's column x - at.x.
  const Index x0 = std::clamp<Index>(at.x, 0, W);
  const Index x1 = std::clamp<Index>(at.x + a.width(), 0, W);
  const std::vector<T> transparent(std::size_t(4 * W), T(0));
  // n RGBA pixels of a and b into d.
  const auto run = [&](const T* pa, const T* pb, T* pd, Index n) {
    if (n <= 0) return;
    if constexpr (std::is_same_v<T, u8>) {
      if (alpha == AlphaMode::Straight)
        detail::composite_straight_u8(pa, pb, pd, n, o.f, over_black);
      else
        detail::composite_premultiplied_u8(pa, pb, pd, n, o.f);
    } else if (alpha == AlphaMode::Straight) {
      detail::straight_reference<T>(pa, pb, pd, n, o.f, over_black);
    } else if constexpr (std::is_same_v<T, f32>) {
      detail::premultiplied_float(pa, pb, pd, n, o.f);
    } else {
      detail::premultiplied_reference<T>(pa, pb, pd, n, o.f);
    }
  };

  // A covering b exactly, all three RGBA and without row padding: one run per chunk of rows.
  const bool flat = a.channels() == 4 && b.channels() == 4 && dch == 4 && at.x == 0 &&
                    a.width() == W && a.is_contiguous() && b.is_contiguous() && dst.is_contiguous();
  parallel_rows(H, W, [&](Index y0, Index y1) {
    if (flat && y0 >= at.y && y1 <= at.y + a.height()) {
      run(a.row(y0 - at.y), b.row(y0), dst.row(y0), (y1 - y0) * W);
      return;
    }
    std::vector<T> ra, rb, rd;
    if (a.channels() != 4) ra.resize(std::size_t(4 * (x1 - x0)));
    if (b.channels() != 4) rb.resize(std::size_t(4 * W));
    if (dch != 4) rd.resize(std::size_t(4 * W));
    for (Index y = y0; y < y1; ++y) {
      const T* pb = b.row(y);
      if (!rb.empty()) {
        to_rgba(pb, b.channels(), W, rb.data());
        pb = rb.data();
      }
      T* pd = rd.empty() ? dst.row(y) : rd.data();
      // Where a does not cover b it is transparent.
      const Index ay = y - at.y;
      if (ay >= 0 && ay < a.height() && x1 > x0) {
        const T* pa = a.row(ay) + (x0 - at.x) * a.channels();
        if (!ra.empty()) {
          to_rgba(pa, a.channels(), x1 - x0, ra.data());
          pa = ra.data();
        }
        run(transparent.data(), pb, pd, x0);
        run(pa, pb + 4 * x0, pd + 4 * x0, x1 - x0);
        run(transparent.data(), pb + 4 * x1, pd + 4 * x1, W - x1);
      } else {
        run(transparent.data(), pb, pd, W);
      }
      if (!rd.empty()) from_rgba(rd.data(), W, dst.row(y), dch);
    }
  });
}

template <class T>
Image<T> composite(ImageView<const T> a, ImageView<const T> b, CompositeOp op, raster::Point at,
                   AlphaMode alpha) {
  detail::check_not_empty("composite", a, "a");
  detail::check_not_empty("composite", b, "b");
  Image<T> out(b.width(), b.height(), composite_channels(a.channels(), b.channels(), op));
  composite<T>(a, b, out.view(), op, at, alpha);
  return out;
}

template <class T>
void premultiply(ImageView<const T> src, ImageView<T> dst) {
  detail::check_not_empty("premultiply", src);
  check_arg(has_alpha(src.channels()), "premultiply", "src",
            "needs an alpha channel (2 or 4 channels)");
  detail::check_dst("premultiply", src, dst, src.channels());
  const int ch = src.channels();
  parallel_rows(src.height(), src.width(), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const T* s = src.row(y);
      T* d = dst.row(y);
      for (Index x = 0; x < src.width(); ++x) {
        const T al = s[x * ch + ch - 1];
        for (int c = 0; c < ch - 1; ++c) {
          if constexpr (std::is_same_v<T, f32>)
            d[x * ch + c] = s[x * ch + c] * al;
          else
            d[x * ch + c] = T(detail::mul_round<T>(s[x * ch + c], al));
        }
        d[x * ch + ch - 1] = al;
      }
    }
  });
}

template <class T>
void unpremultiply(ImageView<const T> src, ImageView<T> dst) {
  detail::check_not_empty("unpremultiply", src);
  check_arg(has_alpha(src.channels()), "unpremultiply", "src",
            "needs an alpha channel (2 or 4 channels)");
  detail::check_dst("unpremultiply", src, dst, src.channels());
  const int ch = src.channels();
  constexpr double M = full_scale<T>();
  parallel_rows(src.height(), src.width(), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const T* s = src.row(y);
      T* d = dst.row(y);
      for (Index x = 0; x < src.width(); ++x) {
        const T al = s[x * ch + ch - 1];
        for (int c = 0; c < ch - 1; ++c) {
          if constexpr (std::is_same_v<T, f32>) {
            d[x * ch + c] = al > 0 ? std::min(1.f, s[x * ch + c] / al) : 0.f;
          } else {
            // c·M / α rounded to nearest, in integers (exact), saturated.
            const std::uint64_t num = std::uint64_t(s[x * ch + c]) * std::uint64_t(M);
            const std::uint64_t q = al ? (2 * num + al) / (2 * std::uint64_t(al)) : 0;
            d[x * ch + c] = T(std::min<std::uint64_t>(q, std::uint64_t(M)));
          }
        }
        d[x * ch + ch - 1] = al;
      }
    }
  });
}

#define VC_INSTANTIATE_COMPOSITE(T)                                                             \
  template void composite<T>(ImageView<const T>, ImageView<const T>, ImageView<T>, CompositeOp, \
                             raster::Point, AlphaMode);                                         \
  template Image<T> composite<T>(ImageView<const T>, ImageView<const T>, CompositeOp,           \
                                 raster::Point, AlphaMode);                                     \
  template void premultiply<T>(ImageView<const T>, ImageView<T>);                               \
  template void unpremultiply<T>(ImageView<const T>, ImageView<T>);
VC_INSTANTIATE_COMPOSITE(u8)
VC_INSTANTIATE_COMPOSITE(u16)
VC_INSTANTIATE_COMPOSITE(f32)

}  // namespace vc::imgproc
