#pragma once
// Programs: shaders are C++. A program is a type P with
//
//   struct P {
//     struct Uniforms { ... };                // anything; passed by const reference
//     struct Varyings { float ...; };         // trivially copyable, floats only (Vec2/3/4 ok)
//     static constexpr bool may_discard = false;   // fragment() may return false
//     static constexpr bool writes_depth = false;  // fragment() sets ctx.frag_depth
//     static constexpr std::uint64_t flat_mask = 0; // optional: bit i = float i of Varyings
//                                                   // is flat (provoking vertex's value)
//     static constexpr int colour_varying = 0;      // optional: fragment() sets colour to
//                                                   // floats [k, k + 4) of Varyings, unchanged
//     static constexpr int back_colour_varying = 4; // optional: the same for back faces
//     Vec4 vertex(const Vertex& in, Varyings& out, const Uniforms& u) const;  // clip position
//     bool fragment(const Varyings& in, FragmentContext<Varyings>& ctx, const Uniforms& u,
//                   Vec4& colour) const;    // false = discard
//   };
//
// The pipeline is a template over P (draw<P>), so both shaders are inlined into the vertex
// loop and the rasteriser's inner loop. Fragments are shaded in 2×2 quads; ctx.dx/ctx.dy give
// the quad's (coarse) derivatives of any varying, as GLSL dFdx/dFdy, for texture LOD.
// Like a GPU, the fast rasteriser may also run fragment() for the lanes of a quad outside the
// primitive (GL's helper invocations, varyings extrapolated) and ignore their colour, so a
// fragment shader must not have side effects beyond its return value and ctx.
//
// A program may also shade a whole quad in one call, which lets it sample a texture for the
// four fragments at once (sample_quad, one λ per quad):
//
//     unsigned fragment_quad(QuadContext<Varyings>& ctx, const Uniforms& u,
//                            Vec4 (&colour)[4]) const;  // returns the lanes kept
//
// It must compute for each lane what fragment() computes: the fast rasteriser calls it for
// the quads of triangles, the reference rasteriser (and lines and points) call fragment(),
// and tests hold the two to the same bytes.
//
// A program whose fragment colour is one of its varyings unchanged (Gouraud shading, GL's
// fixed-function colour) may say so with colour_varying = k (the index of the colour's first
// float in Varyings): the fast rasteriser then interpolates and writes the colours of the
// blocks of larger triangles in SIMD without calling fragment() (when nothing is tested after
// shading and the colour goes to one RGBA8 attachment). fragment() must still compute exactly
// that; tests hold the two to the same bytes. A program that picks one of two colours by the
// primitive's facing (GL's two-sided lighting) says back_colour_varying = k' as well: the
// colour of back-facing primitives is then floats [k', k' + 4).
//
// Or it may shade all the live quads of an 8×8 block in one call, so that the sampler filters
// several quads' texels per kernel call and their latency chains overlap (sample_quads):
//
//     void fragment_quads(QuadBatch<Varyings>& batch, const Uniforms& u) const;
//
// setting batch.colour[q][k] for every lane, and batch.kept[q] (preset to 0xf) when it
// discards. sample_quads(texture, sampler, batch, &Varyings::st, batch.colour) samples the
// batch's quads at their varying st read in place (sampler.hpp). The fast rasteriser prefers it to
// fragment_quad for the blocks of larger triangles (a quad of a small triangle comes as a batch of
// one when the program has no fragment_quad); per lane it must compute what fragment() computes.

#include <concepts>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "vc/math/vec.hpp"

namespace vc::pipeline {

// The most floats a Varyings struct may hold (as GL_MAX_VARYING_COMPONENTS = 64).
inline constexpr int kMaxVaryingFloats = 64;

// The varyings of a 2×2 quad's four fragments: 0 = (x, y), 1 = (x+1, y), 2 = (x, y+1),
// 3 = (x+1, y+1); some may be helpers outside the primitive (their varyings extrapolated).
template <class V>
struct QuadVaryings {
  const V* quad = nullptr;

  // ∂m/∂x and ∂m/∂y over the quad (GLSL dFdxCoarse/dFdyCoarse).
  template <class T>
  T dx(T V::*m) const {
    return quad[1].*m - quad[0].*m;
  }
  template <class T>
  T dy(T V::*m) const {
    return quad[2].*m - quad[0].*m;
  }
};

template <class V>
struct FragmentContext : QuadVaryings<V> {
  int lane = 0;
  math::Vec4 frag_coord{};  // window x + 0.5, y + 0.5, z in [0, 1], 1/w_clip (gl_FragCoord)
  bool front_facing = true;
  float frag_depth = 0.f;  // initialised to frag_coord.z; written by writes_depth programs
};

// The four fragments of a 2×2 quad, lanes as FragmentContext::quad. Lanes outside `covered`
// are helpers (outside the primitive, varyings extrapolated): their colour is ignored.
template <class V>
struct QuadContext : QuadVaryings<V> {
  unsigned covered = 0;  // bit k: lane k is a fragment of the primitive
  int x = 0, y = 0;      // window position of lane 0; lane k is at (x + (k & 1), y + (k >> 1))
  float z[4] = {};       // gl_FragCoord.z per lane, in [0, 1]
  float iw[4] = {};      // gl_FragCoord.w (1 / w_clip) per lane
  bool front_facing = true;
  float frag_depth[4] = {};  // initialised to z; written by writes_depth programs

  math::Vec4 frag_coord(int lane) const {
    return {float(x + (lane & 1)) + 0.5f, float(y + (lane >> 1)) + 0.5f, z[lane], iw[lane]};
  }
};

// The live quads of one 8×8 block (at most kMaxQuads), for fragment_quads: quad q's four
// lanes are as QuadContext's, quad[q][k] its varyings, and the program writes colour[q][k]
// (preset to (0, 0, 0, 1)) and, when it discards, clears bits of kept[q] (preset to 0xf).
template <class V>
struct QuadBatch {
  static constexpr int kMaxQuads = 16;
  int count = 0;
  bool front_facing = true;
  const V (*quad)[4] = nullptr;  // quad[q][k]: the varyings of lane k of quad q
  unsigned covered[kMaxQuads];   // bit k: lane k of quad q is a fragment of the primitive
  math::Vec4 (*colour)[4] = nullptr;
  unsigned kept[kMaxQuads];
  // The block's pixel (0, 0) in the window, and where each quad's lane 0 lies in the block
  // (pixel index y · 8 + x): what x(), y(), z(), iw() read.
  int block_x = 0, block_y = 0;
  unsigned char base[kMaxQuads];
  const float* block_z = nullptr;   // gl_FragCoord.z of the block's 64 pixels, row by row
  const float* block_iw = nullptr;  // gl_FragCoord.w likewise

  QuadVaryings<V> varyings(int q) const { return {quad[q]}; }
  int x(int q) const { return block_x + (base[q] & 7); }  // lane 0 of quad q
  int y(int q) const { return block_y + (base[q] >> 3); }
  float z(int q, int lane) const { return block_z[pixel(q, lane)]; }
  float iw(int q, int lane) const { return block_iw[pixel(q, lane)]; }
  math::Vec4 frag_coord(int q, int lane) const {
    return {float(x(q) + (lane & 1)) + 0.5f, float(y(q) + (lane >> 1)) + 0.5f, z(q, lane),
            iw(q, lane)};
  }

 private:
  int pixel(int q, int lane) const { return base[q] + (lane & 1) + (lane >> 1) * 8; }
};

namespace detail {
template <class P>
constexpr bool has_fragment_quads() {
  using V = typename P::Varyings;
  return requires(const P& p, QuadBatch<V>& b, const typename P::Uniforms& u) {
    p.fragment_quads(b, u);
  };
}
template <class P>
constexpr bool has_fragment_quad() {
  using V = typename P::Varyings;
  return requires(const P& p, QuadContext<V>& c, const typename P::Uniforms& u,
                  math::Vec4(&colour)[4]) {
    { p.fragment_quad(c, u, colour) } -> std::convertible_to<unsigned>;
  };
}
template <class P>
constexpr std::uint64_t flat_mask_of() {
  if constexpr (requires { P::flat_mask; })
    return P::flat_mask;
  else
    return 0;
}
template <class P>
constexpr int colour_varying_of() {  // -1: fragment() computes its colour
  if constexpr (requires { P::colour_varying; })
    return P::colour_varying;
  else
    return -1;
}
template <class P>
constexpr int back_colour_varying_of() {  // the colour of back faces: colour_varying unless said
  if constexpr (requires { P::back_colour_varying; })
    return P::back_colour_varying;
  else
    return colour_varying_of<P>();
}
template <class P>
constexpr int varying_floats() {
  using V = typename P::Varyings;
  static_assert(std::is_trivially_copyable_v<V>, "Varyings must be trivially copyable");
  if constexpr (std::is_empty_v<V>) {
    return 0;
  } else {
    static_assert(sizeof(V) % sizeof(float) == 0, "Varyings must hold floats only");
    return int(sizeof(V) / sizeof(float));
  }
}
}  // namespace detail

}  // namespace vc::pipeline
