#pragma once
// The vertex stage: runs the program's vertex shader on each vertex once and stores the clip
// position and the varyings. For indexed draws only referenced vertices are shaded, each once
// however often it is referenced (a post-transform cache that holds the whole draw, so no
// vertex is ever shaded twice). Runs on vc::parallel_for in fixed chunks; each vertex's result
// is independent of the thread count.

#include <cstring>
#include <span>
#include <vector>

#include "vc/core/parallel.hpp"
#include "vc/pipeline/detail/frame.hpp"
#include "vc/pipeline/program.hpp"

namespace vc::pipeline {

template <class P, class V>
void run_vertex_stage(const P& program, std::span<const V> vertices,
                      const typename P::Uniforms& uniforms, const std::vector<std::uint8_t>* used,
                      detail::VertexBuffer& out) {
  using Varyings = typename P::Varyings;
  constexpr int n = detail::varying_floats<P>();
  out.varyings = n;
  out.stride = 4 + n;
  out.data.resize(vertices.size() * std::size_t(out.stride));
  parallel_for(0, Index(vertices.size()), 4096, [&](Index b, Index e) {
    for (Index i = b; i < e; ++i) {
      if (used && !(*used)[std::size_t(i)]) continue;
      Varyings v{};
      const math::Vec4 pos = program.vertex(vertices[std::size_t(i)], v, uniforms);
      float* o = out.at(std::size_t(i));
      o[0] = pos.x;
      o[1] = pos.y;
      o[2] = pos.z;
      o[3] = pos.w;
      if constexpr (n > 0) std::memcpy(o + 4, &v, sizeof(Varyings));
    }
  });
}

}  // namespace vc::pipeline
