// The fixed-point reverse-mapping sampler (sampler.hpp) and its weight tables.
#include "sampler.hpp"

#include <algorithm>
#include <vector>

#include "vc/core/saturate.hpp"

namespace vc::imgproc::detail {
namespace {

// Weights of the taps × taps neighbourhood for each of the 32 × 32 sub-pixel positions:
// products of the 1D kernel weights at fx, fy = i / 32, in float, and in 15-bit integers
// whose sum is forced to exactly 2^15 by correcting the largest (or smallest) of the four
// centre weights — so a constant image stays constant.
struct Tables {
  int taps = 0;
  std::vector<float> f;
  std::vector<int> i;
};

Tables make_tables(Interpolation interp) {
  Tables t;
  t.taps = kernel_taps(interp);
  const int k = t.taps, kk = k * k;
  std::vector<float> w1(std::size_t(kInterTabSize) * k);
  for (int s = 0; s < kInterTabSize; ++s) {
    const float frac = float(s) * (1.f / kInterTabSize);
    float* w = &w1[std::size_t(s) * k];
    if (interp == Interpolation::Cubic)
      cubic_weights(frac, w);
    else if (interp == Interpolation::Lanczos4)
      lanczos4_weights(frac, w);
    else
      linear_weights(frac, w);
  }
  t.f.resize(std::size_t(kInterTabSize) * kInterTabSize * kk);
  t.i.resize(t.f.size());
  constexpr int one = 1 << kRemapCoefBits;
  for (int fy = 0; fy < kInterTabSize; ++fy)
    for (int fx = 0; fx < kInterTabSize; ++fx) {
      float* ft = &t.f[std::size_t(fy * kInterTabSize + fx) * kk];
      int* it = &t.i[std::size_t(fy * kInterTabSize + fx) * kk];
      int sum = 0;
      for (int r = 0; r < k; ++r)
        for (int c = 0; c < k; ++c) {
          const float v = w1[std::size_t(fy) * k + r] * w1[std::size_t(fx) * k + c];
          ft[r * k + c] = v;
          sum += it[r * k + c] = saturate<s16>(v * one);
        }
      if (sum != one) {
        const int diff = sum - one, c0 = k / 2;
        int lo_r = c0, lo_c = c0, hi_r = c0, hi_c = c0;
        for (int r = c0; r < c0 + 2 && r < k; ++r)
          for (int c = c0; c < c0 + 2 && c < k; ++c) {
            if (it[r * k + c] < it[lo_r * k + lo_c])
              lo_r = r, lo_c = c;
            else if (it[r * k + c] > it[hi_r * k + hi_c])
              hi_r = r, hi_c = c;
          }
        if (diff < 0)
          it[hi_r * k + hi_c] -= diff;
        else
          it[lo_r * k + lo_c] -= diff;
      }
    }
  return t;
}

const Tables& tables(Interpolation interp) {
  static const Tables linear = make_tables(Interpolation::Linear);
  static const Tables cubic = make_tables(Interpolation::Cubic);
  static const Tables lanczos = make_tables(Interpolation::Lanczos4);
  return interp == Interpolation::Cubic      ? cubic
         : interp == Interpolation::Lanczos4 ? lanczos
                                             : linear;
}

template <class T>
void sample_nearest(ImageView<const T> src, T* dst, const int* xy, Index n, const SampleParams& p) {
  const int ch = src.channels();
  const Index w = src.width(), h = src.height();
  for (Index x = 0; x < n; ++x, dst += ch) {
    Index sx = xy[2 * x], sy = xy[2 * x + 1];
    if (sx < 0 || sy < 0 || sx >= w || sy >= h) {
      if (p.border == Border::Constant) {
        for (int c = 0; c < ch; ++c) dst[c] = saturate<T>(p.value[std::size_t(c)]);
        continue;
      }
      sx = border_index(sx, w, p.border);
      sy = border_index(sy, h, p.border);
    }
    const T* s = src.row(sy) + sx * ch;
    for (int c = 0; c < ch; ++c) dst[c] = s[c];
  }
}

template <class T, int K>
void sample_kernel(ImageView<const T> src, T* dst, const int* xy, const int* alpha, Index n,
                   const SampleParams& p, const Tables& tab) {
  constexpr bool fixed = std::is_same_v<T, u8>;
  const int ch = src.channels();
  const Index w = src.width(), h = src.height();
  constexpr int kk = K * K, back = K / 2 - 1;
  for (Index x = 0; x < n; ++x, dst += ch) {
    const Index sx = xy[2 * x] - back, sy = xy[2 * x + 1] - back;
    const std::size_t a = std::size_t(alpha[x]) * kk;
    const int* wi = &tab.i[a];
    const float* wf = &tab.f[a];
    const bool inside = sx >= 0 && sy >= 0 && sx + K <= w && sy + K <= h;
    if (!inside && p.border == Border::Constant &&
        (sx >= w || sx + K <= 0 || sy >= h || sy + K <= 0)) {
      for (int c = 0; c < ch; ++c) dst[c] = saturate<T>(p.value[std::size_t(c)]);
      continue;
    }
    Index xi[K], yi[K];
    for (int k = 0; k < K; ++k) {
      xi[k] = inside ? sx + k : border_index(sx + k, w, p.border);
      yi[k] = inside ? sy + k : border_index(sy + k, h, p.border);
    }
    for (int c = 0; c < ch; ++c) {
      const T cval = saturate<T>(p.value[std::size_t(c)]);
      auto at = [&](int r, int q) -> T {
        if (yi[r] < 0 || xi[q] < 0) return cval;
        return src.row(yi[r])[xi[q] * ch + c];
      };
      if constexpr (fixed) {
        int sum = 0;
        for (int r = 0; r < K; ++r)
          for (int q = 0; q < K; ++q) sum += int(at(r, q)) * wi[r * K + q];
        dst[c] = saturate<T>((sum + (1 << (kRemapCoefBits - 1))) >> kRemapCoefBits);
      } else if constexpr (K == 2) {
        // Bilinear: the four products summed in order, as OpenCV's float remap.
        dst[c] = saturate<T>(float(at(0, 0)) * wf[0] + float(at(0, 1)) * wf[1] +
                             float(at(1, 0)) * wf[2] + float(at(1, 1)) * wf[3]);
      } else {
        float sum = 0;
        for (int r = 0; r < K; ++r) {
          float row = float(at(r, 0)) * wf[r * K];
          for (int q = 1; q < K; ++q) row += float(at(r, q)) * wf[r * K + q];
          sum += row;
        }
        dst[c] = saturate<T>(sum);
      }
    }
  }
}

// Bilinear u8 with the channel count known at compile time: pixels whose 2 × 2
// neighbourhood lies inside the image are summed directly (the same integer sum as
// sample_kernel, whose order does not matter), the others go through sample_kernel.
template <int CH>
void sample_linear_u8(ImageView<const u8> src, u8* dst, const int* xy, const int* alpha, Index n,
                      const SampleParams& p, const Tables& tab) {
  const Index w = src.width(), h = src.height(), stride = src.stride_bytes();
  const int* wtab = tab.i.data();
  constexpr int half = 1 << (kRemapCoefBits - 1);
  for (Index x = 0; x < n; ++x, dst += CH) {
    const Index sx = xy[2 * x], sy = xy[2 * x + 1];
    if (sx >= 0 && sy >= 0 && sx + 2 <= w && sy + 2 <= h) {
      const u8* r0 = src.row(sy) + sx * CH;
      const u8* r1 = reinterpret_cast<const u8*>(reinterpret_cast<const char*>(r0) + stride);
      const int* wi = wtab + std::size_t(alpha[x]) * 4;
      for (int c = 0; c < CH; ++c) {
        const int sum = r0[c] * wi[0] + r0[c + CH] * wi[1] + r1[c] * wi[2] + r1[c + CH] * wi[3];
        dst[c] = saturate<u8>((sum + half) >> kRemapCoefBits);
      }
    } else {
      sample_kernel<u8, 2>(src, dst, xy + 2 * x, alpha + x, 1, p, tab);
    }
  }
}

}  // namespace

template <class T>
void sample_row(ImageView<const T> src, T* dst, const int* xy, const int* alpha, Index n,
                const SampleParams& p) {
  switch (p.interp) {
    case Interpolation::Nearest:
      sample_nearest(src, dst, xy, n, p);
      break;
    case Interpolation::Cubic:
      sample_kernel<T, 4>(src, dst, xy, alpha, n, p, tables(p.interp));
      break;
    case Interpolation::Lanczos4:
      sample_kernel<T, 8>(src, dst, xy, alpha, n, p, tables(p.interp));
      break;
    default:
      if constexpr (std::is_same_v<T, u8>) {
        const Tables& tab = tables(Interpolation::Linear);
        switch (src.channels()) {
          case 1:
            return sample_linear_u8<1>(src, dst, xy, alpha, n, p, tab);
          case 2:
            return sample_linear_u8<2>(src, dst, xy, alpha, n, p, tab);
          case 3:
            return sample_linear_u8<3>(src, dst, xy, alpha, n, p, tab);
          default:
            return sample_linear_u8<4>(src, dst, xy, alpha, n, p, tab);
        }
      }
      sample_kernel<T, 2>(src, dst, xy, alpha, n, p, tables(Interpolation::Linear));
  }
}

template void sample_row<u8>(ImageView<const u8>, u8*, const int*, const int*, Index,
                             const SampleParams&);
template void sample_row<u16>(ImageView<const u16>, u16*, const int*, const int*, Index,
                              const SampleParams&);
template void sample_row<f32>(ImageView<const f32>, f32*, const int*, const int*, Index,
                              const SampleParams&);

}  // namespace vc::imgproc::detail
