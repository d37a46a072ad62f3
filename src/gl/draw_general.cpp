// Instantiates the general program (general_program.hpp), flat and smooth.
#include "general_program.hpp"

namespace vc::gl::detail {

void draw_general(const DrawCall& call, bool flat) {
  // The call's uniforms are the GeneralUniforms Context::draw made for this program.
  const auto& u = static_cast<const GeneralUniforms&>(call.uniforms);
  auto go = [&]<bool kFlat>() {
    const General<kFlat> program{};
    if (call.indexed)
      pipeline::draw_indexed(call.fb, call.state, program, call.vertices, call.indices, u);
    else
      pipeline::draw(call.fb, call.state, program, call.vertices, u);
  };
  if (flat)
    go.template operator()<true>();
  else
    go.template operator()<false>();
}

}  // namespace vc::gl::detail
