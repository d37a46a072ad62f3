// Canny: Sobel -> integer magnitude -> fixed-point NMS -> hysteresis, as OpenCV 4.
#include "vc/imgproc/canny.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <type_traits>
#include <utility>
#include <vector>

#include "canny_kernels.hpp"
#include "integer_filter.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/gradient.hpp"
#include "vc/imgproc/kernel.hpp"

namespace vc::imgproc {

namespace {

// Edge map states: as OpenCV, 0 = candidate (weak), 1 = not an edge, 2 = edge.
constexpr u8 kWeak = 0, kNone = 1, kEdge = 2;
using Mag = std::int64_t;

// Hysteresis: marks every weak pixel 8-connected to a seed (an edge pixel) as an edge, within
// map rows [lo, hi); a neighbour outside those rows is not read but put in `outside` (another
// band owns it: the caller grows from it later), or, with outside == nullptr, the rows are
// the whole map. map has a one-pixel frame of kNone, mw elements a row. The grown set does not
// depend on the seeds' order. seeds is used as the work stack.
void grow_edges(u8* map, Index mw, std::vector<Index> seeds, Index lo = 0, Index hi = 0,
                std::vector<Index>* outside = nullptr) {
  const Index nb[8] = {-mw - 1, -mw, -mw + 1, -1, 1, mw - 1, mw, mw + 1};
  // The band's element range; lo and hi are not used without `outside`.
  const Index first = outside ? lo * mw : 0, end = outside ? hi * mw : 0;
  while (!seeds.empty()) {
    const Index i = seeds.back();
    seeds.pop_back();
    for (Index d : nb) {
      const Index j = i + d;
      if (outside && (j < first || j >= end)) {
        outside->push_back(j);
      } else if (map[j] == kWeak) {
        map[j] = kEdge;
        seeds.push_back(j);
      }
    }
  }
}

struct Thresholds {
  int low, high;
};

// aperture: 7 divides the thresholds by 16, as the derivatives (canny_deriv_options); 0 for
// precomputed derivatives, taken as they are.
Thresholds thresholds(double low, double high, bool l2, int aperture, const char* op) {
  check_arg(std::isfinite(low) && std::isfinite(high), op, "low, high", "must be finite");
  if (aperture == 7) low /= 16, high /= 16;
  if (low > high) std::swap(low, high);
  if (l2) {
    low = std::min(32767.0, low);
    high = std::min(32767.0, high);
    if (low > 0) low *= low;
    if (high > 0) high *= high;
  }
  // Clamp into int range before the floor (a huge threshold just means "nothing passes").
  low = std::clamp(low, -2147483648.0, 2147483647.0);
  high = std::clamp(high, -2147483648.0, 2147483647.0);
  return {int(std::floor(low)), int(std::floor(high))};
}

// dx, dy: width × height × channels s16. Returns the final 255/0 image.
Image<u8> canny_from_derivatives_reference(ImageView<const s16> dx, ImageView<const s16> dy,
                                           Thresholds t, bool l2) {
  const Index w = dx.width(), h = dx.height();
  const int ch = dx.channels();
  // Magnitude (and the derivatives of the chosen channel) with a one-pixel zero frame.
  const Index mw = w + 2;
  std::vector<Mag> mag(static_cast<std::size_t>(mw * (h + 2)), 0);
  std::vector<s16> gx(static_cast<std::size_t>(w * h)), gy(static_cast<std::size_t>(w * h));
  parallel_rows(h, w, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const s16* a = dx.row(y);
      const s16* b = dy.row(y);
      Mag* m = mag.data() + (y + 1) * mw + 1;
      for (Index x = 0; x < w; ++x) {
        Mag best = -1;
        for (int c = 0; c < ch; ++c) {
          const int u = a[x * ch + c], v = b[x * ch + c];
          // In 64 bits: dx² + dy² exceeds INT_MAX for derivatives near the s16 limits (canny(dx,
          // dy)).
          const Mag mm = l2 ? Mag(u) * u + Mag(v) * v : Mag(std::abs(u) + std::abs(v));
          if (mm > best) {
            best = mm;
            gx[std::size_t(y * w + x)] = s16(u);
            gy[std::size_t(y * w + x)] = s16(v);
          }
        }
        m[x] = best;
      }
    }
  });
  // Non-maximum suppression in OpenCV's fixed point: tan(22.5°) in Q15.
  constexpr int kTg22 = int(0.4142135623730950488016887242097 * (1 << 15) + 0.5);
  std::vector<u8> map(static_cast<std::size_t>(mw * (h + 2)), kNone);
  parallel_rows(h, w, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const Mag* mp = mag.data() + y * mw + 1;        // row above
      const Mag* ma = mag.data() + (y + 1) * mw + 1;  // this row
      const Mag* mn = mag.data() + (y + 2) * mw + 1;  // row below
      u8* out = map.data() + (y + 1) * mw + 1;
      for (Index x = 0; x < w; ++x) {
        const Mag m = ma[x];
        out[x] = kNone;
        if (m <= t.low) continue;
        const int xs = gx[std::size_t(y * w + x)], ys = gy[std::size_t(y * w + x)];
        const Mag ax = std::abs(xs), ay = Mag(std::abs(ys)) << 15;
        const Mag tg22x = ax * kTg22;
        bool keep;
        if (ay < tg22x) {
          keep = m > ma[x - 1] && m >= ma[x + 1];  // horizontal gradient: compare left/right
        } else {
          // tan(67.5°)·|dx| = tg22x + 2|dx| (Q15). In 64 bits: OpenCV's int overflows here for
          // |dx| > 27146 (derivatives given to canny(dx, dy), e.g. unscaled aperture 7) — see docs.
          const Mag tg67x = tg22x + (ax << 16);
          if (ay > tg67x) {
            keep = m > mp[x] && m >= mn[x];  // vertical gradient: up/down
          } else {
            const Index s = (xs ^ ys) < 0 ? -1 : 1;  // diagonal
            keep = m > mp[x - s] && m > mn[x + s];
          }
        }
        if (keep) out[x] = m > t.high ? kEdge : kWeak;
      }
    }
  });
  // Hysteresis: grow edges from every strong pixel into 8-connected weak ones.
  std::vector<Index> strong;
  for (Index i = 0; i < Index(map.size()); ++i)
    if (map[std::size_t(i)] == kEdge) strong.push_back(i);
  grow_edges(map.data(), mw, std::move(strong));
  Image<u8> edges(w, h, 1);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x)
      edges.at(x, y) = map[std::size_t((y + 1) * mw + x + 1)] == kEdge ? 255 : 0;
  return edges;
}

// Non-maximum suppression of one pixel: OpenCV's fixed-point sector test (tan 22.5° in Q15).
// mp, ma, mn: magnitude rows above, at and below (index x valid from -1 to w).
constexpr int kTg22 = int(0.4142135623730950488016887242097 * (1 << 15) + 0.5);
template <class M>
inline bool nms_keep(const M* mp, const M* ma, const M* mn, Index x, int xs, int ys) {
  const M m = ma[x];
  const Mag ax = std::abs(xs), ay = Mag(std::abs(ys)) << 15;
  const Mag tg22x = ax * kTg22;
  if (ay < tg22x) return m > ma[x - 1] && m >= ma[x + 1];
  const Mag tg67x = tg22x + (ax << 16);  // 64 bits: see the reference
  if (ay > tg67x) return m > mp[x] && m >= mn[x];
  const Index s = (xs ^ ys) < 0 ? -1 : 1;
  return m > mp[x - s] && m > mn[x + s];
}

// One channel, in fixed row bands: each band computes the magnitudes of its rows and the
// rows either side into a ring of three (zero outside the image), suppresses non-maxima into
// the shared map, and grows edges from its strong pixels through its own rows; growth that
// reaches another band's rows is deferred, and one pass over the whole map then grows from
// the deferred pixels. The grown set is the closure of the strong pixels whatever the order,
// so any thread count gives the same map.
// Rows: a factory of per-band row sources; rows(y) returns (dx row, dy row) of image row y,
// called for y = y0 - 1, y0, y0 + 1, … in order, the last three results staying valid.
template <class M, class MakeRows>
Image<u8> canny_grey_banded(Index w, Index h, const MakeRows& make_rows, Thresholds t, bool l2,
                            bool simd) {
  const Index mw = w + 2;
  // Not zeroed: the bands write every element of their rows (the frame columns too), and the
  // frame rows are filled here (first-touch page faults then happen in the bands, in parallel).
  const std::unique_ptr<u8[]> map_owner(new u8[std::size_t(mw * (h + 2))]);
  u8* const map = map_owner.get();
  std::fill(map, map + mw, kNone);
  std::fill(map + (h + 1) * mw, map + (h + 2) * mw, kNone);
  std::mutex deferred_mutex;
  std::vector<Index> deferred;  // pixels other bands' growth reached
  const Index grain = std::max<Index>(8, (Index(1) << 15) / w);
  parallel_for(0, h, grain, [&](Index y0, Index y1) {
    std::vector<M> ring(static_cast<std::size_t>(3 * mw), 0);
    auto slot = [&](Index y) { return ring.data() + ((y + 3) % 3) * mw + 1; };
    auto rows = make_rows();
    const s16* drow[3][2] = {};  // the derivative rows of y - 1, y, y + 1 (by y mod 3)
    auto mag_row = [&](Index y) {
      M* m = slot(y);
      if (y < 0 || y >= h) {
        std::fill(m, m + w, M(0));
        return;
      }
      const auto [a, b] = rows(y);
      drow[(y + 3) % 3][0] = a;
      drow[(y + 3) % 3][1] = b;
      if constexpr (std::is_same_v<M, std::int32_t>) {
        if (simd) {
          detail::canny_magnitude_row_simd(a, b, m, w, l2);
          return;
        }
      }
      if (l2)
        for (Index x = 0; x < w; ++x) m[x] = M(a[x]) * a[x] + M(b[x]) * b[x];
      else
        for (Index x = 0; x < w; ++x) m[x] = M(std::abs(int(a[x])) + std::abs(int(b[x])));
    };
    std::vector<Index> strong;
    mag_row(y0 - 1);
    mag_row(y0);
    for (Index y = y0; y < y1; ++y) {
      mag_row(y + 1);
      const M* mp = slot(y - 1);
      const M* ma = slot(y);
      const M* mn = slot(y + 1);
      const s16* a = drow[(y + 3) % 3][0];
      const s16* b = drow[(y + 3) % 3][1];
      u8* out = map + (y + 1) * mw;
      out[0] = out[w + 1] = kNone;
      ++out;
      if constexpr (std::is_same_v<M, std::int32_t>) {
        if (simd) {
          detail::canny_nms_row_simd(mp, ma, mn, a, b, out, w, t.low, t.high);
          for (Index x = detail::find_byte_simd(out, 0, w, kEdge); x < w;
               x = detail::find_byte_simd(out, x + 1, w, kEdge))
            strong.push_back((y + 1) * mw + x + 1);
          continue;
        }
      }
      for (Index x = 0; x < w; ++x) {
        out[x] = kNone;
        if (ma[x] <= t.low || !nms_keep(mp, ma, mn, x, a[x], b[x])) continue;
        if (ma[x] > t.high) {
          out[x] = kEdge;
          strong.push_back((y + 1) * mw + x + 1);
        } else {
          out[x] = kWeak;
        }
      }
    }
    std::vector<Index> outside;
    grow_edges(map, mw, std::move(strong), y0 + 1, y1 + 1, &outside);
    const std::lock_guard<std::mutex> lock(deferred_mutex);
    deferred.insert(deferred.end(), outside.begin(), outside.end());
  });
  // Weak pixels reached from another band: edges now, and growth goes on from them.
  std::vector<Index> seeds;
  for (Index i : deferred)
    if (map[i] == kWeak) {
      map[i] = kEdge;
      seeds.push_back(i);
    }
  grow_edges(map, mw, std::move(seeds));
  Image<u8> edges(w, h, 1);
  parallel_rows(h, w, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y)
      detail::edges_from_states_simd(map + (y + 1) * mw + 1, edges.row(y), w);
  });
  return edges;
}

// 32-bit magnitudes when they cannot overflow (L1 always; L2 when 2 · max_abs² < 2^31, with
// max_abs bounding |dx| and |dy|), else 64-bit. Multi-channel input: the reference.
Image<u8> canny_from_derivatives(ImageView<const s16> dx, ImageView<const s16> dy, Thresholds t,
                                 bool l2, int max_abs) {
  if (dx.channels() != 1) return canny_from_derivatives_reference(dx, dy, t, l2);
  auto make_rows = [&] {
    return [&](Index y) { return std::pair<const s16*, const s16*>(dx.row(y), dy.row(y)); };
  };
  const Index w = dx.width(), h = dx.height();
  // SIMD rows when even the sector test fits int32 (|d| ≤ 16383: apertures 3 and 5 of u8).
  const bool simd = max_abs <= 16383;
  if (!l2 || 2.0 * double(max_abs) * double(max_abs) < 2147483647.0)
    return canny_grey_banded<std::int32_t>(w, h, make_rows, t, l2, simd);
  return canny_grey_banded<Mag>(w, h, make_rows, t, l2, false);
}

// u8, one channel, aperture 3 or 5: the Sobel rows too are computed inside the bands (exact
// 16-bit integer kernels, Replicate border, as sobel() computes them), so no full-size
// derivative images are written and read back.
Image<u8> canny_u8_fused(ImageView<const u8> src, Thresholds t, bool l2, int aperture) {
  const Index w = src.width(), h = src.height(), r = aperture / 2, k = aperture;
  const SeparableKernel sx = derivative_kernels(1, 0, aperture);
  const SeparableKernel sy = derivative_kernels(0, 1, aperture);
  auto taps_of = [&](const Kernel& kern) {
    std::vector<detail::IntTap> taps;
    for (Index j = 0; j < k; ++j)
      for (Index i = 0; i < k; ++i)
        if (kern.at(i, j) != 0) taps.push_back({int(j), int(i), int(kern.at(i, j))});
    return taps;
  };
  const std::vector<detail::IntTap> tx = taps_of(outer_kernel(sx.x, sx.y));
  const std::vector<detail::IntTap> ty = taps_of(outer_kernel(sy.x, sy.y));
  const Index pad_len = w + 2 * r;
  auto make_rows = [&] {
    struct Rows {
      ImageView<const u8> src;
      Index w, h, r, k, pad_len;
      const std::vector<detail::IntTap>*tx, *ty;
      std::vector<u8> padded;  // k padded source rows, by row mod k
      std::vector<s16> deriv;  // 3 × (dx, dy) rows, by row mod 3
      Index next_src = std::numeric_limits<Index>::min();
      std::pair<const s16*, const s16*> operator()(Index y) {
        s16* dx = deriv.data() + ((y + 3) % 3) * 2 * w;
        s16* dy = dx + w;
        if (next_src < y - r) next_src = y - r;
        for (; next_src <= y + r; ++next_src) {
          u8* p = padded.data() + ((next_src + k * (1 + r / k + 1)) % k) * pad_len;
          const u8* s = src.row(std::clamp<Index>(next_src, 0, h - 1));  // Replicate
          std::copy(s, s + w, p + r);
          for (Index x = 0; x < r; ++x) {
            p[x] = s[std::clamp<Index>(x - r, 0, w - 1)];
            p[r + w + x] = s[std::clamp<Index>(w + x, 0, w - 1)];
          }
        }
        const u8* rows[7];
        for (Index j = 0; j < k; ++j)
          rows[j] = padded.data() + ((y - r + j + k * (1 + r / k + 1)) % k) * pad_len;
        detail::int_filter_row_simd(rows, dx, w, tx->data(), int(tx->size()));
        detail::int_filter_row_simd(rows, dy, w, ty->data(), int(ty->size()));
        return {dx, dy};
      }
    };
    return Rows{src,
                w,
                h,
                r,
                k,
                pad_len,
                &tx,
                &ty,
                std::vector<u8>(static_cast<std::size_t>(k * pad_len)),
                std::vector<s16>(static_cast<std::size_t>(6 * w))};
  };
  return canny_grey_banded<std::int32_t>(w, h, make_rows, t, l2, true);
}

}  // namespace

// The derivative options of canny(src): Replicate border; aperture 7 scaled by 1/16 and
// rounded to s16 (half to even), as OpenCV 4's Canny does, with its thresholds divided by 16
// — its gain of 1280 per grey level would otherwise saturate s16 (|Sobel| ≤ 326400).
DerivOptions canny_deriv_options(int aperture) {
  DerivOptions d;
  d.border = Border::Replicate;
  if (aperture == 7) d.scale = 1.0 / 16;
  return d;
}

Image<u8> canny(ImageView<const u8> src, double low, double high, const CannyOptions& o) {
  const char* op = "canny";
  check_arg(o.aperture == 3 || o.aperture == 5 || o.aperture == 7, op, "aperture",
            "must be 3, 5 or 7");
  const Thresholds t = thresholds(low, high, o.l2, o.aperture, op);
  check_arg(!src.empty(), op, "src", "must not be empty");
  if (src.channels() == 1 && o.aperture <= 5) return canny_u8_fused(src, t, o.l2, o.aperture);
  const DerivOptions d = canny_deriv_options(o.aperture);
  Image<s16> dx = sobel<s16, u8>(src, 1, 0, o.aperture, d);
  Image<s16> dy = sobel<s16, u8>(src, 0, 1, o.aperture, d);
  // |Sobel| of u8 is at most 255 · Σ|w|: 1020 (aperture 3), 12240 (5), 326400 / 16 = 20400 (7).
  const int max_abs = o.aperture == 3 ? 1020 : o.aperture == 5 ? 12240 : 20400;
  return canny_from_derivatives(dx.view(), dy.view(), t, o.l2, max_abs);
}

Image<u8> canny_reference(ImageView<const u8> src, double low, double high, const CannyOptions& o) {
  const char* op = "canny";
  check_arg(o.aperture == 3 || o.aperture == 5 || o.aperture == 7, op, "aperture",
            "must be 3, 5 or 7");
  const Thresholds t = thresholds(low, high, o.l2, o.aperture, op);
  check_arg(!src.empty(), op, "src", "must not be empty");
  const DerivOptions d = canny_deriv_options(o.aperture);
  Image<s16> dx = sobel<s16, u8>(src, 1, 0, o.aperture, d);
  Image<s16> dy = sobel<s16, u8>(src, 0, 1, o.aperture, d);
  return canny_from_derivatives_reference(dx.view(), dy.view(), t, o.l2);
}

Image<u8> canny(ImageView<const s16> dx, ImageView<const s16> dy, double low, double high,
                bool l2) {
  const char* op = "canny";
  check_same_shape(op, dx, dy);
  check_arg(!dx.empty(), op, "dx", "must not be empty");
  return canny_from_derivatives(dx, dy, thresholds(low, high, l2, 0, op), l2, 32768);
}

}  // namespace vc::imgproc
