#include "vc/pipeline/sampler.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "vc/pipeline/detail/texture_filter.hpp"

namespace vc::pipeline {

using detail::repeat_index;
using math::Vec2;
using math::Vec4;

int wrap_index(int i, int n, Wrap mode) {
  switch (mode) {
    case Wrap::Repeat:
      return repeat_index(i, n);
    case Wrap::ClampToEdge:
      return std::clamp(i, 0, n - 1);
    case Wrap::ClampToBorder:
    case Wrap::Clamp:  // its coordinate is clamped before: what lies outside is border
      return i < 0 || i >= n ? -1 : i;
    case Wrap::MirroredRepeat: {
      // GL: mirror(a) = a >= 0 ? a : -(1 + a); i' = (n - 1) - mirror((i mod 2n) - n).
      int m = i % (2 * n);
      if (m < 0) m += 2 * n;
      const int a = m - n;
      return (n - 1) - (a >= 0 ? a : -(1 + a));
    }
  }
  return 0;
}

namespace {
// ρ² of texture_lod: max(|∂(u,v)/∂x|², |∂(u,v)/∂y|²) in texels of level 0 (texture not empty).
float rho_squared(const Texture2D& texture, Vec2 d_dx, Vec2 d_dy) {
  const float w = float(texture.width()), h = float(texture.height());
  const float ax = d_dx.x * w, ay = d_dx.y * h, bx = d_dy.x * w, by = d_dy.y * h;
  return std::max(ax * ax + ay * ay, bx * bx + by * by);
}
}  // namespace

float texture_lod(const Texture2D& texture, Vec2 d_dx, Vec2 d_dy) {
  if (texture.empty()) return 0.f;
  // log2(sqrt(r)) = 0.5 log2(r); log2(0) = -inf selects magnification.
  return 0.5f * std::log2(rho_squared(texture, d_dx, d_dy));
}

namespace {

// Clamp a float texel coordinate into int range before flooring (huge or NaN coordinates
// must not overflow); the wrap then brings it into the texture.
int floor_to_int(float v) {
  if (!(v == v)) return 0;
  v = std::clamp(v, -1.0e9f, 1.0e9f);
  return int(std::floor(v));
}

Vec4 texel(const Texture2D& t, const Sampler& s, int level, int i, int j) {
  const int w = int(t.width(level)), h = int(t.height(level));
  const int x = wrap_index(i, w, s.wrap_s), y = wrap_index(j, h, s.wrap_t);
  if (x < 0 || y < 0) return s.border_colour;
  return t.fetch(level, x, y);
}

// The bilinear filter below for an RGBA8 footprint read straight from its two rows: the same
// float operations per channel as fetch() (c · (1/255)) and the Vec4 expression, written as a
// loop over the four channels that the compiler turns into one vector operation each.
Vec4 bilinear_rgba8(const u8* row0, const u8* row1, float a, float b) {
  constexpr float k = 1.f / 255.f;
  float r[4];
  for (int c = 0; c < 4; ++c) {
    const float t00 = float(row0[c]) * k, t10 = float(row0[4 + c]) * k;
    const float t01 = float(row1[c]) * k, t11 = float(row1[4 + c]) * k;
    r[c] = (t00 * (1.f - a) + t10 * a) * (1.f - b) + (t01 * (1.f - a) + t11 * a) * b;
  }
  return {r[0], r[1], r[2], r[3]};
}

Vec4 filter_level(const Texture2D& t, const Sampler& s, int level, Vec2 st, Filter f) {
  // GL_CLAMP clamps the coordinate to [0, 1] (NaN stays NaN, which floor_to_int takes as 0).
  if (s.wrap_s == Wrap::Clamp) st.x = std::clamp(st.x, 0.f, 1.f);
  if (s.wrap_t == Wrap::Clamp) st.y = std::clamp(st.y, 0.f, 1.f);
  const float u = st.x * float(t.width(level)), v = st.y * float(t.height(level));
  if (f == Filter::Nearest) {
    int i = floor_to_int(u), j = floor_to_int(v);
    // u = w at s = 1: the last texel, as GL_CLAMP's nearest filter takes.
    if (s.wrap_s == Wrap::Clamp) i = std::min(i, int(t.width(level)) - 1);
    if (s.wrap_t == Wrap::Clamp) j = std::min(j, int(t.height(level)) - 1);
    return texel(t, s, level, i, j);
  }
  const float uu = u - 0.5f, vv = v - 0.5f;
  int i0 = floor_to_int(uu), j0 = floor_to_int(vv);
  const float a = uu - std::floor(uu), b = vv - std::floor(vv);
  const Index w = t.width(level), h = t.height(level);
  // Under Repeat the footprint's first texel is wrapped first: the second is then i0 + 1 (the
  // same texel wrap_index gives i0 + 1) unless i0 is the last, so a repeating texture's
  // footprints are almost all read directly below.
  if (s.wrap_s == Wrap::Repeat) i0 = repeat_index(i0, int(w));
  if (s.wrap_t == Wrap::Repeat) j0 = repeat_index(j0, int(h));
  Vec4 t00, t10, t01, t11;
  if (i0 >= 0 && j0 >= 0 && i0 + 1 < w && j0 + 1 < h) {
    // The footprint is inside the level, where every wrap mode maps i to i: read directly.
    if (t.format() == TextureFormat::RGBA8) {
      const u8* row0 = t.texels8(level) + (Index(j0) * w + i0) * 4;
      return bilinear_rgba8(row0, row0 + w * 4, a, b);
    }
    t00 = t.fetch(level, i0, j0);
    t10 = t.fetch(level, i0 + 1, j0);
    t01 = t.fetch(level, i0, j0 + 1);
    t11 = t.fetch(level, i0 + 1, j0 + 1);
  } else {
    t00 = texel(t, s, level, i0, j0);
    t10 = texel(t, s, level, i0 + 1, j0);
    t01 = texel(t, s, level, i0, j0 + 1);
    t11 = texel(t, s, level, i0 + 1, j0 + 1);
  }
  return (t00 * (1.f - a) + t10 * a) * (1.f - b) + (t01 * (1.f - a) + t11 * a) * b;
}

}  // namespace

namespace {

// Which level(s) and filter a λ selects (GL §8.14.2–8.14.3): level0 alone, or a blend of
// level0 and level1 by frac for the linear mipmap modes.
struct LevelChoice {
  int level0 = 0, level1 = -1;
  float frac = 0.f;
  Filter filter = Filter::Nearest;
};

inline LevelChoice choose_levels(const Texture2D& t, const Sampler& s, float lod) {
  float lambda = lod + s.lod_bias;
  if (!(lambda == lambda)) lambda = 0.f;
  lambda = std::clamp(lambda, s.min_lod, s.max_lod);
  const bool linear_mag_nearest_mip = s.mag_filter == Filter::Linear &&
                                      s.min_filter == Filter::Nearest &&
                                      s.mipmap != MipmapMode::None;
  const float c = linear_mag_nearest_mip ? 0.5f : 0.f;
  if (lambda <= c) return {0, -1, 0.f, s.mag_filter};
  if (s.mipmap == MipmapMode::None) return {0, -1, 0.f, s.min_filter};
  const int q = t.levels() - 1;  // the last level (level_base = 0, level_max = levels - 1)
  if (s.mipmap == MipmapMode::Nearest) {
    // GL: d = ceil(λ + 1/2) - 1 for λ > 1/2, else 0; clamped to q.
    int d = lambda > 0.5f ? int(std::ceil(lambda + 0.5f)) - 1 : 0;
    d = std::min(d, q);
    return {d, -1, 0.f, s.min_filter};
  }
  if (lambda >= float(q)) return {q, -1, 0.f, s.min_filter};
  const int d1 = int(std::floor(lambda));
  return {d1, d1 + 1, lambda - float(d1), s.min_filter};
}

// The chosen level(s) filtered at st.
Vec4 filter_levels(const Texture2D& t, const Sampler& s, const LevelChoice& l, Vec2 st) {
  const Vec4 a = filter_level(t, s, l.level0, st, l.filter);
  if (l.level1 < 0) return a;
  const Vec4 b = filter_level(t, s, l.level1, st, l.filter);
  return a * (1.f - l.frac) + b * l.frac;
}

}  // namespace

Vec4 sample_lod(const Texture2D& t, const Sampler& s, Vec2 st, float lod) {
  if (t.empty()) return {0.f, 0.f, 0.f, 1.f};
  return filter_levels(t, s, choose_levels(t, s, lod), st);
}

void sample_quad(const Texture2D& t, const Sampler& s, const Vec2 (&st)[4], Vec4 (&out)[4]) {
  sample_quads(t, s, 1, &st, &out);
}

void sample_quads(const Texture2D& t, const Sampler& s, int count, const Vec2 (*st)[4],
                  Vec4 (*out)[4]) {
  static_assert(sizeof(*st) == 8 * sizeof(float));
  sample_quads_strided(t, s, count, reinterpret_cast<const float*>(st), 2, out);
}

void sample_quads_strided(const Texture2D& t, const Sampler& s, int count, const float* st,
                          int stride, Vec4 (*out)[4]) {
  if (t.empty()) {
    for (int q = 0; q < count; ++q)
      for (Vec4& o : out[q]) o = {0.f, 0.f, 0.f, 1.f};
    return;
  }
  // Fragment k of quad q.
  auto st_of = [&](int q, int k) {
    const float* p = st + std::ptrdiff_t(4 * q + k) * stride;
    return Vec2{p[0], p[1]};
  };
  // Without mipmaps and with one filter for both, λ selects nothing: skip computing it.
  const bool lod_free = s.mipmap == MipmapMode::None && s.min_filter == s.mag_filter;
  const bool rgba8 = t.format() == TextureFormat::RGBA8;
  auto rgba8_level = [&](int level) {
    return detail::Rgba8Level{t.texels8(level), int(t.width(level)), int(t.height(level))};
  };
  const LevelChoice fixed{0, -1, 0.f, s.min_filter};
  auto choice_of = [&](int q) {
    if (lod_free) return fixed;
    const Vec2 s0 = st_of(q, 0);
    return choose_levels(t, s, texture_lod(t, st_of(q, 1) - s0, st_of(q, 2) - s0));
  };
  // What the kernel is told for a quad, built whole in a local and copied whole: storing the
  // fields one by one and reading them back as wider loads stalls on store forwarding.
  auto levels_of = [&](const LevelChoice& l) {
    detail::QuadLevels ql{};
    if (l.filter == Filter::Linear && rgba8) {
      const detail::Rgba8Level l0 = rgba8_level(l.level0);
      ql.level[0] = l0;
      ql.level[1] = l.level1 < 0 ? l0 : rgba8_level(l.level1);
      ql.frac = l.frac;
      ql.count = l.level1 < 0 ? 1 : 2;
    }
    return ql;
  };
  const detail::QuadLevels fixed_levels = levels_of(fixed);
  for (int q0 = 0; q0 < count; q0 += detail::kMaxFilterQuads) {
    const int n = std::min(count - q0, detail::kMaxFilterQuads);
    // RGBA8 bilinear quads go to the SIMD kernel; the others (count 0) are filtered below.
    detail::QuadLevels levels[detail::kMaxFilterQuads];  // each set below
    if (lod_free) {
      for (int q = 0; q < n; ++q) levels[q] = fixed_levels;
    } else {
      // texture_lod and choose_levels of each quad, in three passes over the quads (derivatives,
      // log2, level choice) so that they are independent loops the core overlaps, not one
      // long chain per quad.
      float lod[detail::kMaxFilterQuads];
      for (int q = 0; q < n; ++q) {
        const Vec2 s0 = st_of(q0 + q, 0);
        lod[q] = rho_squared(t, st_of(q0 + q, 1) - s0, st_of(q0 + q, 2) - s0);
      }
      for (int q = 0; q < n; ++q) lod[q] = 0.5f * std::log2(lod[q]);
      for (int q = 0; q < n; ++q) levels[q] = levels_of(choose_levels(t, s, lod[q]));
    }
    static_assert(sizeof(*out) == 16 * sizeof(float));
    const std::uint32_t done = detail::bilinear_quads_rgba8(
        levels, n, s.wrap_s == Wrap::Repeat, s.wrap_t == Wrap::Repeat,
        st + std::ptrdiff_t(4 * q0) * stride, reinterpret_cast<float*>(out + q0), stride);
    // The rest one fragment at a time (their level choice computed again: this is rare).
    for (int q = 0; q < n; ++q)
      if (!(done >> q & 1u)) {
        const LevelChoice l = choice_of(q0 + q);
        for (int k = 0; k < 4; ++k) out[q0 + q][k] = filter_levels(t, s, l, st_of(q0 + q, k));
      }
  }
}

}  // namespace vc::pipeline
