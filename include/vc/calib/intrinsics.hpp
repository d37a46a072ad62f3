#pragma once
// The pinhole intrinsics K of a camera, as OpenCV's camera matrix:
//       [ fx  skew  cx ]
//   K = [  0   fy   cy ]     pixel (u, v) of a normalised image point (x, y) = (X/Z, Y/Z):
//       [  0    0    1 ]     u = fx x + skew y + cx,  v = fy y + cy
// in pixels, with the image origin at the centre of the top-left pixel (OpenCV's convention:
// pixel (0, 0) covers [-0.5, 0.5]²). OpenCV's own functions read fx, fy, cx and cy and ignore
// the skew; ours honour it (it is 0 for every camera OpenCV calibrates).

#include "vc/math/mat.hpp"
#include "vc/math/vec.hpp"

namespace vc::calib {

struct Intrinsics {
  double fx = 1, fy = 1, cx = 0, cy = 0, skew = 0;

  math::Mat3d matrix() const;
  // From a 3×3 camera matrix of the form above; throws InvalidArgument (naming `op`) for
  // another form (non-zero below the diagonal, K(2,2) != 1), fx or fy <= 0, or a non-finite
  // entry.
  static Intrinsics from_matrix(const math::Mat3d& k, const char* op = "Intrinsics");
  friend bool operator==(const Intrinsics&, const Intrinsics&) = default;
};

// Normalised (x, y) -> pixel (u, v), and back (exact inverse; fx, fy != 0).
math::Vec2d to_pixel(const Intrinsics& k, math::Vec2d normalised);
math::Vec2d to_normalised(const Intrinsics& k, math::Vec2d pixel);

// Throws InvalidArgument naming op and "camera_matrix" unless fx, fy > 0 and all are finite.
void check_intrinsics(const Intrinsics& k, const char* op);

}  // namespace vc::calib
