// Instantiates the VertexLit programs with kTwoSided = false.
#include "programs.hpp"

namespace vc::gl::detail {

void draw_vertex_lit(const DrawCall& call, bool flat, TexMode tex) {
  auto go = [&]<bool kFlat>() {
    switch (tex) {
      case TexMode::None:
        return run_program<VertexLit<kFlat, false, TexMode::None>>(call);
      case TexMode::Modulate:
        return run_program<VertexLit<kFlat, false, TexMode::Modulate>>(call);
      case TexMode::Replace:
        return run_program<VertexLit<kFlat, false, TexMode::Replace>>(call);
      case TexMode::Decal:
        return run_program<VertexLit<kFlat, false, TexMode::Decal>>(call);
    }
  };
  if (flat)
    go.template operator()<true>();
  else
    go.template operator()<false>();
}

}  // namespace vc::gl::detail
