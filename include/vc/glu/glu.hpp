#pragma once
// vc::glu viewing helpers: GLU 1.3's gluLookAt, gluPerspective, gluOrtho2D, gluProject,
// gluUnProject and gluPickMatrix (GLU 1.3 specification, §4), as matrices on vc::math and as
// calls that multiply them onto a vc::gl::Context's current matrix the way GLU does. Angles are
// in degrees, as GLU takes them; viewports are (x, y, width, height) in pixels.
// Errors (a zero-size viewport, fovy outside (0, 180), a singular matrix) throw vc::Error.

#include "vc/gl/context.hpp"
#include "vc/math/mat.hpp"
#include "vc/math/vec.hpp"

namespace vc::glu {

using math::Mat4;
using math::Vec3;
using math::Vec4;

// gluLookAt: the world-to-eye matrix of an eye at `eye` looking at `center`, `up` giving the
// vertical (must not be parallel to center - eye).
Mat4 look_at_matrix(const Vec3& eye, const Vec3& center, const Vec3& up);
// gluPerspective: fovy_deg in (0, 180) the full vertical field of view, aspect = w / h > 0,
// 0 < near, near != far.
Mat4 perspective_matrix(float fovy_deg, float aspect, float near, float far);
// gluOrtho2D: glOrtho(left, right, bottom, top, -1, 1).
Mat4 ortho2d_matrix(float left, float right, float bottom, float top);
// gluPickMatrix: maps the width × height region centred at window (x, y) onto the viewport.
Mat4 pick_matrix(float x, float y, float width, float height, const Vec4& viewport);

// gluProject: object coordinates to window coordinates (x, y in pixels, z in [0, 1]).
Vec3 project(const Vec3& object, const Mat4& model, const Mat4& proj, const Vec4& viewport);
// gluUnProject: window coordinates back to object coordinates.
Vec3 unproject(const Vec3& window, const Mat4& model, const Mat4& proj, const Vec4& viewport);

// The same applied to a context: current matrix = current · M, as GLU calls glMultMatrix.
void look_at(gl::Context& gl, const Vec3& eye, const Vec3& center, const Vec3& up);
void perspective(gl::Context& gl, float fovy_deg, float aspect, float near, float far);
void ortho2d(gl::Context& gl, float left, float right, float bottom, float top);
void pick_matrix(gl::Context& gl, float x, float y, float width, float height,
                 const Vec4& viewport);

}  // namespace vc::glu
