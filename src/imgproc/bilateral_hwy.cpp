// SIMD bilateral filter (grey and RGB, see bilateral_kernels.hpp): a vector of pixels at a
// time, the taps in the reference's order; the colour weight is gathered from the table (256
// entries for grey, 768 for the L1 distance over three channels), once per pixel pair in the
// block kernel, once per tap and pixel in the row kernel.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "bilateral_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>

#include "bilateral_kernels.hpp"
#include "vc/core/saturate.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
// The grey colour table (256 floats) held in registers and looked up 32 lanes at a time with
// AVX-512BW word permutes instead of gathers (a 16-lane gather costs about three times as
// much on the CPUs measured): each float's low and high 16-bit halves form two 256-entry word
// tables, four vpermt2w (64 entries each) and a select on index bits 6 and 7 per half, then
// the halves are zipped back into floats. The same table entries, so the same floats.
class GreyTableInRegisters {
 public:
  explicit GreyTableInRegisters(const float* colour_w) {
    alignas(64) std::uint16_t lo[256], hi[256], zip0[32], zip1[32];
    for (int i = 0; i < 256; ++i) {
      std::uint32_t bits;
      std::memcpy(&bits, colour_w + i, 4);
      lo[i] = std::uint16_t(bits & 0xffff);
      hi[i] = std::uint16_t(bits >> 16);
    }
    for (int j = 0; j < 8; ++j) {
      lo_[j] = _mm512_load_si512(lo + 32 * j);
      hi_[j] = _mm512_load_si512(hi + 32 * j);
    }
    // Word k of the result: lanes 0..15 (zip0) or 16..31 (zip1) of lo, hi alternating.
    for (int k = 0; k < 16; ++k) {
      zip0[2 * k] = std::uint16_t(k), zip0[2 * k + 1] = std::uint16_t(32 + k);
      zip1[2 * k] = std::uint16_t(16 + k), zip1[2 * k + 1] = std::uint16_t(48 + k);
    }
    zip0_ = _mm512_load_si512(zip0);
    zip1_ = _mm512_load_si512(zip1);
  }
  // out[0..31] = sw · colour_w[delta[k]] for the 32 word lanes of delta (each in [0, 255]).
  void weights(__m512i delta, float sw, float* out) const {
    const __mmask32 b6 = _mm512_test_epi16_mask(delta, _mm512_set1_epi16(64));
    const __mmask32 b7 = _mm512_test_epi16_mask(delta, _mm512_set1_epi16(128));
    const auto look = [&](const __m512i* t) {
      const __m512i a = _mm512_mask_mov_epi16(_mm512_permutex2var_epi16(t[0], delta, t[1]), b6,
                                              _mm512_permutex2var_epi16(t[2], delta, t[3]));
      const __m512i b = _mm512_mask_mov_epi16(_mm512_permutex2var_epi16(t[4], delta, t[5]), b6,
                                              _mm512_permutex2var_epi16(t[6], delta, t[7]));
      return _mm512_mask_mov_epi16(a, b7, b);
    };
    const __m512i l = look(lo_), h = look(hi_);
    const __m512 w = _mm512_set1_ps(sw);
    _mm512_storeu_ps(out,
                     _mm512_mul_ps(w, _mm512_castsi512_ps(_mm512_permutex2var_epi16(l, zip0_, h))));
    _mm512_storeu_ps(out + 16,
                     _mm512_mul_ps(w, _mm512_castsi512_ps(_mm512_permutex2var_epi16(l, zip1_, h))));
  }

 private:
  __m512i lo_[8], hi_[8], zip0_, zip1_;
};
#endif

// C = 1 or 3 bordered planes (the same layout); out interleaved.
template <int C>
void BilateralBlock(const u8* const* HWY_RESTRICT centre, Index stride, u8* HWY_RESTRICT out,
                    Index out_stride, Index n, Index rows, int radius,
                    const Index* HWY_RESTRICT tdx, const Index* HWY_RESTRICT tdy,
                    const float* HWY_RESTRICT space_w, int ntaps,
                    const float* HWY_RESTRICT colour_w, float* HWY_RESTRICT work) {
  const hn::ScalableTag<float> df;
  const hn::Rebind<std::int32_t, decltype(df)> di;
  const hn::Rebind<std::uint8_t, decltype(df)> d8;
  using VF = hn::Vec<decltype(df)>;
  using VI = hn::Vec<decltype(di)>;
  const Index L = Index(hn::Lanes(df));
  const int mid = ntaps / 2, nf = ntaps - mid - 1;
  const Index r = radius, ext = n + 2 * r, ring = r + 1;
  // Forward tap kf of row y, pixel x in [-r, n + r), lives at weights(y, kf)[x + r].
  const auto weights = [&](Index y, int kf) {
    return work + ((((y % ring) + ring) % ring) * nf + kf) * ext;
  };
  float* HWY_RESTRICT centre_row = work + ring * nf * ext;  // n floats of the centre's weight
  const float centre_w = space_w[mid] * colour_w[0];
  for (Index x = 0; x < n; ++x) centre_row[x] = centre_w;
  const float* wrow[kBilateralBlockMaxTaps];
  Index voff[kBilateralBlockMaxTaps];
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
  std::optional<GreyTableInRegisters> grey;
  if constexpr (C == 1) grey.emplace(colour_w);
#endif
  for (Index y = -r; y < rows; ++y) {
    const u8* row[C];
    for (int c = 0; c < C; ++c) row[c] = centre[c] + y * stride;
    for (int kf = 0; kf < nf; ++kf) {
      const int k = mid + 1 + kf;
      const Index off = tdy[k] * stride + tdx[k];
      const float sw = space_w[k];
      float* HWY_RESTRICT wk = weights(y, kf);
      Index i = 0;
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
      if constexpr (C == 1)
        for (; i + 32 <= ext; i += 32) {
          const u8* p0 = row[0] - r + i;
          const __m512i p = _mm512_cvtepu8_epi16(_mm256_loadu_si256((const __m256i*)p0));
          const __m512i q = _mm512_cvtepu8_epi16(_mm256_loadu_si256((const __m256i*)(p0 + off)));
          grey->weights(_mm512_abs_epi16(_mm512_sub_epi16(q, p)), sw, wk + i);
        }
#endif
      for (; i + L <= ext; i += L) {
        VI delta = hn::Zero(di);
        for (int c = 0; c < C; ++c) {
          const u8* p0 = row[c] - r + i;
          const auto p = hn::PromoteTo(di, hn::LoadU(d8, p0));
          const auto q = hn::PromoteTo(di, hn::LoadU(d8, p0 + off));
          delta = hn::Add(delta, hn::Abs(hn::Sub(q, p)));
        }
        hn::StoreU(hn::Mul(hn::Set(df, sw), hn::GatherIndex(df, colour_w, delta)), df, wk + i);
      }
      for (; i < ext; ++i) {
        int delta = 0;
        for (int c = 0; c < C; ++c) {
          const u8* p0 = row[c] - r + i;
          delta += std::abs(int(p0[off]) - int(p0[0]));
        }
        wk[i] = sw * colour_w[delta];
      }
    }
    if (y < 0) continue;
    // Where each tap's weight and value start for pixel 0 of this row (the centre's weight
    // from a row of constants), so the pixel loop does no ring arithmetic.
    for (int k = 0; k < ntaps; ++k) {
      voff[k] = tdy[k] * stride + tdx[k];
      wrow[k] = k < mid    ? weights(y + tdy[k], mid - 1 - k) + tdx[k] + r
                : k == mid ? centre_row
                           : weights(y, k - mid - 1) + r;
    }
    u8* HWY_RESTRICT o = out + y * out_stride;
    Index x = 0;
    for (; x + L <= n; x += L) {
      VF sum[C], wsum = hn::Zero(df);
      for (int c = 0; c < C; ++c) sum[c] = hn::Zero(df);
      for (int k = 0; k < ntaps; ++k) {
        const auto w = hn::LoadU(df, wrow[k] + x);
        for (int c = 0; c < C; ++c) {
          const auto q = hn::ConvertTo(df, hn::PromoteTo(di, hn::LoadU(d8, row[c] + x + voff[k])));
          sum[c] = hn::Add(sum[c], hn::Mul(q, w));
        }
        wsum = hn::Add(wsum, w);
      }
      // Weighted means of values in [0, 255]: no clamping needed before rounding.
      const auto mean = [&](int c) {
        return hn::DemoteTo(d8, hn::NearestInt(hn::Div(sum[c], wsum)));
      };
      if constexpr (C == 1)
        hn::StoreU(mean(0), d8, o + x);
      else
        hn::StoreInterleaved3(mean(0), mean(1), mean(2), d8, o + 3 * x);
    }
    for (; x < n; ++x) {
      float sum[C] = {}, wsum = 0;
      for (int k = 0; k < ntaps; ++k) {
        const float w = wrow[k][x];
        for (int c = 0; c < C; ++c) sum[c] += float(row[c][x + voff[k]]) * w;
        wsum += w;
      }
      for (int c = 0; c < C; ++c) o[C * x + c] = saturate<u8>(sum[c] / wsum);
    }
  }
}

void BilateralBlockGrey(const u8* const* centre, Index stride, u8* out, Index out_stride, Index n,
                        Index rows, int radius, const Index* dx, const Index* dy,
                        const float* space_w, int ntaps, const float* colour_w, float* work) {
  BilateralBlock<1>(centre, stride, out, out_stride, n, rows, radius, dx, dy, space_w, ntaps,
                    colour_w, work);
}
void BilateralBlockRgb(const u8* const* centre, Index stride, u8* out, Index out_stride, Index n,
                       Index rows, int radius, const Index* dx, const Index* dy,
                       const float* space_w, int ntaps, const float* colour_w, float* work) {
  BilateralBlock<3>(centre, stride, out, out_stride, n, rows, radius, dx, dy, space_w, ntaps,
                    colour_w, work);
}

// The per-tap row kernel (radii too large for the block kernel's weight rows): C = 1 or 3
// planes, each tap's colour weight gathered for every pixel. Planar sources make each tap C
// plain loads (no deinterleave per tap); the output is interleaved once per vector. The
// operations are the reference's, in its order.
template <int C>
void BilateralRow(const u8* const* HWY_RESTRICT centre, u8* HWY_RESTRICT out, Index n,
                  const Index* HWY_RESTRICT offsets, const float* HWY_RESTRICT space_w, int ntaps,
                  const float* HWY_RESTRICT colour_w) {
  const hn::ScalableTag<float> df;
  const hn::Rebind<std::int32_t, decltype(df)> di;
  const hn::Rebind<std::uint8_t, decltype(df)> d8;
  using VF = hn::Vec<decltype(df)>;
  using VI = hn::Vec<decltype(di)>;
  const Index L = Index(hn::Lanes(df));
  Index x = 0;
  for (; x + L <= n; x += L) {
    VI p[C];
    VF sum[C], wsum = hn::Zero(df);
    for (int c = 0; c < C; ++c) {
      p[c] = hn::PromoteTo(di, hn::LoadU(d8, centre[c] + x));
      sum[c] = hn::Zero(df);
    }
    for (int k = 0; k < ntaps; ++k) {
      VI q[C];
      VI delta = hn::Zero(di);
      for (int c = 0; c < C; ++c) {
        q[c] = hn::PromoteTo(di, hn::LoadU(d8, centre[c] + x + offsets[k]));
        delta = hn::Add(delta, hn::Abs(hn::Sub(q[c], p[c])));
      }
      const auto w = hn::Mul(hn::Set(df, space_w[k]), hn::GatherIndex(df, colour_w, delta));
      for (int c = 0; c < C; ++c) sum[c] = hn::Add(sum[c], hn::Mul(hn::ConvertTo(df, q[c]), w));
      wsum = hn::Add(wsum, w);
    }
    // Weighted means of values in [0, 255]: no clamping needed before rounding.
    const auto mean = [&](int c) {
      return hn::DemoteTo(d8, hn::NearestInt(hn::Div(sum[c], wsum)));
    };
    if constexpr (C == 1)
      hn::StoreU(mean(0), d8, out + x);
    else
      hn::StoreInterleaved3(mean(0), mean(1), mean(2), d8, out + 3 * x);
  }
  for (; x < n; ++x) {
    float sum[C] = {}, wsum = 0;
    for (int k = 0; k < ntaps; ++k) {
      int delta = 0;
      for (int c = 0; c < C; ++c) delta += std::abs(int(centre[c][x + offsets[k]]) - centre[c][x]);
      const float w = space_w[k] * colour_w[delta];
      for (int c = 0; c < C; ++c) sum[c] += float(centre[c][x + offsets[k]]) * w;
      wsum += w;
    }
    for (int c = 0; c < C; ++c) out[C * x + c] = saturate<u8>(sum[c] / wsum);
  }
}

void BilateralRowGrey(const u8* const* centre, u8* out, Index n, const Index* offsets,
                      const float* space_w, int ntaps, const float* colour_w) {
  BilateralRow<1>(centre, out, n, offsets, space_w, ntaps, colour_w);
}
void BilateralRowRgb(const u8* const* centre, u8* out, Index n, const Index* offsets,
                     const float* space_w, int ntaps, const float* colour_w) {
  BilateralRow<3>(centre, out, n, offsets, space_w, ntaps, colour_w);
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(BilateralRowGrey);
HWY_EXPORT(BilateralRowRgb);
HWY_EXPORT(BilateralBlockGrey);
HWY_EXPORT(BilateralBlockRgb);
void bilateral_row_simd(const u8* const* centre, int channels, u8* out, Index n,
                        const Index* offsets, const float* space_w, int ntaps,
                        const float* colour_w) {
  if (channels == 1)
    HWY_DYNAMIC_DISPATCH(BilateralRowGrey)(centre, out, n, offsets, space_w, ntaps, colour_w);
  else
    HWY_DYNAMIC_DISPATCH(BilateralRowRgb)(centre, out, n, offsets, space_w, ntaps, colour_w);
}
Index bilateral_block_work_floats(Index n, int radius, int ntaps) {
  return (radius + 1) * (ntaps / 2) * (n + 2 * radius) + n;
}
void bilateral_block_simd(const u8* const* centre, int channels, Index stride, u8* out,
                          Index out_stride, Index n, Index rows, int radius, const Index* dx,
                          const Index* dy, const float* space_w, int ntaps, const float* colour_w,
                          float* work) {
  if (channels == 1) HWY_DYNAMIC_DISPATCH(BilateralBlockGrey)
  (centre, stride, out, out_stride, n, rows, radius, dx, dy, space_w, ntaps, colour_w, work);
  else HWY_DYNAMIC_DISPATCH(BilateralBlockRgb)(centre, stride, out, out_stride, n, rows, radius, dx,
                                               dy, space_w, ntaps, colour_w, work);
}
}  // namespace vc::imgproc::detail
#endif
