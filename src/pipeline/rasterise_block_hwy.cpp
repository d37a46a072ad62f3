// SIMD kernels of the block rasteriser (see vc/pipeline/detail/rasterise_block.hpp), compiled
// for every Highway target and chosen at run time. Each pixel gets exactly the floats of the
// scalar loops in rasterise.hpp: no fused multiply-adds (MulAdd would round once where the
// scalar code rounds twice), the same association, std::clamp and the comparison operators'
// NaN behaviour spelled out with IfThenElse.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "rasterise_block_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <cstring>

#include "vc/pipeline/detail/rasterise_block.hpp"
#include "vc/pipeline/framebuffer.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::pipeline::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// compare<F>(incoming, stored) of fragment_ops.hpp, lane-wise. != is true when either side is
// NaN, as in C++ (Ne would be the ordered comparison).
template <CompareFunc F, class D, class V>
HWY_INLINE hn::Mask<D> depth_passes(D d, V z, V stored) {
  if constexpr (F == CompareFunc::Never)
    return hn::FirstN(d, 0);
  else if constexpr (F == CompareFunc::Less)
    return hn::Lt(z, stored);
  else if constexpr (F == CompareFunc::Equal)
    return hn::Eq(z, stored);
  else if constexpr (F == CompareFunc::LessEqual)
    return hn::Le(z, stored);
  else if constexpr (F == CompareFunc::Greater)
    return hn::Gt(z, stored);
  else if constexpr (F == CompareFunc::NotEqual)
    return hn::Not(hn::Eq(z, stored));
  else if constexpr (F == CompareFunc::GreaterEqual)
    return hn::Ge(z, stored);
  else
    return hn::FirstN(d, hn::Lanes(d));
}

#if HWY_TARGET == HWY_SCALAR
// One lane: a row at a time, a pixel per vector.
template <CompareFunc F>
void block(const BlockEdges& b, const BlockDepthTest& dt, BlockFragments& out) {
  const hn::CappedTag<double, kBlockSize> dd;
  const hn::Rebind<float, decltype(dd)> df;
  const int n = int(hn::Lanes(dd));
  const unsigned lanes_bits = (1u << n) - 1u;
  const auto inv_area = hn::Set(df, b.inv_area);
  const auto z0 = hn::Set(df, b.z0), dz1 = hn::Set(df, b.dz1), dz2 = hn::Set(df, b.dz2);
  const auto z_lo = hn::Set(df, b.z_lo), z_hi = hn::Set(df, b.z_hi);
  const auto iw0 = hn::Set(df, b.iw[0]), iw1 = hn::Set(df, b.iw[1]), iw2 = hn::Set(df, b.iw[2]);
  const auto sx0 = hn::Set(dd, b.step_x[0]), sx1 = hn::Set(dd, b.step_x[1]),
             sx2 = hn::Set(dd, b.step_x[2]);
  const auto b0 = hn::Set(dd, b.bias[0]), b1 = hn::Set(dd, b.bias[1]), b2 = hn::Set(dd, b.bias[2]);
  // The drawable columns as a bit row.
  const unsigned cols = ((2u << b.x_hi) - 1u) & ~((1u << b.x_lo) - 1u);
  std::uint64_t mask = 0;
  for (int y = 0; y < kBlockSize; ++y) {
    const double r0 = b.e[0] + double(y) * b.step_y[0];
    const double r1 = b.e[1] + double(y) * b.step_y[1];
    const double r2 = b.e[2] + double(y) * b.step_y[2];
    const unsigned row_live = (y >= b.y_lo && y <= b.y_hi) ? cols : 0u;
    for (int x0 = 0; x0 < kBlockSize; x0 += n) {
      const auto xs = hn::Iota(dd, double(x0));
      const auto e0 = hn::Add(hn::Set(dd, r0), hn::Mul(xs, sx0));
      const auto e1 = hn::Add(hn::Set(dd, r1), hn::Mul(xs, sx1));
      const auto e2 = hn::Add(hn::Set(dd, r2), hn::Mul(xs, sx2));
      const auto inside = hn::And(hn::Ge(e0, b0), hn::And(hn::Ge(e1, b1), hn::Ge(e2, b2)));
      std::uint8_t inside_bits = 0;
      hn::StoreMaskBits(dd, inside, &inside_bits);
      unsigned bits = inside_bits & (row_live >> x0) & lanes_bits;

      const auto l0 = hn::Mul(hn::DemoteTo(df, e0), inv_area);
      const auto l1 = hn::Mul(hn::DemoteTo(df, e1), inv_area);
      const auto l2 = hn::Mul(hn::DemoteTo(df, e2), inv_area);
      const auto zr = hn::Add(hn::Add(z0, hn::Mul(l1, dz1)), hn::Mul(l2, dz2));
      // std::clamp(zr, z_lo, z_hi): zr < lo ? lo : (hi < zr ? hi : zr).
      const auto z =
          hn::IfThenElse(hn::Lt(zr, z_lo), z_lo, hn::IfThenElse(hn::Lt(z_hi, zr), z_hi, zr));
      const auto q0 = hn::Mul(l0, iw0), q1 = hn::Mul(l1, iw1), q2 = hn::Mul(l2, iw2);
      const auto s = hn::Add(hn::Add(q0, q1), q2);
      const int k = y * kBlockSize + x0;
      hn::StoreU(z, df, out.z + k);
      hn::StoreU(s, df, out.iw + k);
      hn::StoreU(hn::Div(q1, s), df, out.p1 + k);
      hn::StoreU(hn::Div(q2, s), df, out.p2 + k);

      if (dt.depth && bits) {
        float* d = dt.depth + y * dt.stride + x0;
        const auto stored = hn::LoadU(df, d);
        std::uint8_t pass_bits = 0;
        hn::StoreMaskBits(df, depth_passes<F>(df, z, stored), &pass_bits);
        bits &= pass_bits;
        if (dt.write && bits) {
          const std::uint8_t write_bits = std::uint8_t(bits);
          hn::StoreU(hn::IfThenElse(hn::LoadMaskBits(df, &write_bits), z, stored), df, d);
        }
      }
      mask |= std::uint64_t(bits) << k;
    }
  }
  out.mask = mask;
}
#else
// Two double vectors of edge values make one float vector of pixels (16 on AVX-512: two block
// rows; 8 on AVX2: a row; 4 on SSE4): the float half of the work goes a whole float vector at
// a time. Edge values are exact integers in double, so forming them pixel group by pixel
// group gives the row loop's values.
template <CompareFunc F>
void block(const BlockEdges& b, const BlockDepthTest& dt, BlockFragments& out) {
  const hn::CappedTag<double, kBlockSize> dd;
  const hn::Rebind<float, decltype(dd)> dh;
  const hn::Twice<decltype(dh)> df;
  const int ld = int(hn::Lanes(dd));  // pixels per double vector
  const int np = 2 * ld;              // pixels per float vector
  const unsigned group_bits = (1u << np) - 1u;
  const auto inv_area = hn::Set(df, b.inv_area);
  const auto z0 = hn::Set(df, b.z0), dz1 = hn::Set(df, b.dz1), dz2 = hn::Set(df, b.dz2);
  const auto z_lo = hn::Set(df, b.z_lo), z_hi = hn::Set(df, b.z_hi);
  const auto iw0 = hn::Set(df, b.iw[0]), iw1 = hn::Set(df, b.iw[1]), iw2 = hn::Set(df, b.iw[2]);
  const auto b0 = hn::Set(dd, b.bias[0]), b1 = hn::Set(dd, b.bias[1]), b2 = hn::Set(dd, b.bias[2]);
  // The drawable pixels as a block mask.
  const unsigned cols = ((2u << b.x_hi) - 1u) & ~((1u << b.x_lo) - 1u);
  std::uint64_t live = 0;
  for (int y = b.y_lo; y <= b.y_hi; ++y) live |= std::uint64_t(cols) << (y * kBlockSize);
  // E_i at the ld pixels from block pixel kk (within one row): the row's value plus the
  // steps to the pixels of the group, x0 · step_x (x0 = kk % 8, one of 8 / ld offsets),
  // computed once. Edge values are exact integers in double, so the grouping changes nothing.
  constexpr int kGroups = kBlockSize / int(hn::MaxLanes(dd));
  hn::Vec<decltype(dd)> steps[3][kGroups];
  for (int i = 0; i < 3; ++i)
    for (int g = 0; g * ld < kBlockSize; ++g)
      steps[i][g] = hn::Mul(hn::Iota(dd, double(g * ld)), hn::Set(dd, b.step_x[i]));
  const auto edge = [&](int i, int kk) {
    const double row = b.e[i] + double(kk / kBlockSize) * b.step_y[i];
    return hn::Add(hn::Set(dd, row), steps[i][(kk % kBlockSize) / ld]);
  };
  std::uint64_t mask = 0;
  for (int k = 0; k < 64; k += np) {
    const auto e0l = edge(0, k), e1l = edge(1, k), e2l = edge(2, k);
    const auto e0h = edge(0, k + ld), e1h = edge(1, k + ld), e2h = edge(2, k + ld);
    unsigned bits = unsigned(live >> k) & group_bits;
    if (!b.inside) {  // else every pixel is inside the three edges
      const auto in_l = hn::And(hn::Ge(e0l, b0), hn::And(hn::Ge(e1l, b1), hn::Ge(e2l, b2)));
      const auto in_h = hn::And(hn::Ge(e0h, b0), hn::And(hn::Ge(e1h, b1), hn::Ge(e2h, b2)));
      std::uint8_t lo_bits = 0, hi_bits = 0;
      hn::StoreMaskBits(dd, in_l, &lo_bits);
      hn::StoreMaskBits(dd, in_h, &hi_bits);
      bits &= unsigned(lo_bits) | unsigned(hi_bits) << ld;
    }

    const auto l0 =
        hn::Mul(hn::Combine(df, hn::DemoteTo(dh, e0h), hn::DemoteTo(dh, e0l)), inv_area);
    const auto l1 =
        hn::Mul(hn::Combine(df, hn::DemoteTo(dh, e1h), hn::DemoteTo(dh, e1l)), inv_area);
    const auto l2 =
        hn::Mul(hn::Combine(df, hn::DemoteTo(dh, e2h), hn::DemoteTo(dh, e2l)), inv_area);
    const auto zr = hn::Add(hn::Add(z0, hn::Mul(l1, dz1)), hn::Mul(l2, dz2));
    // std::clamp(zr, z_lo, z_hi) as libstdc++ writes it, min(max(zr, lo), hi) with
    // max(v, lo) = v < lo ? lo : v and min(m, hi) = hi < m ? hi : m: x86's max(lo, v) and
    // min(hi, m) (a > b ? a : b and a < b ? a : b, NaN or not), one instruction each.
    const auto z = hn::Min(z_hi, hn::Max(z_lo, zr));
    const auto q0 = hn::Mul(l0, iw0), q1 = hn::Mul(l1, iw1), q2 = hn::Mul(l2, iw2);
    const auto s = hn::Add(hn::Add(q0, q1), q2);
    hn::Store(z, df, out.z + k);
    hn::Store(s, df, out.iw + k);
    hn::Store(hn::Div(q1, s), df, out.p1 + k);
    hn::Store(hn::Div(q2, s), df, out.p2 + k);

    if (dt.depth && bits) {
      const int kh = k + ld;
      float* dl = dt.depth + (k / kBlockSize) * dt.stride + k % kBlockSize;
      float* dhp = dt.depth + (kh / kBlockSize) * dt.stride + kh % kBlockSize;
      const auto stored = hn::Combine(df, hn::LoadU(dh, dhp), hn::LoadU(dh, dl));
      std::uint8_t pass[2] = {0, 0};
      hn::StoreMaskBits(df, depth_passes<F>(df, z, stored), pass);
      bits &= unsigned(pass[0]) | unsigned(pass[1]) << 8;
      if (dt.write && bits) {
        const std::uint8_t write[2] = {std::uint8_t(bits), std::uint8_t(bits >> 8)};
        const auto d = hn::IfThenElse(hn::LoadMaskBits(df, write), z, stored);
        hn::StoreU(hn::LowerHalf(dh, d), dh, dl);
        hn::StoreU(hn::UpperHalf(dh, d), dh, dhp);
      }
    }
    mask |= std::uint64_t(bits) << k;
  }
  out.mask = mask;
}
#endif

void RasteriseBlock(const BlockEdges& b, const BlockDepthTest& dt, BlockFragments& out) {
  switch (dt.depth ? dt.func : CompareFunc::Always) {
    case CompareFunc::Never:
      return block<CompareFunc::Never>(b, dt, out);
    case CompareFunc::Less:
      return block<CompareFunc::Less>(b, dt, out);
    case CompareFunc::Equal:
      return block<CompareFunc::Equal>(b, dt, out);
    case CompareFunc::LessEqual:
      return block<CompareFunc::LessEqual>(b, dt, out);
    case CompareFunc::Greater:
      return block<CompareFunc::Greater>(b, dt, out);
    case CompareFunc::NotEqual:
      return block<CompareFunc::NotEqual>(b, dt, out);
    case CompareFunc::GreaterEqual:
      return block<CompareFunc::GreaterEqual>(b, dt, out);
    case CompareFunc::Always:
      break;
  }
  block<CompareFunc::Always>(b, dt, out);  // with `depth` set: writes z, tests nothing
}

// unorm8 of each float lane as rasterise.hpp's unorm8_branchless: c > 0 ? c : 0 (NaN -> 0),
// then x < 1 ? x : 1, then truncation of x · 255 + 0.5.
template <class D, class V>
HWY_INLINE auto unorm8(D d, V c) {
  const hn::Rebind<std::int32_t, D> di;
  const auto zero = hn::Zero(d), one = hn::Set(d, 1.f);
  // x86's max(a, b) is a > b ? a : b and min(a, b) a < b ? a : b, NaN or not (the second operand
  // when either is NaN): exactly the two conditionals, in one instruction each.
  const auto x = hn::Max(c, zero);  // c > 0 ? c : 0
  const auto y = hn::Min(x, one);   // x < 1 ? x : 1
  return hn::ConvertTo(di, hn::Add(hn::Mul(y, hn::Set(d, 255.f)), hn::Set(d, 0.5f)));
}

// One pixel at a time, as rasterise.hpp's write_colour_fast.
inline void write_block_rgba8_scalar(const float* colour, std::uint64_t mask, u8* dst,
                                     Index row_bytes, bool blend_src_alpha) {
  for (int k = 0; k < 64; ++k) {
    if (!(mask >> k & 1u)) continue;
    u8* d = dst + (k / kBlockSize) * row_bytes + (k % kBlockSize) * 4;
    const float* c = colour + 4 * k;
    float o[4] = {c[0], c[1], c[2], c[3]};
    if (blend_src_alpha) {
      float src[4];
      for (int i = 0; i < 4; ++i) {
        const float m = c[i] < 0.f ? 0.f : c[i];
        src[i] = 1.f < m ? 1.f : m;
      }
      const float fs = src[3], fd = 1.f - src[3];
      for (int i = 0; i < 4; ++i) o[i] = src[i] * fs + float(d[i]) / 255.f * fd;
    }
    for (int i = 0; i < 4; ++i) d[i] = unorm8_branchless(o[i]);
  }
}

// A stored unorm8 byte c (one per int32 lane) as the float c / 255.f, correctly rounded: c
// times the two parts of 1/255, hi = 0x1.01p-8 (9 significant bits, so c · hi is exact) and
// lo = float(1/255.0 - hi), summed: float(c · hi + float(c · lo)). For every byte that is the
// correctly rounded quotient (the tests check all 256; a single multiply by 1/255.f misses
// 126 of them), in three float operations instead of a division.
template <class D, class VI>
HWY_INLINE hn::Vec<D> unorm8_to_float(D d, VI bytes) {
  constexpr float kHi = 0x1.01p-8f;
  constexpr float kLo = float(1.0 / 255.0 - double(kHi));
  const auto c = hn::ConvertTo(d, bytes);
  return hn::Add(hn::Mul(c, hn::Set(d, kHi)), hn::Mul(c, hn::Set(d, kLo)));
}

#if HWY_TARGET != HWY_SCALAR
// The block's colours, a vector of whole pixels (four float lanes each) at a time, to RGBA8:
// colour_at(y, x) gives the vector of pixels x .. x + px - 1 of row y.
template <class ColourAt>
HWY_INLINE void write_rows(const ColourAt& colour_at, std::uint64_t mask, u8* dst, Index row_bytes,
                           bool blend_src_alpha) {
  const hn::CappedTag<float, 4 * kBlockSize> df;
  const hn::Rebind<std::uint8_t, decltype(df)> du8;
  const hn::Rebind<std::int32_t, decltype(df)> di;
  const int n = int(hn::Lanes(df));
  const int px = n / 4;  // pixels per vector: every target but HWY_SCALAR has 4 float lanes
  const auto zero = hn::Zero(df), one = hn::Set(df, 1.f);
  for (int y = 0; y < kBlockSize; ++y) {
    const unsigned row = unsigned(mask >> (y * kBlockSize)) & 0xffu;
    if (!row) continue;
    u8* d = dst + y * row_bytes;
    for (int x = 0; x < kBlockSize; x += px) {
      const unsigned bits = (row >> x) & ((1u << px) - 1u);
      if (!bits) continue;
      auto c = colour_at(df, y, x);
      if (blend_src_alpha) {
        // math::clamp(c, 0, 1) = min(max(c, 0), 1) with max(p, q) = p < q ? q : p and
        // min(p, q) = q < p ? q : p; then src · a + dst · (1 - a), dst = stored / 255.f.
        const auto m = hn::IfThenElse(hn::Lt(c, zero), zero, c);
        const auto src = hn::IfThenElse(hn::Lt(one, m), one, m);
        const auto fs = hn::Broadcast<3>(src);
        const auto fd = hn::Sub(one, fs);
        const auto stored = unorm8_to_float(df, hn::PromoteTo(di, hn::LoadU(du8, d + x * 4)));
        c = hn::Add(hn::Mul(src, fs), hn::Mul(stored, fd));
      }
      // unorm8 is in [0, 255]: the low byte of each lane is its saturated value.
      const hn::RebindToUnsigned<decltype(di)> du32;
      const auto bytes = hn::U8FromU32(hn::BitCast(du32, unorm8(df, c)));
      if (bits == (1u << px) - 1u) {
        hn::StoreU(bytes, du8, d + x * 4);
      } else {
        alignas(64) std::uint8_t tmp[4 * kBlockSize];
        hn::Store(bytes, du8, tmp);
        for (int k = 0; k < px; ++k)
          if (bits & (1u << k)) std::memcpy(d + (x + k) * 4, tmp + k * 4, 4);
      }
    }
  }
}
#endif

void WriteBlockRgba8(const float* colour, std::uint64_t mask, u8* dst, Index row_bytes,
                     bool blend_src_alpha) {
#if HWY_TARGET == HWY_SCALAR
  // One lane is less than a pixel: the scalar loop.
  write_block_rgba8_scalar(colour, mask, dst, row_bytes, blend_src_alpha);
#else
  write_rows(
      [&](auto df, int y, int x) { return hn::LoadU(df, colour + (y * kBlockSize + x) * 4); }, mask,
      dst, row_bytes, blend_src_alpha);
#endif
}

void WriteBlockQuadsRgba8(const float* const* quad_colour, std::uint64_t mask, u8* dst,
                          Index row_bytes, bool blend_src_alpha) {
  // Pixel (x, y) is lane (x & 1) + 2 (y & 1) of slot (y / 2) · 4 + x / 2.
#if HWY_TARGET == HWY_SCALAR
  alignas(64) float colour[64 * 4];
  for (int k = 0; k < 64; ++k) {
    const int x = k % kBlockSize, y = k / kBlockSize;
    std::memcpy(colour + 4 * k, quad_colour[(y / 2) * 4 + x / 2] + 4 * ((x & 1) + 2 * (y & 1)),
                sizeof(float) * 4);
  }
  write_block_rgba8_scalar(colour, mask, dst, row_bytes, blend_src_alpha);
#else
  write_rows(
      [&](auto d, int y, int x) {
        // A quad's row is its lanes 2 (y & 1) and 2 (y & 1) + 1: eight floats in a row.
        const int slot = (y / 2) * 4 + x / 2;
        const float* c = quad_colour[slot] + 8 * (y & 1) + 4 * (x & 1);
        if constexpr (hn::MaxLanes(decltype(d)()) == 16) {
          const hn::Half<decltype(d)> dh;
          return hn::Combine(d, hn::LoadU(dh, quad_colour[slot + 1] + 8 * (y & 1)),
                             hn::LoadU(dh, c));
        } else {
          return hn::LoadU(d, c);  // 8 lanes: the two pixels of one quad row; 4: one pixel
        }
      },
      mask, dst, row_bytes, blend_src_alpha);
#endif
}

#if HWY_TARGET != HWY_SCALAR
// WriteBlockInterpolatedRgba8 one channel per vector: a vector holds one channel of up to 16
// pixels (two block rows), so no weight or alpha is spread over lanes; the four channels'
// unorm8 values are then packed into each pixel's RGBA word (R in the low byte: the bytes'
// order in memory). With kBlend the stored words are unpacked the same way and blended as
// write_rows does (SrcAlpha, OneMinusSrcAlpha, Add).
template <bool kBlend>
HWY_INLINE void write_interpolated(const BlockFragments& f, std::uint64_t mask, const float* v0,
                                   const float* d1, const float* d2, u8* dst, Index row_bytes) {
  const hn::CappedTag<float, 2 * kBlockSize> df;
  const hn::RebindToUnsigned<decltype(df)> du;
  const hn::RebindToSigned<decltype(df)> di;
  const hn::Half<decltype(du)> duh;
  const int n = int(hn::Lanes(df));  // pixels per vector: 16, 8 or 4
  hn::Vec<decltype(df)> a[4], b[4], c[4];
  for (int ch = 0; ch < 4; ++ch) {
    a[ch] = hn::Set(df, v0[ch]);
    b[ch] = hn::Set(df, d1[ch]);
    c[ch] = hn::Set(df, d2[ch]);
  }
  const auto zero = hn::Zero(df), one = hn::Set(df, 1.f);
  const auto low_byte = hn::Set(du, 0xffu);
  // The words of the n pixels at block pixel k (two rows when n is 16).
  const auto row_at = [&](int k) {
    return reinterpret_cast<std::uint32_t*>(dst + (k / kBlockSize) * row_bytes +
                                            (k % kBlockSize) * 4);
  };
  const auto load_words = [&](int k) {
    if constexpr (hn::MaxLanes(decltype(df)()) == 2 * kBlockSize)
      return hn::Combine(du, hn::LoadU(duh, row_at(k + kBlockSize)), hn::LoadU(duh, row_at(k)));
    else
      return hn::LoadU(du, row_at(k));
  };
  // Pixels `bits` of those at block pixel k, from rgba.
  const auto store = [&](auto d, hn::Vec<decltype(d)> rgba, unsigned bits, int k) {
    if (bits == (1u << hn::Lanes(d)) - 1u) {
      hn::StoreU(rgba, d, row_at(k));
    } else if (bits) {
      const std::uint8_t b8 = std::uint8_t(bits);
      hn::BlendedStore(rgba, hn::LoadMaskBits(d, &b8), d, row_at(k));
    }
  };
  for (int k = 0; k < 64; k += n) {
    const unsigned bits = unsigned(mask >> k) & ((1u << n) - 1u);
    if (!bits) continue;
    const auto p1 = hn::Load(df, f.p1 + k), p2 = hn::Load(df, f.p2 + k);
    hn::Vec<decltype(df)> v[4];
    for (int ch = 0; ch < 4; ++ch)  // v0 + p1 d1 + p2 d2, as the rasteriser interpolates
      v[ch] = hn::Add(hn::Add(a[ch], hn::Mul(p1, b[ch])), hn::Mul(p2, c[ch]));
    if constexpr (kBlend) {
      // math::clamp(v, 0, 1) = min(max(v, 0), 1), max(p, q) = p < q ? q : p, min(p, q) =
      // q < p ? q : p: x86's max(0, v) and min(1, m) (the second operand when either is NaN).
      hn::Vec<decltype(df)> src[4];
      for (int ch = 0; ch < 4; ++ch) src[ch] = hn::Min(one, hn::Max(zero, v[ch]));
      const auto fs = src[3], fd = hn::Sub(one, fs);
      const auto words = load_words(k);
      for (int ch = 0; ch < 4; ++ch) {
        const auto bytes = hn::BitCast(di, hn::And(hn::ShiftRightSame(words, 8 * ch), low_byte));
        v[ch] = hn::Add(hn::Mul(src[ch], fs), hn::Mul(unorm8_to_float(df, bytes), fd));
      }
    }
    hn::Vec<decltype(du)> u[4];
    for (int ch = 0; ch < 4; ++ch) u[ch] = hn::BitCast(du, unorm8(df, v[ch]));  // in [0, 255]
    const auto rgba = hn::Or(hn::Or(u[0], hn::ShiftLeft<8>(u[1])),
                             hn::Or(hn::ShiftLeft<16>(u[2]), hn::ShiftLeft<24>(u[3])));
    if constexpr (hn::MaxLanes(decltype(df)()) == 2 * kBlockSize) {
      store(duh, hn::LowerHalf(duh, rgba), bits & 0xffu, k);  // a block row each
      store(duh, hn::UpperHalf(duh, rgba), bits >> kBlockSize, k + kBlockSize);
    } else {
      store(du, rgba, bits, k);
    }
  }
}
#endif

void WriteBlockInterpolatedRgba8(const BlockFragments& f, std::uint64_t mask, const float* v0,
                                 const float* d1, const float* d2, u8* dst, Index row_bytes,
                                 bool blend_src_alpha) {
#if HWY_TARGET == HWY_SCALAR
  alignas(64) float colour[64 * 4];
  for (int k = 0; k < 64; ++k)
    for (int c = 0; c < 4; ++c) colour[4 * k + c] = v0[c] + f.p1[k] * d1[c] + f.p2[k] * d2[c];
  write_block_rgba8_scalar(colour, mask, dst, row_bytes, blend_src_alpha);
#else
  if (blend_src_alpha)
    write_interpolated<true>(f, mask, v0, d1, d2, dst, row_bytes);
  else
    write_interpolated<false>(f, mask, v0, d1, d2, dst, row_bytes);
#endif
}

}  // namespace vc::pipeline::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::pipeline::detail {
HWY_EXPORT(RasteriseBlock);
HWY_EXPORT(WriteBlockRgba8);
HWY_EXPORT(WriteBlockQuadsRgba8);
HWY_EXPORT(WriteBlockInterpolatedRgba8);

void rasterise_block(const BlockEdges& edges, const BlockDepthTest& depth, BlockFragments& out) {
  HWY_DYNAMIC_DISPATCH(RasteriseBlock)(edges, depth, out);
}
void write_block_rgba8(const float* colour, std::uint64_t mask, u8* dst, Index row_bytes,
                       bool blend_src_alpha) {
  HWY_DYNAMIC_DISPATCH(WriteBlockRgba8)(colour, mask, dst, row_bytes, blend_src_alpha);
}
void write_block_quads_rgba8(const float* const* quad_colour, std::uint64_t mask, u8* dst,
                             Index row_bytes, bool blend_src_alpha) {
  HWY_DYNAMIC_DISPATCH(WriteBlockQuadsRgba8)(quad_colour, mask, dst, row_bytes, blend_src_alpha);
}
void write_block_interpolated_rgba8(const BlockFragments& f, std::uint64_t mask, const float* v0,
                                    const float* d1, const float* d2, u8* dst, Index row_bytes,
                                    bool blend_src_alpha) {
  HWY_DYNAMIC_DISPATCH(WriteBlockInterpolatedRgba8)
  (f, mask, v0, d1, d2, dst, row_bytes, blend_src_alpha);
}
}  // namespace vc::pipeline::detail
#endif
