#pragma once
// Sampler: how a texture is read, as GL's sampler object (OpenGL 4.5 spec §8.14): wrap modes,
// magnification and minification filters with the four mipmap modes, level of detail from
// the screen-space derivatives of the texture coordinates, LOD bias and clamp.

#include "vc/math/vec.hpp"
#include "vc/pipeline/program.hpp"
#include "vc/pipeline/texture.hpp"

namespace vc::pipeline {

// Clamp is GL 1.x's GL_CLAMP: the coordinate is clamped to [0, 1] first, so a linear filter at
// the edge mixes the edge texels with the border colour, a nearest one takes the edge texel.
enum class Wrap { Repeat, ClampToEdge, MirroredRepeat, ClampToBorder, Clamp };
enum class Filter { Nearest, Linear };
enum class MipmapMode { None, Nearest, Linear };  // none: level 0 (base) only

struct Sampler {
  Wrap wrap_s = Wrap::Repeat;
  Wrap wrap_t = Wrap::Repeat;
  Filter mag_filter = Filter::Linear;
  Filter min_filter = Filter::Nearest;     // GL_NEAREST_MIPMAP_LINEAR is GL's default:
  MipmapMode mipmap = MipmapMode::Linear;  // min_filter Nearest + mipmap Linear
  math::Vec4 border_colour{0.f, 0.f, 0.f, 0.f};
  float lod_bias = 0.f;
  float min_lod = -1000.f;
  float max_lod = 1000.f;
};

// The texel index along one axis for an integer texel coordinate i of a side of n texels
// under a wrap mode; -1 means "outside: use the border colour" (ClampToBorder and Clamp only).
int wrap_index(int i, int n, Wrap mode);

// λ = log2(ρ) with ρ = max(|∂(u,v)/∂x|, |∂(u,v)/∂y|) in texels of level 0 (GL §8.14.1, the
// scale factor ρ from the length of each derivative vector). du_dx etc. are derivatives of the
// normalised coordinates (s, t) per pixel. Returns -inf for zero derivatives.
float texture_lod(const Texture2D& texture, math::Vec2 d_dx, math::Vec2 d_dy);

// Samples `texture` at normalised coordinates st with level of detail λ (before bias and
// clamp, which this function applies: λ' = clamp(λ + lod_bias, min_lod, max_lod)). GL's
// magnification/minification switch: magnify when λ' <= c, with c = 0.5 for a linear
// magnification filter with nearest-filtered mipmaps, else 0. Throws nothing; an empty texture
// samples as (0, 0, 0, 1).
math::Vec4 sample_lod(const Texture2D& texture, const Sampler& sampler, math::Vec2 st, float lod);

// sample_lod with λ from the derivatives (texture() in GLSL, given dFdx/dFdy of st).
inline math::Vec4 sample(const Texture2D& texture, const Sampler& sampler, math::Vec2 st,
                         math::Vec2 d_dx, math::Vec2 d_dy) {
  return sample_lod(texture, sampler, st, texture_lod(texture, d_dx, d_dy));
}

// The four fragments of a 2×2 quad at once (lanes as FragmentContext::quad: 0 = (x, y),
// 1 = (x+1, y), 2 = (x, y+1), 3 = (x+1, y+1)), with one λ for the quad from its coarse
// derivatives st[1] - st[0] and st[2] - st[0], as texture() in a GLSL fragment shader whose
// derivatives are dFdxCoarse/dFdyCoarse. out[k] is exactly sample(texture, sampler, st[k],
// st[1] - st[0], st[2] - st[0]); RGBA8 bilinear footprints inside their level are filtered
// four at a time in SIMD.
void sample_quad(const Texture2D& texture, const Sampler& sampler, const math::Vec2 (&st)[4],
                 math::Vec4 (&out)[4]);

// sample_quad for `count` quads at once (count >= 0): out[q][k] is exactly
// sample(texture, sampler, st[q][k], st[q][1] - st[q][0], st[q][2] - st[q][0]), with λ per quad.
// RGBA8 bilinear quads are filtered four at a time in SIMD, so that their chains overlap: the
// entry for programs that shade a whole block's quads in one call (fragment_quads).
void sample_quads(const Texture2D& texture, const Sampler& sampler, int count,
                  const math::Vec2 (*st)[4], math::Vec4 (*out)[4]);

// sample_quads with fragment k of quad q's coordinates (s, t) at st[(4q + k) · stride]
// (stride >= 2 floats): the coordinates read where they lie, e.g. in a batch's varyings.
void sample_quads_strided(const Texture2D& texture, const Sampler& sampler, int count,
                          const float* st, int stride, math::Vec4 (*out)[4]);

// sample_quads of a batch's quads at their varying `st`, read in place from the batch (no copy
// into an array first): out[q][k] is exactly sample(texture, sampler, b.quad[q][k].*st, dx, dy)
// with the quad's coarse derivatives dx = quad[q][1].*st - quad[q][0].*st, dy likewise with
// lane 2. The entry for fragment_quads programs; out may be b.colour.
template <class V>
void sample_quads(const Texture2D& texture, const Sampler& sampler, const QuadBatch<V>& b,
                  math::Vec2 V::*st, math::Vec4 (*out)[4]) {
  static_assert(sizeof(V) % sizeof(float) == 0);
  if (b.count <= 0) return;
  sample_quads_strided(texture, sampler, b.count, &(b.quad[0][0].*st).x,
                       int(sizeof(V) / sizeof(float)), out);
}

}  // namespace vc::pipeline
