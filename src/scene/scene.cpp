#include "vc/scene/scene.hpp"

namespace vc::scene {

mesh::Aabb world_bounds(const Scene& scene) {
  mesh::Aabb box;
  for (const Object& o : scene.objects)
    for (const math::Vec3& p : o.mesh.positions) {
      const math::Vec4 w = o.transform * math::Vec4(p, 1.f);
      // A projective model matrix (w != 1) is allowed; points at infinity do not frame.
      if (w.w != 0.f) box.add(w.xyz() / w.w);
    }
  return box;
}

}  // namespace vc::scene
