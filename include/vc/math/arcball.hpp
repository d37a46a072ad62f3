#pragma once
// Arcball rotation control (K. Shoemake, "ARCBALL: A User Interface for Specifying
// Three-Dimensional Orientation Using a Mouse", Graphics Interface 1992).
//
// A mouse position in the window is mapped onto a unit hemisphere that fills the largest
// centred circle of the window; positions outside the circle go to its rim. Dragging from
// sphere point p0 to p1 gives the quaternion q = (p0 · p1, p0 × p1): the rotation about
// p0 × p1 by twice the arc from p0 to p1. Twice, so that a drag across the whole ball turns
// the object a full turn, and drags compose without hysteresis along a great circle.
// The sphere lives in eye space (x right, y up, z towards the viewer), so the rotation acts
// after the viewing rotation, about the eye-space centre of interest c = view * C:
//   modelview = translate(c) * arcball.matrix() * translate(-c) * view * model,
// which for the usual viewer camera (on +Z looking at the origin, view = translate(0, 0, -d))
// is translate(0, 0, -d) * arcball.matrix() * model.

#include "vc/math/mat.hpp"
#include "vc/math/quaternion.hpp"
#include "vc/math/vec.hpp"

namespace vc::math {

class Arcball {
 public:
  // A ball filling a width × height window; both must be > 0 (vc::Error otherwise).
  Arcball(int width, int height);

  // Changes the window size (as a reshape callback); keeps the current rotation.
  void resize(int width, int height);

  // Mouse button down at window pixel (x, y), y pointing down as GLUT and SDL report it.
  void begin(float x, float y);
  // Mouse moved to (x, y) while dragging; the drag rotation replaces the previous one.
  void drag(float x, float y);
  // Mouse button released: the drag rotation is folded into the base rotation.
  void end();
  // Back to the identity.
  void reset();

  bool dragging() const { return dragging_; }
  // The current orientation: drag rotation applied after the accumulated base rotation.
  Quatf rotation() const;
  Mat4 matrix() const { return to_mat4(rotation()); }

  // The point of the unit ball under window pixel (x, y): centred, y flipped to point up,
  // scaled by the radius min(width, height) / 2, z = sqrt(1 - x² - y²) inside the circle;
  // outside it, the nearest rim point (z = 0).
  Vec3 to_sphere(float x, float y) const;

  // The drag quaternion (p0 · p1, p0 × p1) between two points of the unit sphere.
  static Quatf drag_rotation(const Vec3& p0, const Vec3& p1);

 private:
  int width_, height_;
  Quatf base_{};
  Quatf drag_{};
  Vec3 start_{0, 0, 1};
  bool dragging_ = false;
};

}  // namespace vc::math
