#pragma once
// Axis-aligned bounding boxes.

#include <span>

#include "vc/math/vec.hpp"

namespace vc::mesh {

struct Aabb {
  math::Vec3 min{0.0f}, max{0.0f};
  bool empty = true;  // no point added yet

  void add(const math::Vec3& p);
  math::Vec3 centre() const { return (min + max) * 0.5f; }
  math::Vec3 size() const { return max - min; }
  // Half the diagonal: the radius of the sphere around centre() that holds the box.
  float radius() const;
};

// The smallest box holding all points (empty for no points).
Aabb bounds(std::span<const math::Vec3> points);

}  // namespace vc::mesh
