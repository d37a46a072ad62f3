#pragma once
// draw<P>: one draw call through the whole pipeline, for a program type P (see program.hpp):
//
//   vertex stage -> primitive assembly -> clip -> perspective division + viewport -> cull
//   -> triangle / line / point setup -> binning into 64×64 tiles
//   -> per tile, in parallel: rasterise, fragment shader, fragment operations.
//
// The state is validated once per draw and reduced to a key (depth function, blending on/off)
// that selects a specialised rasteriser. Tiles are independent and each draws its primitives
// in submission order, so the framebuffer's bytes do not depend on the thread count.
//
// Bad input throws vc::Error (InvalidArgument) before anything is drawn: an invalid state
// (validate_state), an index out of range, a Varyings struct over kMaxVaryingFloats floats.
// Primitives with NaN or infinite positions are dropped.

#include <numeric>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "vc/core/parallel.hpp"
#include "vc/pipeline/detail/front_end.hpp"
#include "vc/pipeline/framebuffer.hpp"
#include "vc/pipeline/primitive_assembly.hpp"
#include "vc/pipeline/program.hpp"
#include "vc/pipeline/rasterise.hpp"
#include "vc/pipeline/state.hpp"
#include "vc/pipeline/vertex_stage.hpp"

namespace vc::pipeline {

namespace detail {

void check_draw(const Framebuffer& fb, const DrawState& state, int varying_floats,
                std::size_t vertex_count, const char* op);

template <class P, CompareFunc DF>
void rasterise_with(const RasterJob<P>& job) {
  const Frame& f = job.frame;
  const Index tiles = Index(f.tiles_x) * f.tiles_y;
  auto run = [&](const auto& r) {
    parallel_for(0, tiles, 1, [&](Index b, Index e) {
      for (Index t = b; t < e; ++t) r.run(int(t));
    });
  };
  if (job.state.blend.enabled)
    run(TileRasteriser<P, DF, true>(job));
  else
    run(TileRasteriser<P, DF, false>(job));
}

template <class P>
void rasterise_frame(const RasterJob<P>& job, CompareFunc df) {
  switch (df) {
    case CompareFunc::Always:
      return rasterise_with<P, CompareFunc::Always>(job);
    case CompareFunc::Less:
      return rasterise_with<P, CompareFunc::Less>(job);
    case CompareFunc::LessEqual:
      return rasterise_with<P, CompareFunc::LessEqual>(job);
    default:  // the rarer functions share one rasteriser (see rasterise.hpp)
      return rasterise_with<P, kDepthFuncFromState>(job);
  }
}

RasterTargets make_targets(Framebuffer& fb);

// The working memory of a draw (shaded vertices, primitives, the binned frame), kept per
// thread from one draw to the next: a frame of a million triangles would otherwise map,
// fault in and free a few hundred MB on every call. Draws do not nest, so one per thread is
// enough; release_draw_memory() gives it back.
struct DrawScratch {
  std::vector<std::uint32_t> sequence;  // 0, 1, 2, ... for non-indexed draws
  std::vector<std::uint8_t> used;       // indexed draws: which vertices are referenced
  AssembledPrimitives prims;
  VertexBuffer vertices;
  Frame frame;
};
DrawScratch& draw_scratch();

// Test hook: when on, draws use the scalar reference loops of the rasteriser (and front end)
// instead of the fast paths, so that tests can compare the two byte for byte. Off by default;
// not meant for anything but tests.
void set_use_reference_rasteriser(bool on);
bool use_reference_rasteriser();

template <class P, class V>
void draw_indices(Framebuffer& fb, const DrawState& state, const P& program,
                  std::span<const V> vertices, std::span<const std::uint32_t> indices, bool indexed,
                  const typename P::Uniforms& uniforms) {
  constexpr const char* op = "pipeline::draw";
  check_draw(fb, state, varying_floats<P>(), vertices.size(), op);
  DrawScratch& scratch = draw_scratch();
  AssembledPrimitives& prims = scratch.prims;
  assemble_primitives(state.topology, indices, indexed ? state.primitive_restart : std::nullopt,
                      vertices.size(), op, prims);
  std::vector<std::uint8_t>& used = scratch.used;
  if (indexed) {
    used.assign(vertices.size(), 0);
    for (std::uint32_t i : prims.indices) used[i] = 1;
  }
  VertexBuffer& vb = scratch.vertices;
  run_vertex_stage(program, vertices, uniforms, indexed ? &used : nullptr, vb);
  Frame& frame = scratch.frame;
  build_frame(state, fb.width(), fb.height(), vb, prims, flat_mask_of<P>(), frame);
  if (frame.empty()) return;
  RasterJob<P> job{program, uniforms, frame, state, make_targets(fb)};
  const bool depth_on = state.depth_test && fb.has_depth();
  job.depth_write = depth_on && state.depth_write;
  job.stencil_on = state.stencil.enabled && fb.has_stencil();
  const float n = std::clamp(state.viewport.near, 0.f, 1.f);
  const float f = std::clamp(state.viewport.far, 0.f, 1.f);
  job.z_lo = std::min(n, f);
  job.z_hi = std::max(n, f);
  job.colour_path = choose_colour_path(job.targets, state);
  job.reference = use_reference_rasteriser();
  rasterise_frame(job, depth_on ? state.depth_func : CompareFunc::Always);
}

}  // namespace detail

// Draws vertices[0..n) in order with state.topology.
template <class P, class V>
void draw(Framebuffer& fb, const DrawState& state, const P& program, std::span<const V> vertices,
          const typename P::Uniforms& uniforms) {
  check_arg(vertices.size() < (std::size_t(1) << 31), "pipeline::draw", "vertices",
            "more than 2^31 vertices");
  // The sequence only grows, and always holds 0, 1, 2, ... up to its size.
  std::vector<std::uint32_t>& seq = detail::draw_scratch().sequence;
  if (seq.size() < vertices.size()) {
    const std::size_t old = seq.size();
    seq.resize(vertices.size());
    std::iota(seq.begin() + std::ptrdiff_t(old), seq.end(), std::uint32_t(old));
  }
  detail::draw_indices(fb, state, program, vertices,
                       std::span<const std::uint32_t>(seq.data(), vertices.size()), false,
                       uniforms);
}

// Frees the memory this thread's draws keep for the next draw (see detail::DrawScratch).
void release_draw_memory();

// Draws the vertices named by `indices` (u16 or u32) with state.topology and
// state.primitive_restart. Every index other than the restart value must be < vertices.size().
template <class P, class V, class I>
requires(std::is_same_v<I, std::uint16_t> || std::is_same_v<I, std::uint32_t>) void draw_indexed(
    Framebuffer& fb, const DrawState& state, const P& program, std::span<const V> vertices,
    std::span<const I> indices, const typename P::Uniforms& uniforms) {
  if constexpr (std::is_same_v<I, std::uint32_t>) {
    detail::draw_indices(fb, state, program, vertices, indices, true, uniforms);
  } else {
    std::vector<std::uint32_t> wide(indices.begin(), indices.end());
    DrawState s = state;
    // A u16 restart index is compared as u16, as GL does with GL_UNSIGNED_SHORT indices.
    if (s.primitive_restart && *s.primitive_restart > 0xffffu) s.primitive_restart.reset();
    detail::draw_indices(fb, s, program, vertices, std::span<const std::uint32_t>(wide), true,
                         uniforms);
  }
}

}  // namespace vc::pipeline
