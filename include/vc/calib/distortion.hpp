#pragma once
// Lens distortion in the Brown–Conrady form as OpenCV orders its coefficients (Brown 1966,
// Conrady 1919; OpenCV's "distCoeffs"):
//   k1 k2 p1 p2 [k3 [k4 k5 k6 [s1 s2 s3 s4]]]          (4, 5, 8 or 12 numbers)
// acting on normalised image coordinates (x, y), r² = x² + y²:
//   radial = (1 + k1 r² + k2 r⁴ + k3 r⁶) / (1 + k4 r² + k5 r⁴ + k6 r⁶)      (the rational model)
//   x'' = x radial + 2 p1 x y + p2 (r² + 2 x²) + s1 r² + s2 r⁴             (tangential p1, p2,
//   y'' = y radial + p1 (r² + 2 y²) + 2 p2 x y + s3 r² + s4 r⁴              thin prism s1..s4)
// k1 < 0 is barrel distortion, k1 > 0 pincushion. OpenCV's tilted-sensor model (14
// coefficients, tauX, tauY) is not supported.

#include <array>
#include <span>
#include <vector>

#include "vc/calib/intrinsics.hpp"
#include "vc/calib/term_criteria.hpp"
#include "vc/math/mat.hpp"
#include "vc/math/vec.hpp"

namespace vc::calib {

class Distortion {
 public:
  enum Coefficient { K1, K2, P1, P2, K3, K4, K5, K6, S1, S2, S3, S4 };
  static constexpr int kMaxCoefficients = 12;

  // No distortion (0 coefficients).
  Distortion() = default;
  // 0, 4, 5, 8 or 12 finite coefficients in OpenCV's order; throws InvalidArgument naming `op`
  // and "distortion" otherwise (14 coefficients: Unsupported, the tilted model).
  explicit Distortion(std::span<const double> coefficients, const char* op = "Distortion");
  Distortion(std::initializer_list<double> coefficients)
      : Distortion(std::span<const double>(coefficients.begin(), coefficients.size())) {}

  // The coefficients as given (count() of them) — what OpenCV's distCoeffs would hold.
  std::span<const double> coefficients() const { return {c_.data(), std::size_t(count_)}; }
  int count() const { return count_; }
  // Coefficient i (0..11) with the ones not given as 0.
  double operator[](int i) const { return c_[std::size_t(i)]; }
  double& operator[](int i) { return c_[std::size_t(i)]; }
  // Widens to n (4, 5, 8 or 12) coefficients, the new ones 0.
  void resize(int n);
  bool is_zero() const;

  friend bool operator==(const Distortion&, const Distortion&) = default;

 private:
  std::array<double, kMaxCoefficients> c_{};
  int count_ = 0;
};

// The distorted normalised point (x'', y'') of an ideal one (x, y): the formula above.
math::Vec2d distort_normalised(const Distortion& d, math::Vec2d xy);

// Ideal pixels -> pixels seen through the lens: to_pixel(k, distort(to_normalised(k, p)))
// with the same K before and after (what `viscomp distort` applies to a coordinate).
std::vector<math::Vec2d> distort_points(std::span<const math::Vec2d> pixels, const Intrinsics& k,
                                        const Distortion& d);

struct UndistortPointsOptions {
  // OpenCV's undistortPoints default: 5 fixed-point iterations. With epsilon set, an iteration
  // also stops once the re-distorted point is within epsilon pixels of the input.
  TermCriteria criteria{5, std::nullopt};
  // Optional rectification R (applied to the normalised ray) and new camera P (3×3): with P
  // the output is in P's pixels, without it in normalised coordinates (as cv::undistortPoints).
  std::optional<math::Mat3d> r, p;
};

// cv::undistortPoints: observed pixels -> normalised ideal coordinates (or P's pixels). The
// inverse of the distortion has no closed form; as OpenCV, from x0 = (u - cx)/fx, ... it
// iterates x = (x0 - tangential(x)) / radial(x). With a distortion that folds the image the
// iteration need not converge; the result is then what the iterations reached (as OpenCV).
std::vector<math::Vec2d> undistort_points(std::span<const math::Vec2d> pixels, const Intrinsics& k,
                                          const Distortion& d,
                                          const UndistortPointsOptions& options = {});

}  // namespace vc::calib
