// match_template: Σ T·I (direct SIMD or FFT) per channel plane, then OpenCV's normalisations
// with window sums from integral images (double).
#include "vc/imgproc/template_match.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>

#include "fft_filter.hpp"
#include "template_match_kernels.hpp"
#include "vc/core/convert.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/integral.hpp"

namespace vc::imgproc {

namespace {

// One channel of an image as a contiguous plane.
template <PixelType T>
std::vector<T> plane(ImageView<const T> v, int c) {
  std::vector<T> p(static_cast<std::size_t>(v.width() * v.height()));
  for (Index y = 0; y < v.height(); ++y)
    for (Index x = 0; x < v.width(); ++x) p[std::size_t(y * v.width() + x)] = v.at(x, y, c);
  return p;
}

// acc(x, y) += Σ_j Σ_i t(i, j) · img(x + i, y + j)  (or Σ |t - img| when sad).
template <PixelType T>
void accumulate_direct(const std::vector<T>& img, Index w, const std::vector<T>& t, Index tw,
                       Index th, Index ow, Index oh, bool sad, std::vector<double>& acc) {
  using A = std::conditional_t<std::is_same_v<T, u8>, std::int32_t, f32>;
  if constexpr (std::is_same_v<T, u8>) {
    if (!sad) {
      // Pixel pairs (I(x), I(x + 1)) as 16-bit lanes, so that one multiply-add instruction
      // takes two template columns: an image 4× the size of the plane, built once.
      const Index h = Index(img.size()) / w, np = (tw + 1) / 2;
      std::vector<std::int16_t> pairs(static_cast<std::size_t>(2 * w * h));
      parallel_rows(h, w, [&](Index y0, Index y1) {
        for (Index y = y0; y < y1; ++y) {
          const u8* r = img.data() + y * w;
          std::int16_t* p = pairs.data() + 2 * y * w;
          for (Index x = 0; x < w; ++x) {
            p[2 * x] = r[x];
            p[2 * x + 1] = x + 1 < w ? r[x + 1] : 0;
          }
        }
      });
      std::vector<std::int32_t> tpairs(static_cast<std::size_t>(np * th));
      for (Index j = 0; j < th; ++j)
        for (Index q = 0; q < np; ++q) {
          const std::uint32_t lo = t[std::size_t(j * tw + 2 * q)];
          const std::uint32_t hi = 2 * q + 1 < tw ? t[std::size_t(j * tw + 2 * q + 1)] : 0;
          tpairs[std::size_t(j * np + q)] = std::int32_t(lo | (hi << 16));
        }
      parallel_rows(oh, ow * tw * th / 16 + 1, [&](Index y0, Index y1) {
        std::vector<std::int32_t> row(static_cast<std::size_t>(ow));
        std::vector<const std::int16_t*> rows(static_cast<std::size_t>(th));
        for (Index y = y0; y < y1; ++y) {
          for (Index j = 0; j < th; ++j) rows[std::size_t(j)] = pairs.data() + 2 * (y + j) * w;
          detail::ccorr_pairs_simd(rows.data(), tpairs.data(), np, th, ow, row.data());
          double* a = acc.data() + y * ow;
          for (Index x = 0; x < ow; ++x) a[x] += double(row[std::size_t(x)]);
        }
      });
      return;
    }
  }
  parallel_rows(oh, ow * tw * th / 8 + 1, [&](Index y0, Index y1) {
    std::vector<A> row(static_cast<std::size_t>(ow));
    std::vector<const T*> rows(static_cast<std::size_t>(th));
    for (Index y = y0; y < y1; ++y) {
      for (Index j = 0; j < th; ++j) rows[std::size_t(j)] = img.data() + (y + j) * w;
      if (sad)
        detail::sad_rows_simd(rows.data(), t.data(), tw, th, ow, row.data());
      else
        detail::ccorr_rows_simd(rows.data(), t.data(), tw, th, ow, row.data());
      double* a = acc.data() + y * ow;
      for (Index x = 0; x < ow; ++x) a[x] += double(row[std::size_t(x)]);
    }
  });
}

template <PixelType T>
void accumulate_fft(const std::vector<T>& img, Index w, const std::vector<T>& t, Index tw, Index th,
                    Index ow, Index oh, std::vector<double>& acc) {
  std::vector<float> weights(t.begin(), t.end());
  const detail::FftCorrelator fc(weights.data(), tw, th, 0, 0, ow, oh);
  fc.run(
      ow, oh, 1,
      [&](int, Index x, Index y) -> double { return double(img[std::size_t(y * w + x)]); },
      [&](int, Index x, Index y, double v) { acc[std::size_t(y * ow + x)] += v; });
}

// OpenCV's rule for a normalised score num / t when t (the denominator) is tiny or num
// overshoots it through rounding.
double normalise_score(double num, double t, MatchMethod m) {
  if (std::abs(num) < t) return num / t;
  if (std::abs(num) < t * 1.125) return num > 0 ? 1 : -1;
  return m != MatchMethod::SqDiffNormed ? 0 : 1;
}

// The per-position score from Σ T·I (num) and the window's per-channel sums Σ I and Σ I²
// (exact integers for u8, however they were computed), as OpenCV's formulas.
struct ScoreParams {
  MatchMethod m;
  bool coeff, normed;
  int ch;
  double n, tsum2, tnorm;
  double tmean[4];
};

double score(const ScoreParams& p, double num, const double* wsum, const double* wsq) {
  double wmean2 = 0, wsum2 = 0;
  if (p.coeff) {
    for (int c = 0; c < p.ch; ++c) {
      const double t = wsum[c];
      wmean2 += t * t;
      num -= t * p.tmean[c];
    }
    wmean2 /= p.n;
  }
  if (p.normed || p.m == MatchMethod::SqDiff || p.m == MatchMethod::SqDiffNormed) {
    for (int c = 0; c < p.ch; ++c) wsum2 += wsq[c];
    if (p.m == MatchMethod::SqDiff || p.m == MatchMethod::SqDiffNormed)
      num = std::max(wsum2 - 2 * num + p.tsum2, 0.0);
  }
  if (p.normed) {
    const double diff2 = std::max(wsum2 - wmean2, 0.0);
    const double t =
        diff2 <= std::min(0.5, 10 * FLT_EPSILON * wsum2) ? 0 : std::sqrt(diff2) * p.tnorm;
    num = normalise_score(num, t, p.m);
  }
  return num;
}

// The end of a band of match_u8_direct / match_f32_direct: acc holds Σ T·I of output rows
// [y0, y1) (summed over channels); turns them into scores. Per-channel column sums of I and I²
// slide down the band and window sums along each row, in Sum: exact int64 for u8 (equal to
// the integral-image differences), double for f32.
template <PixelType T, class Sum>
void finish_band(ImageView<const T> image, Index y0, Index y1, Index tw, Index th,
                 const ScoreParams& p, bool raw_ccorr, const std::vector<double>& acc,
                 Image<f32>& out) {
  const Index ow = out.width(), n = image.width() * image.channels();
  const int ch = image.channels();
  if (raw_ccorr) {
    for (Index y = y0; y < y1; ++y) {
      const double* a = acc.data() + (y - y0) * ow;
      float* o = out.row(y);
      for (Index x = 0; x < ow; ++x) o[x] = float(a[x]);
    }
    return;
  }
  // Column sums, element x·ch + c as in the image row.
  std::vector<Sum> col1(static_cast<std::size_t>(n), 0), col2(col1);
  for (Index j = 0; j < th; ++j) {
    const T* src = image.row(y0 + j);
    for (Index i = 0; i < n; ++i) {
      const Sum v = Sum(src[i]);
      col1[std::size_t(i)] += v, col2[std::size_t(i)] += v * v;
    }
  }
  for (Index y = y0; y < y1; ++y) {
    if (y > y0) {  // slide the column sums down one row
      const T* old = image.row(y - 1);
      const T* add = image.row(y + th - 1);
      for (Index i = 0; i < n; ++i) {
        const Sum va = Sum(add[i]), vo = Sum(old[i]);
        col1[std::size_t(i)] += va - vo;
        col2[std::size_t(i)] += va * va - vo * vo;
      }
    }
    const double* a = acc.data() + (y - y0) * ow;
    float* o = out.row(y);
    Sum s1[4] = {}, s2[4] = {};
    for (Index i = 0; i < tw; ++i)
      for (int c = 0; c < ch; ++c)
        s1[c] += col1[std::size_t(i * ch + c)], s2[c] += col2[std::size_t(i * ch + c)];
    for (Index x = 0; x < ow; ++x) {
      double ws[4], wq[4];
      for (int c = 0; c < ch; ++c) {
        if (x > 0) {
          const std::size_t in = std::size_t((x + tw - 1) * ch + c),
                            out_i = std::size_t((x - 1) * ch + c);
          s1[c] += col1[in] - col1[out_i];
          s2[c] += col2[in] - col2[out_i];
        }
        ws[c] = double(s1[c]);
        wq[c] = double(s2[c]);
      }
      o[x] = float(score(p, a[x], ws, wq));
    }
  }
}

// Adds one row kernel's output for output rows [y0, y1) into the band accumulator, channel
// by channel in order: kernel(rows, c, out) gets the th rows of channel c's plane (the image
// rows themselves for one channel, band-local copies for several) and writes ow sums of A.
template <PixelType T, class A, class RowKernel>
void accumulate_band_planes(ImageView<const T> image, Index y0, Index y1, Index th, Index ow,
                            const RowKernel& kernel, std::vector<double>& acc) {
  const Index w = image.width(), rows_in = y1 - y0 + th - 1;
  const int ch = image.channels();
  std::vector<T> band(ch == 1 ? 0 : static_cast<std::size_t>(w * rows_in));
  std::vector<A> cc(static_cast<std::size_t>(ow));
  std::vector<const T*> rows(static_cast<std::size_t>(th));
  for (int c = 0; c < ch; ++c) {
    if (ch > 1)
      for (Index r = 0; r < rows_in; ++r) {
        const T* src = image.row(y0 + r);
        T* q = band.data() + w * r;
        for (Index x = 0; x < w; ++x) q[x] = src[x * ch + c];
      }
    for (Index y = y0; y < y1; ++y) {
      for (Index j = 0; j < th; ++j)
        rows[std::size_t(j)] = ch == 1 ? image.row(y + j) : band.data() + w * (y - y0 + j);
      kernel(rows.data(), c, cc.data());
      double* a = acc.data() + (y - y0) * ow;
      for (Index x = 0; x < ow; ++x) a[x] += double(cc[std::size_t(x)]);
    }
  }
}

// u8, direct, any channel count: everything per band of output rows, nothing image-sized but
// the output. For each channel in turn the band builds the 16-bit pixel pairs of its rows and
// adds each row of Σ T·I (exact int32) into a band accumulator in double, in channel order as
// the general path. Then it slides per-channel column sums of I and I² down the band and
// window sums along each row (exact integers, equal to the integral-image differences) and
// turns each accumulator row into scores.
// SAD (sad): each channel's rows as plain u8 (the image rows themselves for one channel) and
// the 16-bit SAD row kernel, the same int32 rows added in the same order as the general path.
void match_u8_direct(ImageView<const u8> image, const std::vector<std::vector<u8>>& tplanes,
                     Index tw, Index th, const ScoreParams& p, bool raw_ccorr, bool sad,
                     Image<f32>& out) {
  const Index w = image.width(), ow = out.width(), oh = out.height(), np = (tw + 1) / 2;
  const int ch = image.channels();
  std::vector<std::vector<std::int32_t>> tpairs(static_cast<std::size_t>(ch));
  for (int c = 0; c < ch; ++c) {
    const std::vector<u8>& t = tplanes[std::size_t(c)];
    tpairs[std::size_t(c)].resize(static_cast<std::size_t>(np * th));
    for (Index j = 0; j < th; ++j)
      for (Index q = 0; q < np; ++q) {
        const std::uint32_t lo = t[std::size_t(j * tw + 2 * q)];
        const std::uint32_t hi = 2 * q + 1 < tw ? t[std::size_t(j * tw + 2 * q + 1)] : 0;
        tpairs[std::size_t(c)][std::size_t(j * np + q)] = std::int32_t(lo | (hi << 16));
      }
  }
  const Index grain = std::max<Index>(16, th);
  parallel_for(0, oh, grain, [&](Index y0, Index y1) {
    const Index rows_in = y1 - y0 + th - 1;
    std::vector<double> acc(static_cast<std::size_t>(ow * (y1 - y0)), 0.0);
    std::vector<std::int32_t> cc(static_cast<std::size_t>(ow));
    if (sad) {
      accumulate_band_planes<u8, std::int32_t>(
          image, y0, y1, th, ow,
          [&](const u8* const* rows, int c, std::int32_t* sums) {
            detail::sad_rows_simd(rows, tplanes[std::size_t(c)].data(), tw, th, ow, sums);
          },
          acc);
      finish_band<u8, std::int64_t>(image, y0, y1, tw, th, p, true, acc, out);
      return;
    }
    std::vector<std::int16_t> pairs(static_cast<std::size_t>(2 * w * rows_in));
    std::vector<const std::int16_t*> rows(static_cast<std::size_t>(th));
    for (int c = 0; c < ch; ++c) {
      for (Index r = 0; r < rows_in; ++r) {
        const u8* src = image.row(y0 + r);
        std::int16_t* q = pairs.data() + 2 * w * r;
        for (Index x = 0; x < w; ++x) {
          q[2 * x] = src[x * ch + c];
          q[2 * x + 1] = x + 1 < w ? src[(x + 1) * ch + c] : 0;
        }
      }
      for (Index y = y0; y < y1; ++y) {
        for (Index j = 0; j < th; ++j) rows[std::size_t(j)] = pairs.data() + 2 * w * (y - y0 + j);
        detail::ccorr_pairs_simd(rows.data(), tpairs[std::size_t(c)].data(), np, th, ow, cc.data());
        double* a = acc.data() + (y - y0) * ow;
        for (Index x = 0; x < ow; ++x) a[x] += double(cc[std::size_t(x)]);
      }
    }
    finish_band<u8, std::int64_t>(image, y0, y1, tw, th, p, raw_ccorr, acc, out);
  });
}

// f32, direct, any channel count: per band of output rows, as match_u8_direct. Σ T·I comes
// from the same row kernel as the general path (so the same floats); the window sums of I and
// I² are slid in double down the band and along each row instead of read from integral
// tables, so they can differ from the general path's by double rounding (about 1e-12 of the
// sums), far below the f32 rounding of the score.
// SAD (sad): the f32 SAD row kernel in place of Σ T·I, the scores the sums themselves.
void match_f32_direct(ImageView<const f32> image, const std::vector<std::vector<f32>>& tplanes,
                      Index tw, Index th, const ScoreParams& p, bool raw_ccorr, bool sad,
                      Image<f32>& out) {
  const Index ow = out.width(), oh = out.height();
  const Index grain = std::max<Index>(16, th);
  parallel_for(0, oh, grain, [&](Index y0, Index y1) {
    std::vector<double> acc(static_cast<std::size_t>(ow * (y1 - y0)), 0.0);
    accumulate_band_planes<f32, f32>(
        image, y0, y1, th, ow,
        [&](const f32* const* rows, int c, f32* sums) {
          if (sad)
            detail::sad_rows_simd(rows, tplanes[std::size_t(c)].data(), tw, th, ow, sums);
          else
            detail::ccorr_rows_simd(rows, tplanes[std::size_t(c)].data(), tw, th, ow, sums);
        },
        acc);
    finish_band<f32, double>(image, y0, y1, tw, th, p, raw_ccorr || sad, acc, out);
  });
}

// The FFT path per band of output rows, one tile row high, any channel count: for each
// channel in turn the band's tiles (placed as FftCorrelator::run places them, so the same
// values as the general path's) add Σ T·I into a band accumulator, read straight from the
// image; then finish_band turns it into scores (u8: exact window sums, so the general path's
// scores bit for bit; f32: window sums slid in double, as match_f32_direct).
template <PixelType T, class Sum>
void match_fft_banded(ImageView<const T> image, const std::vector<std::vector<T>>& tplanes,
                      Index tw, Index th, const ScoreParams& p, bool raw, Image<f32>& out) {
  const Index ow = out.width(), oh = out.height();
  const int ch = image.channels();
  std::vector<detail::FftCorrelator> fc;
  for (int c = 0; c < ch; ++c) {
    const std::vector<float> weights(tplanes[std::size_t(c)].begin(),
                                     tplanes[std::size_t(c)].end());
    fc.emplace_back(weights.data(), tw, th, 0, 0, ow, oh);
  }
  const Index tile = fc[0].tile, bx = tile - tw + 1, by = tile - th + 1;
  const double scale = fc[0].output_scale();
  parallel_for(0, (oh + by - 1) / by, 1, [&](Index b0, Index b1) {
    detail::RealFft2d::Work work = fc[0].fft.make_work();
    std::vector<double> acc;
    for (Index b = b0; b < b1; ++b) {
      const Index y0 = b * by, y1 = std::min(oh, y0 + by);
      const Index need_h = std::min(tile, y1 - y0 + th - 1);
      acc.assign(static_cast<std::size_t>(ow * (y1 - y0)), 0.0);
      for (int c = 0; c < ch; ++c)
        for (Index x0 = 0; x0 < ow; x0 += bx) {
          // The tile run_tile would sample: image (x0 + u, y0 + v), 0 past the needed part.
          const Index need_w = std::min(tile, ow - x0 + tw - 1), w = std::min(bx, ow - x0);
          const detail::RealFft2d& fft = fc[std::size_t(c)].fft;
          for (Index v = 0; v < need_h; ++v)
            fft.load_row(work, v, image.row(y0 + v) + x0 * ch + c, ch, need_w);
          fft.clear_rows(work, need_h, tile);
          fc[std::size_t(c)].correlate_loaded(work, w);
          for (Index v = 0; v < y1 - y0; ++v)
            fft.add_row(work, v, scale, acc.data() + v * ow + x0, w);
        }
      finish_band<T, Sum>(image, y0, y1, tw, th, p, raw, acc, out);
    }
  });
}

// planes: always the general path (whole planes, an image-sized accumulator, integral tables).
template <PixelType T>
Image<f32> match_template_impl(ImageView<const T> image, ImageView<const T> templ, MatchMethod m,
                               MatchPath path, bool planes) {
  const char* op = "match_template";
  static_assert(std::is_same_v<T, u8> || std::is_same_v<T, f32>, "u8 or f32 images");
  check_arg(!image.empty(), op, "image", "must not be empty");
  check_arg(!templ.empty(), op, "template", "must not be empty");
  check_arg(templ.channels() == image.channels(), op, "template",
            "must have the image's channel count");
  check_arg(templ.width() <= image.width() && templ.height() <= image.height(), op, "template",
            "is larger than the image");
  const Index w = image.width(), tw = templ.width(), th = templ.height();
  const Index ow = w - tw + 1, oh = image.height() - th + 1;
  const int ch = image.channels();
  const double n = double(tw * th);
  const bool sad = m == MatchMethod::Sad;
  // Direct u8 sums must stay below 2^31; the direct kernels handle at most 4096 template rows.
  const bool direct_ok = th <= 4096 && (!std::is_same_v<T, u8> || tw * th <= 33025);
  check_arg(!(sad && !direct_ok), op, "template", "too large for the sum of absolute differences");
  check_arg(!(path == MatchPath::Direct && !direct_ok), op, "path",
            "direct path cannot take a template this large");
  check_arg(!(path == MatchPath::Fft && sad), op, "path", "SAD has no FFT path");
  // Auto: the direct sum costs about 16 ps (u8, 16-bit pairs, plus 3 ns per position to
  // build the pairs) or 35 ps (f32) per template pixel and position on the project's
  // machine; the FFT what fft_plan says (both per channel; the window sums and scores cost
  // the same on either path). On 1080p that puts the turn at about 20 × 20 (u8) and
  // 16 × 16 (f32).
  const double direct_ns =
      double(ow) * double(oh) *
      (std::is_same_v<T, u8> ? double(tw * th) * 0.016 + 3.0 : double(tw * th) * 0.035);
  const bool use_fft =
      !sad && (path == MatchPath::Fft ||
               (path == MatchPath::Auto &&
                (!direct_ok || detail::fft_plan(tw, th, ow, oh).cost_ns < direct_ns)));
  // The FFT's tiles hold the template: at most 4096 on a side (RealFft2d).
  check_arg(!use_fft || std::max(tw, th) <= 4096, op, "template",
            "too large for the FFT path (at most 4096 on a side)");

  // Template statistics as OpenCV's meanStdDev: per-channel mean and variance (clamped ≥ 0).
  double tsum[4] = {}, tsq[4] = {};
  std::vector<std::vector<T>> tplanes;
  for (int c = 0; c < ch; ++c) {
    tplanes.push_back(plane(templ, c));
    for (T v : tplanes.back()) tsum[c] += double(v), tsq[c] += double(v) * double(v);
  }
  double tmean[4] = {}, tvar = 0, tmean2 = 0;
  for (int c = 0; c < ch; ++c) {
    tmean[c] = tsum[c] / n;
    tvar += std::max(tsq[c] / n - tmean[c] * tmean[c], 0.0);
    tmean2 += tmean[c] * tmean[c];
  }
  const bool coeff = m == MatchMethod::CCoeff || m == MatchMethod::CCoeffNormed;
  const bool normed = m == MatchMethod::SqDiffNormed || m == MatchMethod::CCorrNormed ||
                      m == MatchMethod::CCoeffNormed;
  const double tsum2 = (tvar + tmean2) * n;                            // Σ T²
  const double tnorm = std::sqrt((coeff ? tvar : tvar + tmean2) * n);  // |T'| or |T|
  ScoreParams sp{m, coeff, normed, ch, n, tsum2, tnorm, {}};
  for (int c = 0; c < ch; ++c) sp.tmean[c] = tmean[c];

  Image<f32> out(ow, oh, 1);
  if (m == MatchMethod::CCoeffNormed && tvar < DBL_EPSILON) {
    fill(out.view(), 1.0);
    return out;
  }
  if (use_fft && !planes) {
    using Sum = std::conditional_t<std::is_same_v<T, u8>, std::int64_t, double>;
    match_fft_banded<T, Sum>(image, tplanes, tw, th, sp, m == MatchMethod::CCorr, out);
    return out;
  }
  if constexpr (std::is_same_v<T, u8>) {
    if (!use_fft && !planes) {
      match_u8_direct(image, tplanes, tw, th, sp, m == MatchMethod::CCorr, sad, out);
      return out;
    }
  } else {
    if (!use_fft && !planes) {
      match_f32_direct(image, tplanes, tw, th, sp, m == MatchMethod::CCorr, sad, out);
      return out;
    }
  }

  std::vector<double> acc(static_cast<std::size_t>(ow * oh), 0.0);
  for (int c = 0; c < ch; ++c) {
    const std::vector<T> ip = plane(image, c);
    if (use_fft)
      accumulate_fft(ip, w, tplanes[std::size_t(c)], tw, th, ow, oh, acc);
    else
      accumulate_direct(ip, w, tplanes[std::size_t(c)], tw, th, ow, oh, sad, acc);
  }
  if (m == MatchMethod::CCorr || m == MatchMethod::Sad) {
    for (Index y = 0; y < oh; ++y)
      for (Index x = 0; x < ow; ++x) out.at(x, y) = float(acc[std::size_t(y * ow + x)]);
    return out;
  }
  const SumTable<double> s = integral<double, T>(image);
  const SumTable<double> sq = integral_squared<T>(image);
  parallel_rows(oh, ow, [&](Index y0, Index y1) {
    double ws[4] = {}, wq[4] = {};
    for (Index y = y0; y < y1; ++y)
      for (Index x = 0; x < ow; ++x) {
        for (int c = 0; c < ch; ++c) {
          if (coeff) ws[c] = s.window_sum(x, y, tw, th, c);
          if (normed || m == MatchMethod::SqDiff || m == MatchMethod::SqDiffNormed)
            wq[c] = sq.window_sum(x, y, tw, th, c);
        }
        out.at(x, y) = float(score(sp, acc[std::size_t(y * ow + x)], ws, wq));
      }
  });
  return out;
}

}  // namespace

template <PixelType T>
Image<f32> match_template(ImageView<const T> image, ImageView<const T> templ, MatchMethod m,
                          MatchPath path) {
  return match_template_impl(image, templ, m, path, false);
}

template <PixelType T>
Image<f32> match_template_reference(ImageView<const T> image, ImageView<const T> templ,
                                    MatchMethod m, MatchPath path) {
  return match_template_impl(image, templ, m, path, true);
}

MinMaxLoc min_max_loc(ImageView<const f32> s) {
  check_arg(!s.empty() && s.channels() == 1, "min_max_loc", "scores",
            "must be a non-empty one-channel image");
  MinMaxLoc r;
  r.min = r.max = {0, 0, s.at(0, 0)};
  for (Index y = 0; y < s.height(); ++y)
    for (Index x = 0; x < s.width(); ++x) {
      const float v = s.at(x, y);
      if (v < r.min.score) r.min = {x, y, v};
      if (v > r.max.score) r.max = {x, y, v};
    }
  return r;
}

std::vector<Match> best_matches(ImageView<const f32> s, MatchMethod m, int count, Index sw,
                                Index sh) {
  const char* op = "best_matches";
  check_arg(!s.empty() && s.channels() == 1, op, "scores", "must be a non-empty one-channel image");
  check_arg(count >= 1 && count <= 100000, op, "count", "must be in [1, 100000]");
  check_arg(sw >= 1 && sh >= 1, op, "suppress", "must be >= 1");
  std::vector<Match> all;
  all.reserve(std::size_t(s.width() * s.height()));
  for (Index y = 0; y < s.height(); ++y)
    for (Index x = 0; x < s.width(); ++x)
      if (!std::isnan(s.at(x, y))) all.push_back({x, y, s.at(x, y)});
  const bool low = lower_is_better(m);
  std::stable_sort(all.begin(), all.end(), [&](const Match& a, const Match& b) {
    return low ? a.score < b.score : a.score > b.score;
  });
  std::vector<Match> kept;
  for (const Match& c : all) {
    bool free = true;
    for (const Match& k : kept)
      if (std::abs(c.x - k.x) < sw && std::abs(c.y - k.y) < sh) {
        free = false;
        break;
      }
    if (free) kept.push_back(c);
    if (int(kept.size()) == count) break;
  }
  return kept;
}

std::optional<MatchMethod> parse_match_method(std::string_view name) {
  if (name == "sqdiff") return MatchMethod::SqDiff;
  if (name == "sqdiff-normed") return MatchMethod::SqDiffNormed;
  if (name == "ccorr") return MatchMethod::CCorr;
  if (name == "ccorr-normed") return MatchMethod::CCorrNormed;
  if (name == "ccoeff") return MatchMethod::CCoeff;
  if (name == "ccoeff-normed") return MatchMethod::CCoeffNormed;
  if (name == "sad") return MatchMethod::Sad;
  return std::nullopt;
}

template Image<f32> match_template<u8>(ImageView<const u8>, ImageView<const u8>, MatchMethod,
                                       MatchPath);
template Image<f32> match_template<f32>(ImageView<const f32>, ImageView<const f32>, MatchMethod,
                                        MatchPath);
template Image<f32> match_template_reference<u8>(ImageView<const u8>, ImageView<const u8>,
                                                 MatchMethod, MatchPath);
template Image<f32> match_template_reference<f32>(ImageView<const f32>, ImageView<const f32>,
                                                  MatchMethod, MatchPath);

}  // namespace vc::imgproc
