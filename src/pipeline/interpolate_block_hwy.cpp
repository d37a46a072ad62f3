// SIMD interpolation of a block's quad varyings (see vc/pipeline/detail/interpolate_block.hpp),
// compiled for every Highway target and chosen at run time. A row of four quad slots is 16
// fragments: their weights are put in quad order (lane 4j + k = lane k of slot j), each float
// of the varyings is interpolated for the 16 at once, and the results are stored as the
// program's Varyings structs (interleaved) for the live slots.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "interpolate_block_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <cstring>

#include "vc/pipeline/detail/interpolate_block.hpp"
#include "vc/pipeline/program.hpp"

// The tables of the kernels below (one copy for every target).
#ifndef VC_PIPELINE_INTERPOLATE_BLOCK_AOS_PATTERN
#define VC_PIPELINE_INTERPOLATE_BLOCK_AOS_PATTERN
namespace vc::pipeline::detail {
// Lane 4j + k of a slot row: block pixel (2j + (k & 1), k >> 1) of the row's two pixel rows.
alignas(64) constexpr std::int32_t kQuadOrder[16] = {0, 1, 8,  9,  2, 3, 10, 11,
                                                     4, 5, 12, 13, 6, 7, 14, 15};
struct AosPattern {
  // For floats = n, vector j (j < n): lane e of float_of[n][j] is i, of pixel_of[n][j] the
  // block-row pixel (0..15, rows 2r and 2r + 1) of fragment l.
  std::uint8_t float_of[17][16][16];
  std::uint8_t pixel_of[17][16][16];
};
constexpr AosPattern make_aos_pattern() {
  AosPattern t{};
  for (int n = 1; n <= 16; ++n)
    for (int j = 0; j < n; ++j)
      for (int e = 0; e < 16; ++e) {
        const int p = 16 * j + e;
        t.float_of[n][j][e] = std::uint8_t(p % n);
        t.pixel_of[n][j][e] = std::uint8_t(kQuadOrder[p / n]);
      }
  return t;
}
alignas(64) constexpr AosPattern kAos = make_aos_pattern();
}  // namespace vc::pipeline::detail
#endif

HWY_BEFORE_NAMESPACE();
namespace vc::pipeline::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The 16 weights of pixel rows 2r and 2r + 1 (at w) in quad order, into q.
template <class D>
HWY_INLINE void quad_order(D d, const float* w, float* q) {
  if constexpr (hn::MaxLanes(D()) == 16) {
    hn::Store(hn::TableLookupLanes(hn::Load(d, w), hn::SetTableIndices(d, kQuadOrder)), d, q);
  } else {
    for (int l = 0; l < 16; ++l) q[l] = w[kQuadOrder[l]];
  }
}

// For float vectors of 16 lanes and Varyings of at most 16 floats: the output written in its
// own (interleaved) order, vector by vector, with no transposition. Vector j of a slot row
// holds floats 16 j .. 16 j + 15 of the row's 16 Varyings: element e is float i = (16 j + e) %
// floats of fragment l = (16 j + e) / floats. Its value v0[i] + p1[l] d1[i] + p2[l] d2[i] is
// formed lane-wise from permuted copies of the plane (v0, d1, d2 gathered by i) and of the
// row's weights (gathered by the pixel of fragment l), the same operations as the scalar
// interpolation.

template <class D>
HWY_INLINE void interpolate_row_aos(D d, const float* vv, int nf, const float* w1row,
                                    const float* w2row, float* dst) {
  const hn::Rebind<std::uint8_t, D> du8;
  const hn::RebindToSigned<D> di;
  alignas(64) float plane[3][16] = {};
  for (int k = 0; k < 3; ++k) std::memcpy(plane[k], vv + k * nf, sizeof(float) * std::size_t(nf));
  const auto v0 = hn::Load(d, plane[0]), d1 = hn::Load(d, plane[1]), d2 = hn::Load(d, plane[2]);
  const auto w1 = hn::Load(d, w1row), w2 = hn::Load(d, w2row);
  for (int j = 0; j < nf; ++j) {
    const auto fi = hn::IndicesFromVec(d, hn::PromoteTo(di, hn::LoadU(du8, kAos.float_of[nf][j])));
    const auto pi = hn::IndicesFromVec(d, hn::PromoteTo(di, hn::LoadU(du8, kAos.pixel_of[nf][j])));
    const auto a = hn::TableLookupLanes(v0, fi), b = hn::TableLookupLanes(d1, fi),
               c = hn::TableLookupLanes(d2, fi);
    const auto p1 = hn::TableLookupLanes(w1, pi), p2 = hn::TableLookupLanes(w2, pi);
    hn::StoreU(hn::Add(hn::Add(a, hn::Mul(p1, b)), hn::Mul(p2, c)), d, dst + 16 * j);
  }
}

void InterpolateBlockQuads(const float* vv, int floats, const BlockFragments& f, unsigned quads,
                           float* out) {
  const hn::CappedTag<float, 16> d;
  const int lanes = int(hn::Lanes(d));
  const int nf = floats;
  alignas(64) float p1[16], p2[16];
  alignas(64) float soa[kMaxVaryingFloats * 16];  // float i of fragment l at soa[16 i + l]
  alignas(64) float aos[kMaxVaryingFloats * 16];  // a partial row's four slots, then compacted
  int n = 0;                                      // quads written
  for (int r = 0; r < 4; ++r) {
    const unsigned live = quads >> (4 * r) & 0xfu;
    if (!live) continue;
    // A whole row goes straight to its place; a partial one through aos.
    float* dst = live == 0xfu ? out + std::ptrdiff_t(n) * 4 * nf : aos;
    bool done = false;
    if constexpr (hn::MaxLanes(d) == 16) {
      if (nf != 2 && nf <= 16) {
        interpolate_row_aos(d, vv, nf, f.p1 + 16 * r, f.p2 + 16 * r, dst);
        done = true;
      }
    }
    if (!done) {
      quad_order(d, f.p1 + 16 * r, p1);
      quad_order(d, f.p2 + 16 * r, p2);
      for (int l = 0; l < 16; l += lanes) {
        const auto w1 = hn::Load(d, p1 + l), w2 = hn::Load(d, p2 + l);
        const auto value = [&](int i) {
          return hn::Add(hn::Add(hn::Set(d, vv[i]), hn::Mul(w1, hn::Set(d, vv[nf + i]))),
                         hn::Mul(w2, hn::Set(d, vv[2 * nf + i])));
        };
        if (nf == 2) {
          hn::StoreInterleaved2(value(0), value(1), d, dst + 2 * l);
        } else {
          for (int i = 0; i < nf; ++i) hn::Store(value(i), d, soa + 16 * i + l);
        }
      }
      if (nf != 2)
        for (int l = 0; l < 16; ++l)
          for (int i = 0; i < nf; ++i) dst[l * nf + i] = soa[16 * i + l];
    }
    if (live == 0xfu) {
      n += 4;
      continue;
    }
    for (int j = 0; j < 4; ++j)
      if (live >> j & 1u) {
        std::memcpy(out + std::ptrdiff_t(n) * 4 * nf, aos + j * 4 * nf,
                    sizeof(float) * 4 * std::size_t(nf));
        ++n;
      }
  }
}

}  // namespace vc::pipeline::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::pipeline::detail {
HWY_EXPORT(InterpolateBlockQuads);

void interpolate_block_quads(const float* vv, int floats, const BlockFragments& f, unsigned quads,
                             float* out) {
  HWY_DYNAMIC_DISPATCH(InterpolateBlockQuads)(vv, floats, f, quads, out);
}
}  // namespace vc::pipeline::detail
#endif
