#include "vc/glu/glu.hpp"

#include <numbers>

#include "vc/core/error.hpp"
#include "vc/math/camera.hpp"
#include "vc/math/projection.hpp"

namespace vc::glu {

Mat4 look_at_matrix(const Vec3& eye, const Vec3& center, const Vec3& up) {
  return math::look_at(eye, center, up);
}

Mat4 perspective_matrix(float fovy_deg, float aspect, float near, float far) {
  check_arg(fovy_deg > 0.f && fovy_deg < 180.f, "glu::perspective", "fovy",
            "must be in (0, 180) degrees");
  return math::perspective(fovy_deg * std::numbers::pi_v<float> / 180.f, aspect, near, far);
}

Mat4 ortho2d_matrix(float left, float right, float bottom, float top) {
  return math::ortho(left, right, bottom, top, -1.f, 1.f);
}

Mat4 pick_matrix(float x, float y, float width, float height, const Vec4& viewport) {
  return math::pick_matrix(math::Vec2(x, y), math::Vec2(width, height), viewport);
}

Vec3 project(const Vec3& object, const Mat4& model, const Mat4& proj, const Vec4& viewport) {
  return math::project(object, model, proj, viewport);
}

Vec3 unproject(const Vec3& window, const Mat4& model, const Mat4& proj, const Vec4& viewport) {
  return math::unproject(window, model, proj, viewport);
}

void look_at(gl::Context& gl, const Vec3& eye, const Vec3& center, const Vec3& up) {
  gl.mult_matrix(look_at_matrix(eye, center, up));
}
void perspective(gl::Context& gl, float fovy_deg, float aspect, float near, float far) {
  gl.mult_matrix(perspective_matrix(fovy_deg, aspect, near, far));
}
void ortho2d(gl::Context& gl, float left, float right, float bottom, float top) {
  gl.mult_matrix(ortho2d_matrix(left, right, bottom, top));
}
void pick_matrix(gl::Context& gl, float x, float y, float width, float height,
                 const Vec4& viewport) {
  gl.mult_matrix(pick_matrix(x, y, width, height, viewport));
}

}  // namespace vc::glu
