#include "vc/math/arcball.hpp"

#include <cmath>

#include "vc/core/error.hpp"

namespace vc::math {

Arcball::Arcball(int width, int height) : width_(1), height_(1) {
  resize(width, height);
}

void Arcball::resize(int width, int height) {
  check_arg(width > 0, "Arcball", "width", "must be > 0");
  check_arg(height > 0, "Arcball", "height", "must be > 0");
  width_ = width;
  height_ = height;
}

Vec3 Arcball::to_sphere(float x, float y) const {
  check_arg(std::isfinite(x) && std::isfinite(y), "Arcball", "position", "must be finite");
  // Work in double: pixel coordinates of large windows lose digits in float near the rim.
  double r = 0.5 * (width_ < height_ ? width_ : height_);
  double px = (x - 0.5 * width_) / r;
  double py = (0.5 * height_ - y) / r;
  double rr = px * px + py * py;
  if (rr > 1.0) {
    double s = 1.0 / std::sqrt(rr);
    return {float(px * s), float(py * s), 0.0f};
  }
  return {float(px), float(py), float(std::sqrt(1.0 - rr))};
}

Quatf Arcball::drag_rotation(const Vec3& p0, const Vec3& p1) {
  return Quatf(dot(p0, p1), cross(p0, p1));
}

void Arcball::begin(float x, float y) {
  if (dragging_) end();
  start_ = to_sphere(x, y);
  drag_ = Quatf{};
  dragging_ = true;
}

void Arcball::drag(float x, float y) {
  if (!dragging_) return;
  drag_ = drag_rotation(start_, to_sphere(x, y));
}

void Arcball::end() {
  if (!dragging_) return;
  // Renormalise so that rounding does not accumulate over many drags.
  base_ = normalize(drag_ * base_);
  drag_ = Quatf{};
  dragging_ = false;
}

void Arcball::reset() {
  base_ = Quatf{};
  drag_ = Quatf{};
  dragging_ = false;
}

Quatf Arcball::rotation() const {
  return normalize(drag_ * base_);
}

}  // namespace vc::math
