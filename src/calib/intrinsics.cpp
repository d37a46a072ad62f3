// Intrinsics: the camera matrix and the normalised <-> pixel maps.
#include "vc/calib/intrinsics.hpp"

#include <cmath>

#include "vc/core/error.hpp"

namespace vc::calib {

math::Mat3d Intrinsics::matrix() const {
  return math::Mat3d::from_rows(math::Vec3d(fx, skew, cx), math::Vec3d(0, fy, cy),
                                math::Vec3d(0, 0, 1));
}

Intrinsics Intrinsics::from_matrix(const math::Mat3d& k, const char* op) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      check_arg(std::isfinite(k(r, c)), op, "camera_matrix", "has a non-finite entry");
  check_arg(k(1, 0) == 0 && k(2, 0) == 0 && k(2, 1) == 0 && k(2, 2) == 1, op, "camera_matrix",
            "must have the form [fx s cx; 0 fy cy; 0 0 1]");
  Intrinsics in{k(0, 0), k(1, 1), k(0, 2), k(1, 2), k(0, 1)};
  check_intrinsics(in, op);
  return in;
}

void check_intrinsics(const Intrinsics& k, const char* op) {
  check_arg(std::isfinite(k.fx) && std::isfinite(k.fy) && std::isfinite(k.cx) &&
                std::isfinite(k.cy) && std::isfinite(k.skew),
            op, "camera_matrix", "has a non-finite entry");
  check_arg(k.fx > 0 && k.fy > 0, op, "camera_matrix", "fx and fy must be > 0");
}

math::Vec2d to_pixel(const Intrinsics& k, math::Vec2d p) {
  return {k.fx * p.x + k.skew * p.y + k.cx, k.fy * p.y + k.cy};
}

math::Vec2d to_normalised(const Intrinsics& k, math::Vec2d p) {
  const double y = (p.y - k.cy) / k.fy;
  return {(p.x - k.cx - k.skew * y) / k.fx, y};
}

}  // namespace vc::calib
