// Instantiates the VertexLit programs with kTwoSided = true.
#include "programs.hpp"

namespace vc::gl::detail {

void draw_vertex_lit_two_sided(const DrawCall& call, bool flat, TexMode tex) {
  auto go = [&]<bool kFlat>() {
    switch (tex) {
      case TexMode::None:
        return run_program<VertexLit<kFlat, true, TexMode::None>>(call);
      case TexMode::Modulate:
        return run_program<VertexLit<kFlat, true, TexMode::Modulate>>(call);
      case TexMode::Replace:
        return run_program<VertexLit<kFlat, true, TexMode::Replace>>(call);
      case TexMode::Decal:
        return run_program<VertexLit<kFlat, true, TexMode::Decal>>(call);
    }
  };
  if (flat)
    go.template operator()<true>();
  else
    go.template operator()<false>();
}

}  // namespace vc::gl::detail
