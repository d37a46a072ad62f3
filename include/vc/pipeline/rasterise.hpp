#pragma once
// Rasterisation and shading of one tile: the primitives binned into the tile, in submission
// order. Triangles are walked in 8×8 pixel blocks: a block that one edge function excludes
// entirely is rejected with three evaluations at its corners, a block inside all edges skips
// the per-pixel edge tests. Inside a block fragments go in 2×2 quads (so the fragment shader
// has derivatives); varyings are interpolated perspective-correctly:
//   with screen-space barycentrics l_i = E_i / ΣE and q_i = l_i / w_i,
//   v = v0 + p1 (v1 - v0) + p2 (v2 - v0),  p_i = q_i / (q0 + q1 + q2),
// while depth is interpolated linearly in screen space (z_window is affine there).
// When the program neither discards nor writes depth, the depth and stencil tests run before
// the fragment shader (early-z); the result is the same as testing after it.
// The fast path hands the blocks of larger triangles to the SIMD kernels of
// detail/rasterise_block.hpp (coverage, depth, early-z and the weights of 64 pixels at once,
// then the block's colour write); the scalar loops here are the reference they are held to.
//
// The template arguments fix what would otherwise be per-pixel branches: the program, the
// depth function and whether blending is on. Only the common depth functions get their own
// copy of the rasteriser (Always — also: no depth test —, Less and LessEqual); the others
// share one that reads the function from the state per fragment (kDepthFuncFromState), which
// halves the code each program instantiates.

#include <algorithm>
#include <array>
#include <cstring>

#include "vc/pipeline/detail/frame.hpp"
#include "vc/pipeline/detail/interpolate_block.hpp"
#include "vc/pipeline/detail/rasterise_block.hpp"
#include "vc/pipeline/fragment_ops.hpp"
#include "vc/pipeline/framebuffer.hpp"
#include "vc/pipeline/line_raster.hpp"
#include "vc/pipeline/program.hpp"
#include "vc/pipeline/state.hpp"

namespace vc::pipeline::detail {

struct RasterTargets {
  Index width = 0;
  Index height = 0;
  int colour_count = 0;
  ColourFormat format[kMaxColourAttachments] = {};
  u8* c8[kMaxColourAttachments] = {};
  float* c32[kMaxColourAttachments] = {};
  float* depth = nullptr;
  u8* stencil = nullptr;
  u16* overdraw = nullptr;
};

// How fragments reach the colour buffer. The two common cases get a straight-line path; each
// computes exactly the same floats as write_colour's generic code, in the same order.
enum class ColourPath {
  Generic,
  Rgba8Replace,   // one RGBA8 attachment, full colour mask, no blending
  Rgba8SrcAlpha,  // the same with blending (SrcAlpha, OneMinusSrcAlpha, Add) for rgb and alpha
};

// Chooses the colour path for a draw (state already validated).
inline ColourPath choose_colour_path(const RasterTargets& t, const DrawState& s) {
  const auto& m = s.colour_mask;
  if (t.colour_count != 1 || t.format[0] != ColourFormat::RGBA8 || !(m[0] && m[1] && m[2] && m[3]))
    return ColourPath::Generic;
  if (!s.blend.enabled) return ColourPath::Rgba8Replace;
  const BlendState& b = s.blend;
  if (b.src_rgb == BlendFactor::SrcAlpha && b.src_alpha == BlendFactor::SrcAlpha &&
      b.dst_rgb == BlendFactor::OneMinusSrcAlpha && b.dst_alpha == BlendFactor::OneMinusSrcAlpha &&
      b.equation_rgb == BlendEquation::Add && b.equation_alpha == BlendEquation::Add)
    return ColourPath::Rgba8SrcAlpha;
  return ColourPath::Generic;
}

// c / 255.f for every unorm8 value c (the destination of a blend), looked up instead of divided.
inline const std::array<float, 256> kUnorm8ToFloat = [] {
  std::array<float, 256> t{};
  for (int i = 0; i < 256; ++i) t[std::size_t(i)] = float(i) / 255.f;
  return t;
}();

// The depth-function template argument of the shared rasteriser (see above): not a GL value.
inline constexpr CompareFunc kDepthFuncFromState = static_cast<CompareFunc>(-1);

template <class P>
struct RasterJob {
  const P& program;
  const typename P::Uniforms& uniforms;
  const Frame& frame;
  const DrawState& state;
  RasterTargets targets;
  bool depth_write = false;
  bool stencil_on = false;
  float z_lo = 0.f, z_hi = 1.f;  // the depth range: fragment depth is clamped to it
  ColourPath colour_path = ColourPath::Generic;
  bool reference = false;  // draw with the scalar reference loops (tests hold the fast ones to it)
};

template <class P, CompareFunc DF, bool Blend>
class TileRasteriser {
  using V = typename P::Varyings;
  static constexpr int N = varying_floats<P>();
  static constexpr bool kEarlyZ = !P::may_discard && !P::writes_depth;
  static constexpr bool kQuadProgram = has_fragment_quad<P>();
  static constexpr bool kBatchProgram = has_fragment_quads<P>();
  static_assert(!kBatchProgram || !P::writes_depth, "fragment_quads cannot write depth");
  static constexpr int kColourVarying = colour_varying_of<P>();
  static constexpr int kBackColourVarying = back_colour_varying_of<P>();
  static_assert(kColourVarying < 0 || kColourVarying + 4 <= N, "colour_varying outside Varyings");
  static_assert(kColourVarying < 0 ? kBackColourVarying < 0
                                   : kBackColourVarying >= 0 && kBackColourVarying + 4 <= N,
                "back_colour_varying without colour_varying, or outside Varyings");
  static constexpr std::size_t kPrefetchAhead = 8;

 public:
  explicit TileRasteriser(const RasterJob<P>& job) : j_(job), t_(job.targets) {}

  void run(int tile) const {
    const Frame& f = j_.frame;
    const int tx = (tile % f.tiles_x) * kTileSize, ty = (tile / f.tiles_x) * kTileSize;
    const PixelRect tile_rect{tx, ty, tx + kTileSize - 1, ty + kTileSize - 1};
    for (const FrameChunk& c : f.chunks) {
      const auto& bin = c.bins[std::size_t(tile)];
      const float* vary = c.varyings.data();
      if (c.lines.empty() && c.points.empty() && !j_.reference) {
        // Triangles only: a primitive's id is its index in c.triangles (they are appended
        // together), so the PrimRef lookup is skipped.
        triangles_only(c, bin, tile_rect, vary);
        continue;
      }
      for (const std::uint32_t id : bin) {
        const PrimRef& p = c.prims[id];
        switch (p.kind) {
          case PrimKind::Triangle:
            if (j_.reference)
              triangle(c.triangles[p.index], tile_rect, vary);
            else
              triangle_fast(c.triangles[p.index], tile_rect, vary);
            break;
          case PrimKind::Line:
            line(c.lines[p.index], tile_rect, vary);
            break;
          case PrimKind::Point:
            point(c.points[p.index], tile_rect, vary);
            break;
        }
      }
    }
  }

 private:
  static PixelRect intersect(const PixelRect& a, const PixelRect& b) {
    return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
  }

  // The depth test's comparison of an incoming z with the stored value.
  bool depth_compare(float z, float stored) const {
    if constexpr (DF == kDepthFuncFromState)
      return compare(j_.state.depth_func, z, stored);
    else
      return compare<DF>(z, stored);
  }

  // Stencil and depth tests with their updates; true when the fragment survives.
  bool depth_stencil(Index pix, float z) const {
    const StencilState& st = j_.state.stencil;
    if (j_.stencil_on) {
      const u8 s = t_.stencil[pix];
      if (!stencil_test(st, s)) {
        t_.stencil[pix] = stencil_update(st, st.fail, s);
        return false;
      }
    }
    if constexpr (DF != CompareFunc::Always) {
      if (!depth_compare(z, t_.depth[pix])) {
        if (j_.stencil_on) t_.stencil[pix] = stencil_update(st, st.depth_fail, t_.stencil[pix]);
        return false;
      }
    }
    if (j_.depth_write) t_.depth[pix] = z;
    if (j_.stencil_on) t_.stencil[pix] = stencil_update(st, st.pass, t_.stencil[pix]);
    return true;
  }

  void write_colour(Index pix, const math::Vec4& c) const {
    const auto& mask = j_.state.colour_mask;
    const bool all = mask[0] && mask[1] && mask[2] && mask[3];
    for (int a = 0; a < t_.colour_count; ++a) {
      if (t_.format[a] == ColourFormat::RGBA8) {
        u8* d = t_.c8[a] + pix * 4;
        math::Vec4 out = c;
        if constexpr (Blend) {
          // Fixed-point buffers: the source is clamped to [0, 1] before blending (GL §17.3.6).
          const math::Vec4 src = math::clamp(c, 0.f, 1.f);
          const math::Vec4 dst{d[0] / 255.f, d[1] / 255.f, d[2] / 255.f, d[3] / 255.f};
          out = blend(j_.state.blend, src, dst);
        }
        if (all) {
          d[0] = unorm8_from_float(out.x);
          d[1] = unorm8_from_float(out.y);
          d[2] = unorm8_from_float(out.z);
          d[3] = unorm8_from_float(out.w);
        } else {
          for (int k = 0; k < 4; ++k)
            if (mask[std::size_t(k)]) d[k] = unorm8_from_float(out[k]);
        }
      } else {
        float* d = t_.c32[a] + pix * 4;
        math::Vec4 out = c;
        if constexpr (Blend) out = blend(j_.state.blend, c, math::Vec4{d[0], d[1], d[2], d[3]});
        for (int k = 0; k < 4; ++k)
          if (mask[std::size_t(k)]) d[k] = out[k];
      }
    }
  }

  // Shades lane `lane` of a quad and runs the late fragment operations.
  void shade(const V* quad, int lane, int x, int y, float z, float iw, bool front) const {
    FragmentContext<V> ctx;
    ctx.quad = quad;
    ctx.lane = lane;
    ctx.frag_coord = {float(x) + 0.5f, float(y) + 0.5f, z, iw};
    ctx.front_facing = front;
    ctx.frag_depth = z;
    math::Vec4 colour{0.f, 0.f, 0.f, 1.f};
    const bool keep = j_.program.fragment(quad[lane], ctx, j_.uniforms, colour);
    if constexpr (P::may_discard) {
      if (!keep) return;
    } else {
      (void)keep;
    }
    const Index pix = Index(y) * t_.width + x;
    if constexpr (!kEarlyZ) {
      float zf = z;
      if constexpr (P::writes_depth) zf = std::clamp(ctx.frag_depth, j_.z_lo, j_.z_hi);
      if (!depth_stencil(pix, zf)) return;
    }
    write_colour(pix, colour);
  }

  // One fragment of a line or point: the quad is four copies (derivatives are zero).
  void shade_single(const float* v, int x, int y, float z, float iw, bool front) const {
    const Index pix = Index(y) * t_.width + x;
    if (t_.overdraw) ++t_.overdraw[pix];
    if constexpr (kEarlyZ) {
      if (!depth_stencil(pix, z)) return;
    }
    V quad[4];
    if constexpr (N > 0) std::memcpy(static_cast<void*>(&quad[0]), v, sizeof(V));
    quad[1] = quad[2] = quad[3] = quad[0];
    shade(quad, 0, x, y, z, iw, front);
  }

  void triangle(const TriangleSetup& t, const PixelRect& tile, const float* vary) const {
    const PixelRect r = intersect(t.box, tile);
    if (r.empty()) return;
    const float* vv = vary + t.varyings;
    const int qx0 = r.x0 & ~1, qy0 = r.y0 & ~1;
    for (int by = qy0; by <= r.y1; by += 8)
      for (int bx = qx0; bx <= r.x1; bx += 8) {
        const int bx1 = std::min(bx + 7, r.x1), by1 = std::min(by + 7, r.y1);
        bool empty, full;
        block_test(t, bx, by, bx1, by1, empty, full);
        if (empty) continue;
        for (int qy = by; qy <= by1; qy += 2)
          for (int qx = bx; qx <= bx1; qx += 2) quad(t, vv, r, qx, qy, full);
      }
  }

  void quad(const TriangleSetup& t, const float* vv, const PixelRect& r, int qx, int qy,
            bool full) const {
    std::int64_t e[3][4];
    for (int i = 0; i < 3; ++i) {
      const std::int64_t X = qx * kSubPixel + kSubPixel / 2, Y = qy * kSubPixel + kSubPixel / 2;
      const std::int64_t e0 = t.a[i] * X + t.b[i] * Y + t.c[i];
      e[i][0] = e0;
      e[i][1] = e0 + t.a[i] * kSubPixel;
      e[i][2] = e0 + t.b[i] * kSubPixel;
      e[i][3] = e0 + (std::int64_t(t.a[i]) + t.b[i]) * kSubPixel;
    }
    unsigned mask = 0;
    for (int k = 0; k < 4; ++k) {
      const int x = qx + (k & 1), y = qy + (k >> 1);
      if (x < r.x0 || x > r.x1 || y < r.y0 || y > r.y1) continue;
      if (!full && ((e[0][k] - t.bias[0]) | (e[1][k] - t.bias[1]) | (e[2][k] - t.bias[2])) < 0)
        continue;
      mask |= 1u << k;
    }
    if (!mask) return;
    float l1[4], l2[4], z[4];
    for (int k = 0; k < 4; ++k) {
      l1[k] = float(e[1][k]) * t.inv_area;
      l2[k] = float(e[2][k]) * t.inv_area;
      z[k] = std::clamp(t.z0 + l1[k] * t.dz1 + l2[k] * t.dz2, j_.z_lo, j_.z_hi);
    }
    const Index row = Index(qy) * t_.width + qx;
    auto pix_of = [&](int k) { return row + (k >> 1) * t_.width + (k & 1); };
    if (t_.overdraw)
      for (int k = 0; k < 4; ++k)
        if (mask & (1u << k)) ++t_.overdraw[pix_of(k)];
    if constexpr (kEarlyZ) {
      for (int k = 0; k < 4; ++k)
        if ((mask & (1u << k)) && !depth_stencil(pix_of(k), z[k])) mask &= ~(1u << k);
      if (!mask) return;
    }
    V quad[4];
    float iw[4];
    for (int k = 0; k < 4; ++k) {
      const float l0 = float(e[0][k]) * t.inv_area;
      const float q0 = l0 * t.iw[0], q1 = l1[k] * t.iw[1], q2 = l2[k] * t.iw[2];
      const float s = q0 + q1 + q2;
      iw[k] = s;
      if constexpr (N > 0) {
        const float p1 = q1 / s, p2 = q2 / s;
        float out[N];
        for (int i = 0; i < N; ++i) out[i] = vv[i] + p1 * vv[N + i] + p2 * vv[2 * N + i];
        std::memcpy(static_cast<void*>(&quad[k]), out, sizeof(V));
      }
    }
    for (int k = 0; k < 4; ++k)
      if (mask & (1u << k)) shade(quad, k, qx + (k & 1), qy + (k >> 1), z[k], iw[k], t.front);
  }

  void triangles_only(const FrameChunk& c, const std::vector<std::uint32_t>& bin,
                      const PixelRect& tile, const float* vary) const {
    const TriangleSetup* tris = c.triangles.data();
    const std::size_t n = bin.size();
    for (std::size_t k = 0; k < n; ++k) {
      // Small triangles are latency-bound on fetching their set-up: ask for the set-ups a few
      // places ahead in the bin, and for the varyings of nearer ones (whose set-up is in
      // cache by then). Hints only; they change no result.
      if (k + kPrefetchAhead < n) {
        const char* ts = reinterpret_cast<const char*>(tris + bin[k + kPrefetchAhead]);
        for (std::size_t b = 0; b < sizeof(TriangleSetup); b += 64) __builtin_prefetch(ts + b);
      }
      if (k + kPrefetchAhead / 2 < n)
        __builtin_prefetch(vary + tris[bin[k + kPrefetchAhead / 2]].varyings);
      triangle_fast(tris[bin[k]], tile, vary);
    }
  }

  // ---- The fast paths. Each computes the same values as the reference code above (the same
  // float operations in the same order; integer edge values are exact in either width), so
  // the bytes are the same; tests/pipeline/fast_path_test.cpp holds them to it.

  void write_colour_fast(Index pix, const math::Vec4& c) const {
    if (j_.colour_path == ColourPath::Generic) return write_colour(pix, c);
    u8* d = t_.c8[0] + pix * 4;
    if constexpr (Blend) {
      // SrcAlpha, OneMinusSrcAlpha, Add: blend() with its factors and equation spelled out.
      const math::Vec4 src = math::clamp(c, 0.f, 1.f);
      const float fs = src.w, fd = 1.f - src.w;
      const float* u = kUnorm8ToFloat.data();
      const float o0 = src.x * fs + u[d[0]] * fd, o1 = src.y * fs + u[d[1]] * fd;
      const float o2 = src.z * fs + u[d[2]] * fd, o3 = src.w * fs + u[d[3]] * fd;
      d[0] = unorm8_branchless(o0);
      d[1] = unorm8_branchless(o1);
      d[2] = unorm8_branchless(o2);
      d[3] = unorm8_branchless(o3);
    } else {
      d[0] = unorm8_branchless(c.x);
      d[1] = unorm8_branchless(c.y);
      d[2] = unorm8_branchless(c.z);
      d[3] = unorm8_branchless(c.w);
    }
  }

  // depth_stencil without a stencil buffer in use.
  bool depth_only(Index pix, float z) const {
    if constexpr (DF != CompareFunc::Always) {
      if (!depth_compare(z, t_.depth[pix])) return false;
    }
    if (j_.depth_write) t_.depth[pix] = z;
    return true;
  }

  // The fragment shader of lane `lane` of a quad and the late depth and stencil tests; true
  // (with the colour) when the fragment survives.
  bool run_fragment(const V* quad, int lane, int x, int y, float z, float iw, bool front,
                    math::Vec4& colour) const {
    FragmentContext<V> ctx;
    ctx.quad = quad;
    ctx.lane = lane;
    ctx.frag_coord = {float(x) + 0.5f, float(y) + 0.5f, z, iw};
    ctx.front_facing = front;
    ctx.frag_depth = z;
    colour = {0.f, 0.f, 0.f, 1.f};
    const bool keep = j_.program.fragment(quad[lane], ctx, j_.uniforms, colour);
    if constexpr (P::may_discard) {
      if (!keep) return false;
    } else {
      (void)keep;
    }
    if constexpr (!kEarlyZ) {
      float zf = z;
      if constexpr (P::writes_depth) zf = std::clamp(ctx.frag_depth, j_.z_lo, j_.z_hi);
      if (!depth_stencil(Index(y) * t_.width + x, zf)) return false;
    }
    return true;
  }

  // The covered lanes of the quad at (x, y) through a quad program's fragment_quad() and the
  // late depth and stencil tests; returns the lanes that survive, with their colours.
  unsigned run_quad(const V* quad, unsigned covered, int x, int y, const float* z, const float* iw,
                    bool front, math::Vec4 (&colour)[4]) const {
    static_assert(kQuadProgram);
    QuadContext<V> ctx;
    ctx.quad = quad;
    ctx.covered = covered;
    ctx.x = x;
    ctx.y = y;
    ctx.front_facing = front;
    for (int k = 0; k < 4; ++k) {
      ctx.z[k] = ctx.frag_depth[k] = z[k];
      ctx.iw[k] = iw[k];
      colour[k] = {0.f, 0.f, 0.f, 1.f};
    }
    const unsigned kept = j_.program.fragment_quad(ctx, j_.uniforms, colour);
    unsigned alive = P::may_discard ? kept & covered : covered;
    if constexpr (!kEarlyZ) {
      for (int k = 0; k < 4; ++k) {
        if (!(alive & (1u << k))) continue;
        float zf = z[k];
        if constexpr (P::writes_depth) zf = std::clamp(ctx.frag_depth[k], j_.z_lo, j_.z_hi);
        if (!depth_stencil(Index(y + (k >> 1)) * t_.width + x + (k & 1), zf)) alive &= ~(1u << k);
      }
    }
    return alive;
  }

  // The late depth and stencil tests of a quad's lanes in `alive` (a program that does not
  // write depth); returns the lanes that pass.
  unsigned late_tests(unsigned alive, int x, int y, const float* z, int z_stride) const {
    if constexpr (!kEarlyZ) {
      for (int k = 0; k < 4; ++k)
        if ((alive & (1u << k)) && !depth_stencil(Index(y + (k >> 1)) * t_.width + x + (k & 1),
                                                  z[(k & 1) + (k >> 1) * z_stride]))
          alive &= ~(1u << k);
    }
    return alive;
  }

  // The varyings of a quad's four lanes, at perspective weights (p1[k], p2[k]) of the plane
  // vv (per float: its value at vertex 0, then its steps along p1 and p2), as four V at out.
  static void interpolate_quad(const float* vv, const float (&p1)[4], const float (&p2)[4],
                               void* out) {
    if constexpr (N > 0) {
      float o[4][N];
      for (int k = 0; k < 4; ++k)
        for (int i = 0; i < N; ++i) o[k][i] = vv[i] + p1[k] * vv[N + i] + p2[k] * vv[2 * N + i];
      std::memcpy(out, o, sizeof(o));
    }
  }
  // Likewise for the quad of a SIMD block whose lane 0 is block pixel `base`.
  static void interpolate_block_quad(const float* vv, const BlockFragments& f, int base,
                                     void* out) {
    const float p1[4] = {f.p1[base], f.p1[base + 1], f.p1[base + 8], f.p1[base + 9]};
    const float p2[4] = {f.p2[base], f.p2[base + 1], f.p2[base + 8], f.p2[base + 9]};
    interpolate_quad(vv, p1, p2, out);
  }

  // One quad through a batch program's fragment_quads() as a batch of one, then the late
  // tests; returns the lanes that survive, with their colours.
  unsigned run_quad_batch(const V (&quad)[4], unsigned covered, int x, int y, const float* z,
                          const float* iw, bool front, math::Vec4 (&colour)[4]) const {
    static_assert(kBatchProgram);
    float bz[kBlockSize + 2], biw[kBlockSize + 2];  // the lanes at block pixels 0, 1, 8, 9
    bz[0] = z[0], bz[1] = z[1], bz[kBlockSize] = z[2], bz[kBlockSize + 1] = z[3];
    biw[0] = iw[0], biw[1] = iw[1], biw[kBlockSize] = iw[2], biw[kBlockSize + 1] = iw[3];
    QuadBatch<V> b;
    b.count = 1;
    b.front_facing = front;
    b.quad = &quad;
    b.covered[0] = covered;
    b.colour = &colour;
    b.kept[0] = 0xfu;
    b.block_x = x;
    b.block_y = y;
    b.base[0] = 0;
    b.block_z = bz;
    b.block_iw = biw;
    for (math::Vec4& c : colour) c = {0.f, 0.f, 0.f, 1.f};
    j_.program.fragment_quads(b, j_.uniforms);
    const unsigned alive = P::may_discard ? b.kept[0] & covered : covered;
    return late_tests(alive, x, y, z, 2);
  }

  // Edge values in 32 bits. The loops evaluate E_i only at pixel centres within one pixel of
  // the triangle's pixel box, so within W + 256 (x) and H + 256 (y) of every vertex, with W × H
  // the fixed-point box of the vertices. With E_i(P) = dx (P.y - A.y) - dy (P.x - A.x) for a
  // vertex A of the edge and |dx| <= W, |dy| <= H:
  //   |E_i(P)| <= W (H + 256) + H (W + 256) = 2 W H + 256 (W + H),
  // and the per-pixel steps are |a|·256 <= 256 H, |b|·256 <= 256 W. When
  // 2 W H + 512 (W + H) < 2^30 every value and step fits in int32 with room to spare; larger
  // triangles use int64 (the same loops).
  static bool edges_fit_int32(const TriangleSetup& t) { return t.small; }

  void triangle_fast(const TriangleSetup& t, const PixelRect& tile, const float* vary) const {
    const PixelRect r = intersect(t.box, tile);
    if (r.empty()) return;
    if (edges_fit_int32(t))
      triangle_blocks<std::int32_t>(t, r, vary + t.varyings);
    else
      triangle_blocks<std::int64_t>(t, r, vary + t.varyings);
  }

  template <class I>
  struct QuadSteps {
    I step_x[3], step_y[3], bias[3];
    explicit QuadSteps(const TriangleSetup& t) {
      for (int i = 0; i < 3; ++i) {
        step_x[i] = I(t.a[i] * kSubPixel);
        step_y[i] = I(t.b[i] * kSubPixel);
        bias[i] = I(t.bias[i]);
      }
    }
  };

  // The 8×8 block test: whether the block [bx, bx1] × [by, by1] is outside one edge (empty) or
  // inside all three (full), from the corners nearest to and farthest from each edge.
  static void block_test(const TriangleSetup& t, int bx, int by, int bx1, int by1, bool& empty,
                         bool& full) {
    empty = false;
    full = true;
    for (int i = 0; i < 3 && !empty; ++i) {
      const std::int64_t hx = (t.a[i] >= 0 ? bx1 : bx) * kSubPixel + kSubPixel / 2;
      const std::int64_t hy = (t.b[i] >= 0 ? by1 : by) * kSubPixel + kSubPixel / 2;
      const std::int64_t lx = (t.a[i] >= 0 ? bx : bx1) * kSubPixel + kSubPixel / 2;
      const std::int64_t ly = (t.b[i] >= 0 ? by : by1) * kSubPixel + kSubPixel / 2;
      if (t.a[i] * hx + t.b[i] * hy + t.c[i] - t.bias[i] < 0) empty = true;
      if (t.a[i] * lx + t.b[i] * ly + t.c[i] - t.bias[i] < 0) full = false;
    }
  }

  // One 2×2 quad at (qx, qy): its coverage within r, then shading.
  template <class I>
  void quad_at(const TriangleSetup& t, const float* vv, const PixelRect& r, int qx, int qy,
               bool full, const QuadSteps<I>& q) const {
    I e[3][4];
    const std::int64_t X = qx * kSubPixel + kSubPixel / 2, Y = qy * kSubPixel + kSubPixel / 2;
    for (int i = 0; i < 3; ++i) {
      const I e0 = I(t.a[i] * X + t.b[i] * Y + t.c[i]);
      e[i][0] = e0;
      e[i][1] = e0 + q.step_x[i];
      e[i][2] = e0 + q.step_y[i];
      e[i][3] = e0 + q.step_x[i] + q.step_y[i];
    }
    unsigned mask = 0;
    for (int k = 0; k < 4; ++k) {
      const int x = qx + (k & 1), y = qy + (k >> 1);
      const bool in_rect = x >= r.x0 && x <= r.x1 && y >= r.y0 && y <= r.y1;
      const bool in_tri =
          full || ((e[0][k] - q.bias[0]) | (e[1][k] - q.bias[1]) | (e[2][k] - q.bias[2])) >= 0;
      mask |= unsigned(in_rect && in_tri) << k;
    }
    if (mask) quad_fast<I>(t, vv, qx, qy, e, mask);
  }

  template <class I>
  void triangle_blocks(const TriangleSetup& t, const PixelRect& r, const float* vv) const {
    const int qx0 = r.x0 & ~1, qy0 = r.y0 & ~1;
    const QuadSteps<I> q(t);
    // A box within one block (most triangles of a dense mesh) skips the block test: it could
    // only reject a block the quads' own edge tests find empty anyway, or mark it full.
    if (r.x1 - qx0 < 8 && r.y1 - qy0 < 8) {
      for (int qy = qy0; qy <= r.y1; qy += 2)
        for (int qx = qx0; qx <= r.x1; qx += 2) quad_at<I>(t, vv, r, qx, qy, false, q);
      return;
    }
    // Larger triangles go in blocks aligned to 8 pixels, which lie inside the tile (64 is a
    // multiple of 8); a block inside the framebuffer is rasterised in SIMD, one that crosses
    // its right or top edge (whose rows would run into other tiles' pixels) in quads.
    const bool simd = !t_.overdraw;
    for (int by = r.y0 & ~7; by <= r.y1; by += 8)
      for (int bx = r.x0 & ~7; bx <= r.x1; bx += 8) {
        const PixelRect live{std::max(bx, r.x0), std::max(by, r.y0), std::min(bx + 7, r.x1),
                             std::min(by + 7, r.y1)};
        bool empty, full;
        block_test(t, live.x0, live.y0, live.x1, live.y1, empty, full);
        if (empty) continue;
        if (simd && bx + 7 < t_.width && by + 7 < t_.height) {
          simd_block(t, vv, bx, by, live, full);
          continue;
        }
        for (int qy = live.y0 & ~1; qy <= live.y1; qy += 2)
          for (int qx = live.x0 & ~1; qx <= live.x1; qx += 2)
            quad_at<I>(t, vv, live, qx, qy, full, q);
      }
  }

  // A surviving fragment of a SIMD block: its colour into the block's array for the batched
  // RGBA8 write, or written now on the generic path.
  void keep_colour(int lane, const math::Vec4& colour, Index origin, float* colours,
                   std::uint64_t& written) const {
    if (j_.colour_path != ColourPath::Generic) {
      std::memcpy(colours + 4 * lane, &colour, sizeof(float) * 4);
      written |= std::uint64_t(1) << lane;
    } else {
      write_colour(origin + (lane >> 3) * t_.width + (lane & 7), colour);
    }
  }

  // One 8×8 block at (bx, by) through the SIMD kernels of rasterise_block.hpp; `live` is the
  // part of the block inside the triangle's box and the tile, `full` when block_test found it
  // inside all three edges.
  void simd_block(const TriangleSetup& t, const float* vv, int bx, int by, const PixelRect& live,
                  bool full) const {
    BlockEdges be;
    const std::int64_t X = bx * kSubPixel + kSubPixel / 2, Y = by * kSubPixel + kSubPixel / 2;
    for (int i = 0; i < 3; ++i) {
      be.e[i] = double(t.a[i] * X + t.b[i] * Y + t.c[i]);
      be.step_x[i] = double(t.a[i] * kSubPixel);
      be.step_y[i] = double(t.b[i] * kSubPixel);
      be.bias[i] = double(t.bias[i]);
      be.iw[i] = t.iw[i];
    }
    be.x_lo = live.x0 - bx;
    be.x_hi = live.x1 - bx;
    be.y_lo = live.y0 - by;
    be.y_hi = live.y1 - by;
    be.inside = full;
    be.inv_area = t.inv_area;
    be.z0 = t.z0;
    be.dz1 = t.dz1;
    be.dz2 = t.dz2;
    be.z_lo = j_.z_lo;
    be.z_hi = j_.z_hi;
    const Index origin = Index(by) * t_.width + bx;
    BlockDepthTest dt;
    if constexpr (kEarlyZ) {
      if (!j_.stencil_on && (DF != CompareFunc::Always || j_.depth_write)) {
        dt.depth = t_.depth + origin;
        dt.stride = t_.width;
        dt.func = DF == kDepthFuncFromState ? j_.state.depth_func : DF;
        dt.write = j_.depth_write;
      }
    }
    BlockFragments f;
    rasterise_block(be, dt, f);
    std::uint64_t mask = f.mask;
    if constexpr (kEarlyZ) {
      if (j_.stencil_on)
        for (int k = 0; k < 64; ++k)
          if ((mask >> k & 1u) && !depth_stencil(origin + (k >> 3) * t_.width + (k & 7), f.z[k]))
            mask &= ~(std::uint64_t(1) << k);
    }
    if (!mask) return;
    const bool batch_colour = j_.colour_path != ColourPath::Generic;
    if constexpr (kEarlyZ && kColourVarying >= 0) {
      // The colour is a varying: interpolated and written in SIMD, helper pixels included
      // (computed, not written), without fragment().
      if (batch_colour) {
        const float* c = vv + (t.front ? kColourVarying : kBackColourVarying);
        write_block_interpolated_rgba8(f, mask, c, c + N, c + 2 * N, t_.c8[0] + origin * 4,
                                       t_.width * 4, j_.colour_path == ColourPath::Rgba8SrcAlpha);
        return;
      }
    }
    alignas(64) float colours[64 * 4];
    std::uint64_t written = 0;
    if constexpr (kBatchProgram) {
      if (shade_block_batch(t, vv, bx, by, f, mask, colours, written)) return;
    } else {
      for (int qy = 0; qy < 4; ++qy)
        for (int qx = 0; qx < 4; ++qx) {
          const int base = qy * 16 + qx * 2;
          const int lane_of[4] = {base, base + 1, base + 8, base + 9};
          const unsigned qm = unsigned(mask >> base & 3u) | unsigned(mask >> (base + 8) & 3u) << 2;
          if (!qm) continue;
          V quad[4];
          interpolate_block_quad(vv, f, base, quad);
          if constexpr (kQuadProgram) {
            float z[4], iw[4];
            for (int k = 0; k < 4; ++k) {
              z[k] = f.z[lane_of[k]];
              iw[k] = f.iw[lane_of[k]];
            }
            math::Vec4 colour[4];  // run_quad sets all four
            const unsigned alive =
                run_quad(quad, qm, bx + 2 * qx, by + 2 * qy, z, iw, t.front, colour);
            if (kEarlyZ && batch_colour) {
              // Early depth means no discard and no late test: every covered lane survives, so both
              // rows of the quad go in whole, and the block's coverage mask is what gets written.
              std::memcpy(colours + 4 * base, &colour[0], sizeof(float) * 8);
              std::memcpy(colours + 4 * (base + 8), &colour[2], sizeof(float) * 8);
              continue;
            }
            for (int k = 0; k < 4; ++k)
              if (alive & (1u << k)) keep_colour(lane_of[k], colour[k], origin, colours, written);
          } else if (kEarlyZ && batch_colour) {
            // Nothing discards and nothing is tested after shading: all four lanes are shaded
            // (the uncovered ones as GL's helper invocations, their colours never written), so
            // the quad's two rows go in whole without a branch per lane.
            const int x = bx + 2 * qx, y = by + 2 * qy;
            for (int k = 0; k < 4; ++k) {
              math::Vec4 colour;
              run_fragment(quad, k, x + (k & 1), y + (k >> 1), f.z[lane_of[k]], f.iw[lane_of[k]],
                           t.front, colour);
              std::memcpy(colours + 4 * lane_of[k], &colour, sizeof(colour));
            }
          } else {
            // One fragment at a time, straight into the block (measured: a per-lane program
            // through run_quad's colour array is a few per cent slower on dense meshes).
            for (int k = 0; k < 4; ++k) {
              if (!(qm & (1u << k))) continue;
              const int lane = lane_of[k];
              const int x = bx + (lane & 7), y = by + (lane >> 3);
              math::Vec4 colour;
              if (run_fragment(quad, k, x, y, f.z[lane], f.iw[lane], t.front, colour))
                keep_colour(lane, colour, origin, colours, written);
            }
          }
        }
    }
    if (kEarlyZ && batch_colour) written = mask;
    if (written)
      write_block_rgba8(colours, written, t_.c8[0] + origin * 4, t_.width * 4,
                        j_.colour_path == ColourPath::Rgba8SrcAlpha);
  }

  // The live quads of a SIMD block through a batch program's fragment_quads() in one call,
  // then as simd_block's per-quad loop: late tests, and the colours into the block's array
  // (or written now on the generic path, or the whole block written from the batch).
  // Returns true when it wrote the block's colours itself.
  bool shade_block_batch(const TriangleSetup& t, const float* vv, int bx, int by,
                         const BlockFragments& f, std::uint64_t mask, float* colours,
                         std::uint64_t& written) const {
    constexpr int kMax = QuadBatch<V>::kMaxQuads;
    QuadBatch<V> b;
    // The varyings are built as floats and become V objects by the copy (V is trivially
    // copyable), which spares zero-initialising 64 V.
    alignas(64) float storage[kMax * 4 * (N > 0 ? N : 1)];
    int n = 0;
    unsigned slots = 0;  // bit qy · 4 + qx: the quad is live
    for (int qy = 0; qy < 4; ++qy)
      for (int qx = 0; qx < 4; ++qx) {
        const int base = qy * 16 + qx * 2;
        const unsigned qm = unsigned(mask >> base & 3u) | unsigned(mask >> (base + 8) & 3u) << 2;
        if (!qm) continue;
        slots |= 1u << (qy * 4 + qx);
        b.covered[n] = qm;
        b.base[n] = static_cast<unsigned char>(base);
        b.kept[n] = 0xfu;
        ++n;
      }
    // All live quads' varyings in one SIMD pass (interpolate_quad's operations, lane-wise).
    if constexpr (N > 0) interpolate_block_quads(vv, N, f, slots, storage);
    // The colours likewise: the quads in use are preset, the rest never touched (a Vec4 array
    // would zero all 64 first).
    alignas(64) unsigned char colour_storage[kMax * 4 * sizeof(math::Vec4)];
    auto* colour = reinterpret_cast<math::Vec4(*)[4]>(colour_storage);
    for (int q = 0; q < n; ++q)
      for (math::Vec4& c : colour[q]) c = {0.f, 0.f, 0.f, 1.f};
    b.count = n;
    b.front_facing = t.front;
    b.quad = reinterpret_cast<const V(*)[4]>(storage);
    b.colour = colour;
    b.block_x = bx;
    b.block_y = by;
    b.block_z = f.z;
    b.block_iw = f.iw;
    j_.program.fragment_quads(b, j_.uniforms);
    const bool batch_colour = j_.colour_path != ColourPath::Generic;
    const Index origin = Index(by) * t_.width + bx;
    if (kEarlyZ && batch_colour) {
      // As simd_block's quad programs, every covered lane survives: the block's coverage is
      // written, straight from the batch's colours (slots without a quad read quad 0's).
      const float* quad_colour[kMax];
      for (const float*& c : quad_colour) c = &colour[0][0].x;
      for (int q = 0; q < n; ++q)
        quad_colour[(b.base[q] >> 4) * 4 + (b.base[q] & 7) / 2] = &colour[q][0].x;
      write_block_quads_rgba8(quad_colour, mask, t_.c8[0] + origin * 4, t_.width * 4,
                              j_.colour_path == ColourPath::Rgba8SrcAlpha);
      return true;
    }
    for (int q = 0; q < n; ++q) {
      const int base = b.base[q];
      unsigned alive = P::may_discard ? b.kept[q] & b.covered[q] : b.covered[q];
      alive = late_tests(alive, bx + (base & 7), by + (base >> 3), f.z + base, kBlockSize);
      for (int k = 0; k < 4; ++k)
        if (alive & (1u << k))
          keep_colour(base + (k & 1) + (k >> 1) * kBlockSize, colour[q][k], origin, colours,
                      written);
    }
    return false;
  }

  template <class I>
  void quad_fast(const TriangleSetup& t, const float* vv, int qx, int qy, const I (&e)[3][4],
                 unsigned mask) const {
    float l0[4], l1[4], l2[4], z[4];
    for (int k = 0; k < 4; ++k) {
      l0[k] = float(e[0][k]) * t.inv_area;
      l1[k] = float(e[1][k]) * t.inv_area;
      l2[k] = float(e[2][k]) * t.inv_area;
      z[k] = std::clamp(t.z0 + l1[k] * t.dz1 + l2[k] * t.dz2, j_.z_lo, j_.z_hi);
    }
    const Index row = Index(qy) * t_.width + qx;
    auto pix_of = [&](int k) { return row + (k >> 1) * t_.width + (k & 1); };
    if (t_.overdraw)
      for (int k = 0; k < 4; ++k)
        if (mask & (1u << k)) ++t_.overdraw[pix_of(k)];
    if constexpr (kEarlyZ) {
      if (j_.stencil_on) {
        for (int k = 0; k < 4; ++k)
          if ((mask & (1u << k)) && !depth_stencil(pix_of(k), z[k])) mask &= ~(1u << k);
      } else {
        for (int k = 0; k < 4; ++k)
          if ((mask & (1u << k)) && !depth_only(pix_of(k), z[k])) mask &= ~(1u << k);
      }
      if (!mask) return;
    }
    V quad[4];
    float iw[4], p1[4], p2[4];
    for (int k = 0; k < 4; ++k) {
      const float q0 = l0[k] * t.iw[0], q1 = l1[k] * t.iw[1], q2 = l2[k] * t.iw[2];
      const float s = q0 + q1 + q2;
      iw[k] = s;
      p1[k] = q1 / s;
      p2[k] = q2 / s;
    }
    interpolate_quad(vv, p1, p2, quad);
    if constexpr (kQuadProgram || kBatchProgram) {
      math::Vec4 colour[4];
      unsigned alive;
      if constexpr (kQuadProgram)
        alive = run_quad(quad, mask, qx, qy, z, iw, t.front, colour);
      else
        alive = run_quad_batch(quad, mask, qx, qy, z, iw, t.front, colour);
      for (int k = 0; k < 4; ++k)
        if (alive & (1u << k)) write_colour_fast(pix_of(k), colour[k]);
    } else {
      for (int k = 0; k < 4; ++k) {
        math::Vec4 colour;
        if ((mask & (1u << k)) &&
            run_fragment(quad, k, qx + (k & 1), qy + (k >> 1), z[k], iw[k], t.front, colour))
          write_colour_fast(pix_of(k), colour);
      }
    }
  }

  void line(const LineSetup& l, const PixelRect& tile, const float* vary) const {
    const PixelRect r = intersect(l.box, tile);
    if (r.empty()) return;
    const float* vv = vary + l.varyings;
    float v[N > 0 ? N : 1];
    gl_line(l.x0, l.y0, l.x1, l.y1, l.width, r.x0, r.x1, r.y0, r.y1, [&](int x, int y, float t) {
      const float z = std::clamp(l.z0 + t * (l.z1 - l.z0), j_.z_lo, j_.z_hi);
      const float iw = l.iw0 + t * (l.iw1 - l.iw0);
      const float p = t * l.iw1 / iw;  // perspective-correct parameter
      for (int i = 0; i < N; ++i) v[i] = vv[i] + p * vv[N + i];
      shade_single(v, x, y, z, iw, true);
    });
  }

  void point(const PointSetup& p, const PixelRect& tile, const float* vary) const {
    const PixelRect r = intersect(p.box, tile);
    const float* vv = vary + p.varyings;
    const float z = std::clamp(p.z, j_.z_lo, j_.z_hi);
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x = r.x0; x <= r.x1; ++x) shade_single(vv, x, y, z, p.iw, true);
  }

  const RasterJob<P>& j_;
  const RasterTargets& t_;
};

}  // namespace vc::pipeline::detail
