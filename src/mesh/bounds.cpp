#include "vc/mesh/bounds.hpp"

namespace vc::mesh {

void Aabb::add(const math::Vec3& p) {
  if (empty) {
    min = max = p;
    empty = false;
    return;
  }
  min = math::min(min, p);
  max = math::max(max, p);
}

float Aabb::radius() const {
  return empty ? 0.0f : 0.5f * math::length(max - min);
}

Aabb bounds(std::span<const math::Vec3> points) {
  Aabb box;
  for (const auto& p : points) box.add(p);
  return box;
}

}  // namespace vc::mesh
