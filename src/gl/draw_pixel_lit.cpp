// Instantiates the PixelLit programs (per-fragment Phong and Blinn–Phong).
#include "programs.hpp"

namespace vc::gl::detail {

void draw_pixel_lit(const DrawCall& call, Specular specular, TexMode tex) {
  auto go = [&]<Specular kS>() {
    switch (tex) {
      case TexMode::None:
        return run_program<PixelLit<kS, TexMode::None>>(call);
      case TexMode::Modulate:
        return run_program<PixelLit<kS, TexMode::Modulate>>(call);
      case TexMode::Replace:
        return run_program<PixelLit<kS, TexMode::Replace>>(call);
      case TexMode::Decal:
        return run_program<PixelLit<kS, TexMode::Decal>>(call);
    }
  };
  if (specular == Specular::PhongReflect)
    go.template operator()<Specular::PhongReflect>();
  else
    go.template operator()<Specular::BlinnHalfVector>();
}

}  // namespace vc::gl::detail
