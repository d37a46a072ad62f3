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
//
// The template arguments fix what would otherwise be per-pixel branches: the program, the
// depth function and whether blending is on.

#include <algorithm>
#include <cstring>

#include "vc/pipeline/detail/frame.hpp"
#include "vc/pipeline/fragment_ops.hpp"
#include "vc/pipeline/framebuffer.hpp"
#include "vc/pipeline/line_raster.hpp"
#include "vc/pipeline/program.hpp"
#include "vc/pipeline/state.hpp"

namespace vc::pipeline::detail {

struct RasterTargets {
  Index width = 0;
  int colour_count = 0;
  ColourFormat format[kMaxColourAttachments] = {};
  u8* c8[kMaxColourAttachments] = {};
  float* c32[kMaxColourAttachments] = {};
  float* depth = nullptr;
  u8* stencil = nullptr;
  u16* overdraw = nullptr;
};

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
};

template <class P, CompareFunc DF, bool Blend>
class TileRasteriser {
  using V = typename P::Varyings;
  static constexpr int N = varying_floats<P>();
  static constexpr bool kEarlyZ = !P::may_discard && !P::writes_depth;

 public:
  explicit TileRasteriser(const RasterJob<P>& job) : j_(job), t_(job.targets) {}

  void run(int tile) const {
    const Frame& f = j_.frame;
    const auto& bin = f.bins[std::size_t(tile)];
    if (bin.empty()) return;
    const int tx = (tile % f.tiles_x) * kTileSize, ty = (tile / f.tiles_x) * kTileSize;
    const PixelRect tile_rect{tx, ty, tx + kTileSize - 1, ty + kTileSize - 1};
    for (std::uint32_t id : bin) {
      const PrimRef& p = f.prims[id];
      switch (p.kind) {
        case PrimKind::Triangle:
          triangle(f.triangles[p.index], tile_rect);
          break;
        case PrimKind::Line:
          line(f.lines[p.index], tile_rect);
          break;
        case PrimKind::Point:
          point(f.points[p.index], tile_rect);
          break;
      }
    }
  }

 private:
  static PixelRect intersect(const PixelRect& a, const PixelRect& b) {
    return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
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
      if (!compare<DF>(z, t_.depth[pix])) {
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

  void triangle(const TriangleSetup& t, const PixelRect& tile) const {
    const PixelRect r = intersect(t.box, tile);
    if (r.empty()) return;
    const float* vv = j_.frame.varyings.data() + t.varyings;
    const int qx0 = r.x0 & ~1, qy0 = r.y0 & ~1;
    for (int by = qy0; by <= r.y1; by += 8)
      for (int bx = qx0; bx <= r.x1; bx += 8) {
        const int bx1 = std::min(bx + 7, r.x1), by1 = std::min(by + 7, r.y1);
        bool full = true;
        bool empty = false;
        for (int i = 0; i < 3 && !empty; ++i) {
          const std::int64_t hx = (t.a[i] >= 0 ? bx1 : bx) * kSubPixel + kSubPixel / 2;
          const std::int64_t hy = (t.b[i] >= 0 ? by1 : by) * kSubPixel + kSubPixel / 2;
          const std::int64_t lx = (t.a[i] >= 0 ? bx : bx1) * kSubPixel + kSubPixel / 2;
          const std::int64_t ly = (t.b[i] >= 0 ? by : by1) * kSubPixel + kSubPixel / 2;
          if (t.a[i] * hx + t.b[i] * hy + t.c[i] - t.bias[i] < 0) empty = true;
          if (t.a[i] * lx + t.b[i] * ly + t.c[i] - t.bias[i] < 0) full = false;
        }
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
      e[i][3] = e0 + (t.a[i] + t.b[i]) * kSubPixel;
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

  void line(const LineSetup& l, const PixelRect& tile) const {
    const PixelRect r = intersect(l.box, tile);
    if (r.empty()) return;
    const float* vv = j_.frame.varyings.data() + l.varyings;
    float v[N > 0 ? N : 1];
    gl_line(l.x0, l.y0, l.x1, l.y1, l.width, r.x0, r.x1, r.y0, r.y1, [&](int x, int y, float t) {
      const float z = std::clamp(l.z0 + t * (l.z1 - l.z0), j_.z_lo, j_.z_hi);
      const float iw = l.iw0 + t * (l.iw1 - l.iw0);
      const float p = t * l.iw1 / iw;  // perspective-correct parameter
      for (int i = 0; i < N; ++i) v[i] = vv[i] + p * vv[N + i];
      shade_single(v, x, y, z, iw, true);
    });
  }

  void point(const PointSetup& p, const PixelRect& tile) const {
    const PixelRect r = intersect(p.box, tile);
    const float* vv = j_.frame.varyings.data() + p.varyings;
    const float z = std::clamp(p.z, j_.z_lo, j_.z_hi);
    for (int y = r.y0; y <= r.y1; ++y)
      for (int x = r.x0; x <= r.x1; ++x) shade_single(vv, x, y, z, p.iw, true);
  }

  const RasterJob<P>& j_;
  const RasterTargets& t_;
};

}  // namespace vc::pipeline::detail
