// CLAHE (Zuiderveld 1994) with cv::CLAHE's tiling, clipping and interpolation (clahe.hpp).
#include "vc/imgproc/clahe.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "checks.hpp"
#include "clahe_kernels.hpp"
#include "vc/core/border.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc {
namespace {

constexpr int kBins = 256;

// saturate<u8>(v) for the blend's v in [0, 255] without a libm call (std::nearbyint is one
// on baseline x86-64): adding and subtracting 1.5·2^23 rounds to an integer, ties to even,
// in the default rounding mode, exactly as nearbyint does.
inline u8 round_u8(float v) {
  v = std::min(std::max(v, 0.f), 255.f);
  return u8((v + 0x1.8p23f) - 0x1.8p23f);
}

// One channel: src and dst are single-channel views (channel c of the image).
void clahe_channel(ImageView<const u8> src, int c, ImageView<u8> dst, const ClaheOptions& o,
                   bool simd) {
  const Index w = src.width(), h = src.height();
  const int tx = o.tiles_x, ty = o.tiles_y;
  // When either side is not a multiple of its tile count, cv::CLAHE pads (reflect-101)
  // both sides by tiles - size % tiles — a whole extra tile column on a side that was
  // already a multiple. The tile size follows from the padded size.
  const bool padded = w % tx != 0 || h % ty != 0;
  const Index tw = padded ? (w + tx - w % tx) / tx : w / tx;
  const Index th = padded ? (h + ty - h % ty) / ty : h / ty;
  auto pixel = [&](Index x, Index y) -> int {
    if (padded) {
      x = border_index(x, w, Border::Reflect101);
      y = border_index(y, h, Border::Reflect101);
    }
    return src.at(x, y, c);
  };
  const int ch = src.channels();
  const Index tile_pixels = tw * th;
  const int clip = std::max(int(o.clip_limit * double(tile_pixels) / kBins), 1);
  const float lut_scale = float(kBins - 1) / float(tile_pixels);
  std::vector<u8> luts(std::size_t(tx) * ty * kBins);
  parallel_for(0, Index(tx) * ty, 1, [&](Index t0, Index t1) {
    for (Index t = t0; t < t1; ++t) {
      const Index bx = t % tx, by = t / tx;
      // Two interleaved sub-histograms (even and odd x) so that runs of equal values do
      // not serialise on one counter; columns past the right edge come from the padding.
      int hist[kBins] = {}, hist2[kBins] = {};
      const Index x0 = bx * tw, x1 = (bx + 1) * tw, xin = std::min(x1, w);
      for (Index y = by * th; y < (by + 1) * th; ++y) {
        if (y >= h) {
          for (Index x = x0; x < x1; ++x) ++hist[pixel(x, y)];
          continue;
        }
        const u8* row = src.row(y) + c;
        Index x = x0;
        for (; x + 2 <= xin; x += 2) ++hist[row[x * ch]], ++hist2[row[(x + 1) * ch]];
        for (; x < xin; ++x) ++hist[row[x * ch]];
        for (; x < x1; ++x) ++hist[pixel(x, y)];
      }
      for (int i = 0; i < kBins; ++i) hist[i] += hist2[i];
      int clipped = 0;
      for (int& v : hist)
        if (v > clip) clipped += v - clip, v = clip;
      const int batch = clipped / kBins;
      int residual = clipped - batch * kBins;
      for (int& v : hist) v += batch;
      if (residual > 0) {
        const int step = std::max(kBins / residual, 1);
        for (int i = 0; i < kBins && residual > 0; i += step, --residual) ++hist[i];
      }
      u8* lut = luts.data() + std::size_t(t) * kBins;
      int sum = 0;
      for (int i = 0; i < kBins; ++i) {
        sum += hist[i];
        lut[i] = saturate<u8>(float(sum) * lut_scale);
      }
    }
  });
  // Bilinear blend of the four nearest tiles' tables, in float as cv::CLAHE.
  const float inv_tw = 1.0f / float(tw), inv_th = 1.0f / float(th);
  std::vector<int> x1s(static_cast<std::size_t>(w)), x2s(static_cast<std::size_t>(w));
  std::vector<float> xas(static_cast<std::size_t>(w));
  for (Index x = 0; x < w; ++x) {
    const float txf = float(x) * inv_tw - 0.5f;
    int t1 = int(std::floor(txf));
    xas[std::size_t(x)] = txf - float(t1);
    x1s[std::size_t(x)] = std::max(t1, 0);
    x2s[std::size_t(x)] = std::min(t1 + 1, tx - 1);
  }
  if (simd) {
    // The SIMD blend (clahe_hwy.cpp) takes both columns' values from one table entry: the
    // tables as pairs (left, right) per pair index p = t1 + 1 in 0..tx. It reads and writes
    // one-channel rows: channel c of a multi-channel row is copied out and back.
    std::vector<uint32_t> pairs(std::size_t(ty) * (tx + 1) * kBins);
    for (int r = 0; r < ty; ++r)
      for (int q = 0; q <= tx; ++q) {
        const u8* left =
            luts.data() + (std::size_t(r) * tx + std::size_t(std::max(q - 1, 0))) * kBins;
        const u8* right =
            luts.data() + (std::size_t(r) * tx + std::size_t(std::min(q, tx - 1))) * kBins;
        uint32_t* out = pairs.data() + (std::size_t(r) * (tx + 1) + std::size_t(q)) * kBins;
        for (int v = 0; v < kBins; ++v) out[v] = uint32_t(left[v]) | uint32_t(right[v]) << 16;
      }
    std::vector<int32_t> pidx(static_cast<std::size_t>(w));
    for (Index x = 0; x < w; ++x) {
      const int t1 = int(std::floor(float(x) * inv_tw - 0.5f));
      pidx[std::size_t(x)] = (t1 + 1) * kBins;
    }
    parallel_rows(h, w, [&](Index y0, Index y1) {
      std::vector<u8> in(ch > 1 ? std::size_t(w) : 0), out(in.size());
      for (Index y = y0; y < y1; ++y) {
        const float tyf = float(y) * inv_th - 0.5f;
        int r1 = int(std::floor(tyf));
        const float ya = tyf - float(r1);
        const int r2 = std::min(r1 + 1, ty - 1);
        r1 = std::max(r1, 0);
        const u8* s = src.row(y);
        u8* d = dst.row(y);
        if (ch > 1) {
          for (Index x = 0; x < w; ++x) in[std::size_t(x)] = s[x * ch + c];
          s = in.data();
          d = out.data();
        }
        detail::clahe_blend_u8_row(s, pairs.data() + std::size_t(r1) * (tx + 1) * kBins,
                                   pairs.data() + std::size_t(r2) * (tx + 1) * kBins, pidx.data(),
                                   xas.data(), ya, w, d);
        if (ch > 1) {
          u8* row = dst.row(y);
          for (Index x = 0; x < w; ++x) row[x * ch + c] = out[std::size_t(x)];
        }
      }
    });
    return;
  }
  parallel_rows(h, w, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const float tyf = float(y) * inv_th - 0.5f;
      int r1 = int(std::floor(tyf));
      const float ya = tyf - float(r1), ya1 = 1.0f - ya;
      const int r2 = std::min(r1 + 1, ty - 1);
      r1 = std::max(r1, 0);
      const u8* l1 = luts.data() + std::size_t(r1) * tx * kBins;
      const u8* l2 = luts.data() + std::size_t(r2) * tx * kBins;
      const u8* s = src.row(y);
      u8* d = dst.row(y);
      for (Index x = 0; x < w; ++x) {
        const int v = s[x * ch + c];
        const std::size_t i1 = std::size_t(x1s[std::size_t(x)]) * kBins + v;
        const std::size_t i2 = std::size_t(x2s[std::size_t(x)]) * kBins + v;
        const float xa = xas[std::size_t(x)], xa1 = 1.0f - xa;
        const float res = (float(l1[i1]) * xa1 + float(l1[i2]) * xa) * ya1 +
                          (float(l2[i1]) * xa1 + float(l2[i2]) * xa) * ya;
        d[x * ch + c] = round_u8(res);
      }
    }
  });
}

void clahe_as(ImageView<const u8> src, ImageView<u8> dst, const ClaheOptions& o, bool simd) {
  detail::check_not_empty("clahe", src);
  detail::check_channels("clahe", src, 1, 4);
  check_same_shape("clahe", src, dst);
  detail::check_finite("clahe", "clip_limit", o.clip_limit);
  check_arg(o.clip_limit > 0, "clahe", "clip_limit", "must be > 0");
  check_arg(o.tiles_x >= 1 && o.tiles_y >= 1 && o.tiles_x <= 256 && o.tiles_y <= 256, "clahe",
            "tiles", "must be in 1..256");
  check_arg(o.tiles_x <= src.width() && o.tiles_y <= src.height(), "clahe", "tiles",
            "must not exceed the image size");
  check_arg(src.data() != dst.data(), "clahe", "dst", "must not be the source (not in place)");
  for (int c = 0; c < src.channels(); ++c) clahe_channel(src, c, dst, o, simd);
}

}  // namespace

void clahe(ImageView<const u8> src, ImageView<u8> dst, const ClaheOptions& o) {
  clahe_as(src, dst, o, true);
}

void detail::clahe_reference(ImageView<const u8> src, ImageView<u8> dst, const ClaheOptions& o) {
  clahe_as(src, dst, o, false);
}

Image<u8> clahe(ImageView<const u8> src, const ClaheOptions& o) {
  Image<u8> out(src.width(), src.height(), src.channels());
  clahe(src, out.view(), o);
  return out;
}

}  // namespace vc::imgproc
