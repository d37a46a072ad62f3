// Rotation vector <-> rotation matrix with their derivatives (rodrigues.hpp).
#include "vc/calib/rodrigues.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "linalg.hpp"
#include "vc/core/error.hpp"

namespace vc::calib {

namespace {
// [v]×, the cross-product matrix, row-major.
void cross_matrix(const double v[3], double out[9]) {
  const double m[9] = {0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0};
  std::copy(m, m + 9, out);
}
}  // namespace

math::Mat3d rodrigues(const math::Vec3d& rv, DenseMatrix* jacobian) {
  check_arg(std::isfinite(rv.x) && std::isfinite(rv.y) && std::isfinite(rv.z), "rodrigues", "rvec",
            "must be finite");
  const double theta = std::sqrt(rv.x * rv.x + rv.y * rv.y + rv.z * rv.z);
  if (jacobian) *jacobian = DenseMatrix(3, 9);
  if (theta < DBL_EPSILON) {
    if (jacobian) {
      // dR/dr_i at 0 is [e_i]×.
      for (int i = 0; i < 3; ++i) {
        double e[3] = {0, 0, 0}, m[9];
        e[i] = 1;
        cross_matrix(e, m);
        for (int k = 0; k < 9; ++k) (*jacobian)(i, k) = m[k];
      }
    }
    return math::Mat3d::identity();
  }
  const double c = std::cos(theta), s = std::sin(theta), c1 = 1 - c, itheta = 1 / theta;
  const double u[3] = {rv.x * itheta, rv.y * itheta, rv.z * itheta};
  double uut[9], ux[9];
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) uut[r * 3 + k] = u[r] * u[k];
  cross_matrix(u, ux);
  math::Mat3d rot;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k)
      rot(r, k) = (r == k ? c : 0.0) + c1 * uut[r * 3 + k] + s * ux[r * 3 + k];
  if (jacobian) {
    // dR/dr_i = u_i (-s I + s u uᵀ + c [u]×) + (1 - c)/θ (e_i uᵀ + u e_iᵀ - 2 u_i u uᵀ)
    //         + s/θ ([e_i]× - u_i [u]×)   (θ = |r|, du_j/dr_i = (δij - u_i u_j)/θ).
    for (int i = 0; i < 3; ++i) {
      double e[3] = {0, 0, 0}, ex[9];
      e[i] = 1;
      cross_matrix(e, ex);
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) {
          const int idx = r * 3 + k;
          const double eu = (r == i ? u[k] : 0.0) + (k == i ? u[r] : 0.0);
          (*jacobian)(i, idx) = u[i] * ((r == k ? -s : 0.0) + s * uut[idx] + c * ux[idx]) +
                                c1 * itheta * (eu - 2 * u[i] * uut[idx]) +
                                s * itheta * (ex[idx] - u[i] * ux[idx]);
        }
    }
  }
  return rot;
}

math::Vec3d rodrigues(const math::Mat3d& rotation, DenseMatrix* jacobian) {
  constexpr const char* op = "rodrigues";
  DenseMatrix a(3, 3);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const double v = rotation(r, c);
      check_arg(std::isfinite(v) && std::abs(v) <= 100, op, "rotation",
                "entries must be finite and within +-100");
      a(r, c) = v;
    }
  // The nearest rotation: U Vᵀ.
  const detail::Svd d = detail::svd(a);
  double rm[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double v = 0;
      for (int k = 0; k < 3; ++k) v += d.u(r, k) * d.v(c, k);
      rm[r][c] = v;
    }
  if (jacobian) *jacobian = DenseMatrix(9, 3);
  const double w[3] = {rm[2][1] - rm[1][2], rm[0][2] - rm[2][0], rm[1][0] - rm[0][1]};
  const double s = std::sqrt((w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) * 0.25);
  const double c = std::clamp((rm[0][0] + rm[1][1] + rm[2][2] - 1) * 0.5, -1.0, 1.0);
  const double theta = std::acos(c);
  if (s < 1e-5) {
    if (c > 0) {
      // θ ≈ 0: r = w θ / (2 sin θ) = w / 2 to within θ²/6 (below 2e-11 here). OpenCV returns
      // 0 in this branch, up to 1e-5 rad off; w / 2 keeps small rotations. dr/dR is that of the
      // skew part, as OpenCV's.
      if (jacobian) {
        const int plus[3] = {7, 2, 3}, minus[3] = {5, 6, 1};  // R21, R02, R10 / R12, R20, R01
        for (int i = 0; i < 3; ++i) {
          (*jacobian)(plus[i], i) = 0.5;
          (*jacobian)(minus[i], i) = -0.5;
        }
      }
      return {w[0] * 0.5, w[1] * 0.5, w[2] * 0.5};
    }
    // θ ≈ π: R ≈ 2 u uᵀ - I, so u uᵀ = (R + I) / 2; take the column with the largest
    // diagonal (the best conditioned) for the axis.
    int j = 0;
    for (int k = 1; k < 3; ++k)
      if (rm[k][k] > rm[j][j]) j = k;
    double u[3];
    for (int r = 0; r < 3; ++r) u[r] = (rm[r][j] + (r == j ? 1.0 : 0.0)) * 0.5;
    const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    return {u[0] / n * theta, u[1] / n * theta, u[2] / n * theta};
  }
  const double vth = 1 / (2 * s);
  if (jacobian) {
    // r_i = w_i θ / (2 sin θ), cos θ = (tr R - 1) / 2:
    // dr_i/dR_k = θ vth dw_i/dR_k + w_i (vth - θ vth cos θ / sin θ) dθ/dR_k,
    // dθ/dR_kk = -1 / (2 sin θ).
    const double dtheta = -0.5 / s;
    const double dfac = vth - theta * vth * c / s;
    const int plus[3] = {7, 2, 3}, minus[3] = {5, 6, 1};
    for (int i = 0; i < 3; ++i) {
      (*jacobian)(plus[i], i) += theta * vth;
      (*jacobian)(minus[i], i) -= theta * vth;
      for (int k : {0, 4, 8}) (*jacobian)(k, i) += w[i] * dfac * dtheta;
    }
  }
  const double f = vth * theta;
  return {w[0] * f, w[1] * f, w[2] * f};
}

}  // namespace vc::calib
