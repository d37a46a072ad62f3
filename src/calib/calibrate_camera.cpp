// calibrate_camera: closed-form start, per-view poses, then Levenberg–Marquardt over every
// parameter (calibrate.hpp).
#include <algorithm>
#include <cmath>

#include "initial_intrinsics.hpp"
#include "levenberg_marquardt.hpp"
#include "linalg.hpp"
#include "projection_kernel.hpp"
#include "vc/calib/calibrate.hpp"
#include "vc/calib/homography.hpp"
#include "vc/calib/rodrigues.hpp"
#include "vc/core/error.hpp"

namespace vc::calib {

namespace {

constexpr const char* kOp = "calibrate_camera";
// The parameter vector: fx fy cx cy, the 12 coefficients, then rvec, tvec per view.
constexpr int kNumIntrinsics = 16;
constexpr int kDist = 4;

void check_views(std::span<const std::vector<math::Vec3d>> object,
                 std::span<const std::vector<math::Vec2d>> image, Size2 size) {
  check_arg(size.width >= 1 && size.height >= 1, kOp, "image_size", "must be at least 1 × 1");
  check_arg(!object.empty(), kOp, "object", "needs at least one view");
  check_arg(object.size() == image.size(), kOp, "image", "must have as many views as object");
  for (std::size_t v = 0; v < object.size(); ++v) {
    check_arg(object[v].size() == image[v].size(), kOp, "image",
              "view " + std::to_string(v) + " has not as many points as its object");
    check_arg(object[v].size() >= 4, kOp, "object",
              "view " + std::to_string(v) + " has fewer than 4 points");
    for (std::size_t i = 0; i < object[v].size(); ++i) {
      const auto& p = object[v][i];
      const auto& q = image[v][i];
      check_arg(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), kOp, "object",
                "has a non-finite point");
      check_arg(std::isfinite(q.x) && std::isfinite(q.y), kOp, "image", "has a non-finite point");
    }
  }
}

// The sum of squared pixel errors of one view and, with jac, its rows of the Jacobian
// (columns: the 16 intrinsics, then the view's 6 at `pose_col`).
void view_residuals(std::span<const double> q, std::span<const math::Vec3d> obj,
                    std::span<const math::Vec2d> img, Index pose_col, Index row0, double aspect,
                    bool fix_aspect, std::vector<double>& r, DenseMatrix* jac) {
  Intrinsics k{q[0], q[1], q[2], q[3], 0};
  if (fix_aspect) k.fx = k.fy * aspect;
  Distortion d(std::span<const double>(q.data() + kDist, 12));
  const double* pv = q.data() + pose_col;
  const detail::PoseRotation pr = detail::pose_rotation(pv, pv + 3, jac);
  for (std::size_t i = 0; i < obj.size(); ++i) {
    const double X[3] = {obj[i].x, obj[i].y, obj[i].z};
    double uv[2];
    detail::PointDerivatives der;
    detail::project_one(pr.rot, pr.t, X, k, d, uv, jac ? &der : nullptr);
    const Index row = row0 + 2 * Index(i);
    r[std::size_t(row)] = uv[0] - img[i].x;
    r[std::size_t(row + 1)] = uv[1] - img[i].y;
    if (!jac) continue;
    for (int a = 0; a < 2; ++a) {
      double* jr = jac->row(row + a);
      jr[0] = der.df[a][0];
      jr[1] = der.df[a][1];
      if (fix_aspect) jr[1] += jr[0] * aspect;  // fx = aspect · fy
      jr[2] = a == 0 ? 1 : 0;
      jr[3] = a == 1 ? 1 : 0;
      for (int c = 0; c < 12; ++c) jr[kDist + c] = der.dk[a][c];
    }
    double dpose[2][6];
    detail::pose_derivatives(der, pr, X, dpose);
    for (int a = 0; a < 2; ++a)
      for (int c = 0; c < 6; ++c) jac->row(row + a)[pose_col + c] = dpose[a][c];
  }
}

}  // namespace

Calibration calibrate_camera(std::span<const std::vector<math::Vec3d>> object,
                             std::span<const std::vector<math::Vec2d>> image, Size2 size,
                             const CalibrateOptions& o) {
  check_views(object, image, size);
  const Index nv = Index(object.size());
  Index total = 0;
  for (const auto& v : object) total += Index(v.size());
  check_arg(total <= (Index(1) << 20), kOp, "object", "at most 2^20 points in all");
  const int ncoef = o.thin_prism_model ? 12 : o.rational_model ? 8 : 5;

  // The start.
  Intrinsics k;
  Distortion dist;
  dist.resize(12);
  if (o.use_intrinsic_guess) {
    check_intrinsics(o.guess, kOp);
    k = o.guess;
    check_arg(k.cx >= 0 && k.cx < double(size.width) && k.cy >= 0 && k.cy < double(size.height),
              kOp, "guess", "the principal point must lie in the image");
    for (int i = 0; i < o.guess_distortion.count(); ++i) dist[i] = o.guess_distortion[i];
  } else {
    std::vector<math::Mat3d> hs;
    for (Index v = 0; v < nv; ++v) {
      const auto& obj = object[std::size_t(v)];
      std::vector<math::Vec2d> plane;
      for (const auto& p : obj) {
        check_arg(std::abs(p.z) <= 1e-5, kOp, "object",
                  "a target that is not planar (z = 0) needs an intrinsic guess");
        plane.push_back({p.x, p.y});
      }
      hs.push_back(find_homography(plane, image[std::size_t(v)]));
    }
    std::optional<Intrinsics> z;
    if (!o.fix_principal_point) z = detail::zhang_intrinsics(hs, size);
    k = z ? *z : detail::centred_intrinsics(hs, size, kOp);
    if (o.fix_aspect_ratio) k.fx = k.fy = (k.fx + k.fy) * 0.5;
  }
  k.skew = 0;
  if (o.fix_focal_length) check_intrinsics(k, kOp);
  const double aspect = k.fx / k.fy;

  // Each view's pose through the starting camera.
  std::vector<double> params(std::size_t(kNumIntrinsics + 6 * nv));
  params[0] = k.fx;
  params[1] = k.fy;
  params[2] = k.cx;
  params[3] = k.cy;
  if (o.zero_tangent_dist) dist[Distortion::P1] = dist[Distortion::P2] = 0;
  for (int i = ncoef; i < 12; ++i) dist[i] = 0;
  for (int i = 0; i < 12; ++i) params[std::size_t(kDist + i)] = dist[i];
  for (Index v = 0; v < nv; ++v) {
    Distortion dv(std::span<const double>(params.data() + kDist, 12));
    const Pose p = solve_pnp(object[std::size_t(v)], image[std::size_t(v)], k, dv);
    double* pv = params.data() + kNumIntrinsics + 6 * v;
    pv[0] = p.rvec.x;
    pv[1] = p.rvec.y;
    pv[2] = p.rvec.z;
    pv[3] = p.tvec.x;
    pv[4] = p.tvec.y;
    pv[5] = p.tvec.z;
  }

  // Which parameters move (OpenCV's masks).
  std::vector<unsigned char> mask(params.size(), 1);
  if (o.fix_focal_length) mask[0] = mask[1] = 0;
  if (o.fix_aspect_ratio) mask[0] = 0;
  if (o.fix_principal_point) mask[2] = mask[3] = 0;
  if (o.zero_tangent_dist) mask[kDist + Distortion::P1] = mask[kDist + Distortion::P2] = 0;
  const int k_index[6] = {Distortion::K1, Distortion::K2, Distortion::K3,
                          Distortion::K4, Distortion::K5, Distortion::K6};
  for (int i = 0; i < 6; ++i)
    if (o.fix_k[std::size_t(i)]) mask[std::size_t(kDist + k_index[i])] = 0;
  if (!o.rational_model)
    for (int i = Distortion::K4; i <= Distortion::K6; ++i) mask[std::size_t(kDist + i)] = 0;
  if (!o.thin_prism_model)
    for (int i = Distortion::S1; i <= Distortion::S4; ++i) mask[std::size_t(kDist + i)] = 0;

  std::vector<Index> first_row(std::size_t(nv) + 1, 0);
  for (Index v = 0; v < nv; ++v)
    first_row[std::size_t(v + 1)] =
        first_row[std::size_t(v)] + 2 * Index(object[std::size_t(v)].size());
  const Index nres = first_row.back();
  detail::DenseLmProblem problem(
      [&](std::span<const double> q, std::vector<double>& r, DenseMatrix* jac) {
        r.assign(std::size_t(nres), 0.0);
        if (jac) *jac = DenseMatrix(nres, Index(q.size()));
        for (Index v = 0; v < nv; ++v)
          view_residuals(q, object[std::size_t(v)], image[std::size_t(v)], kNumIntrinsics + 6 * v,
                         first_row[std::size_t(v)], aspect, o.fix_aspect_ratio, r, jac);
      });
  Calibration out;
  out.iterations = detail::levenberg_marquardt(problem, params, mask, o.criteria).iterations;
  for (double p : params)
    check_arg(std::isfinite(p), kOp, "object", "the solution is not finite (degenerate views)");
  if (o.fix_aspect_ratio) params[0] = params[1] * aspect;

  out.camera = {params[0], params[1], params[2], params[3], 0};
  check_arg(out.camera.fx > 0 && out.camera.fy > 0, kOp, "object",
            "the views give no camera (negative focal length)");
  out.distortion = Distortion(std::span<const double>(params.data() + kDist, std::size_t(ncoef)));
  // The final residuals and Jacobian: the errors and the standard deviations.
  std::vector<double> r(static_cast<std::size_t>(nres), 0.0);
  DenseMatrix jac(nres, Index(params.size()));
  double err_all = 0;
  out.view_errors.resize(std::size_t(nv));
  for (Index v = 0; v < nv; ++v) {
    view_residuals(params, object[std::size_t(v)], image[std::size_t(v)], kNumIntrinsics + 6 * v,
                   first_row[std::size_t(v)], aspect, o.fix_aspect_ratio, r, &jac);
    double e = 0;
    for (Index i = first_row[std::size_t(v)]; i < first_row[std::size_t(v + 1)]; ++i)
      e += r[std::size_t(i)] * r[std::size_t(i)];
    err_all += e;
    out.view_errors[std::size_t(v)] = std::sqrt(e / double(object[std::size_t(v)].size()));
    const double* pv = params.data() + kNumIntrinsics + 6 * v;
    out.poses.push_back({{pv[0], pv[1], pv[2]}, {pv[3], pv[4], pv[5]}});
  }
  out.rms = std::sqrt(err_all / double(total));

  // Standard deviations: sigma² (JᵀJ)⁻¹ over the free parameters.
  std::vector<Index> free;
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) free.push_back(Index(i));
  const Index nf = Index(free.size());
  const DenseMatrix jtj = detail::gram(jac);
  DenseMatrix sub(nf, nf);
  for (Index i = 0; i < nf; ++i)
    for (Index j = 0; j < nf; ++j) sub(i, j) = jtj(free[std::size_t(i)], free[std::size_t(j)]);
  // Views that do not determine the camera — boards all parallel (Zhang 2000 §3.3: then the
  // focal length, and with a free principal point K, trades off against the poses and the
  // distortion) — leave JᵀJ singular or nearly: 1 px of corner noise would then move fy by
  // more than fy, or cx, cy by more than the image. That is the test, whatever the noise.
  {
    const Index limits[3][2] = {{1, 0}, {2, size.width}, {3, size.height}};
    for (const auto& [param, extent] : limits) {
      const auto at = std::find(free.begin(), free.end(), param);
      if (at == free.end()) continue;
      std::vector<double> e(static_cast<std::size_t>(nf), 0.0);
      e[std::size_t(at - free.begin())] = 1;
      DenseMatrix chol = sub;
      const bool pd = detail::cholesky_solve(chol, e);
      const double sd = pd ? std::sqrt(std::max(e[std::size_t(at - free.begin())], 0.0)) : INFINITY;
      const double limit = param == 1 ? params[1] : double(extent);
      check_arg(sd < limit, kOp, "object",
                "the views do not determine the camera (are all the boards parallel?)");
    }
  }
  const DenseMatrix inv = detail::pseudo_inverse(sub);
  // OpenCV divides by the number of points, not of residuals (twice as many): its convention,
  // kept so that the deviations are calibrateCameraExtended's (√2 larger than with residuals).
  const double sigma2 = total > nf ? err_all / double(total - nf) : 0;
  std::vector<double> sd(params.size(), 0.0);
  for (Index i = 0; i < nf; ++i)
    sd[std::size_t(free[std::size_t(i)])] = std::sqrt(std::max(inv(i, i), 0.0) * sigma2);
  for (int i = 0; i < kNumIntrinsics; ++i) out.std_intrinsics[std::size_t(i)] = sd[std::size_t(i)];
  for (Index v = 0; v < nv; ++v) {
    std::array<double, 6> e{};
    for (int i = 0; i < 6; ++i) e[std::size_t(i)] = sd[std::size_t(kNumIntrinsics + 6 * v + i)];
    out.std_extrinsics.push_back(e);
  }
  return out;
}

}  // namespace vc::calib
