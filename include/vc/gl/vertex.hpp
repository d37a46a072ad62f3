#pragma once
// gl::Vertex: one vertex as immediate mode captures it (glVertex with the current normal,
// colour and texture coordinates), in object coordinates.

#include "vc/math/vec.hpp"

namespace vc::gl {

struct Vertex {
  math::Vec4 position{0.f, 0.f, 0.f, 1.f};
  math::Vec3 normal{0.f, 0.f, 1.f};
  math::Vec4 colour{1.f, 1.f, 1.f, 1.f};
  math::Vec4 texcoord{0.f, 0.f, 0.f, 1.f};
};

}  // namespace vc::gl
