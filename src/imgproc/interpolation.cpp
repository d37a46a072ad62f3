// Interpolation kernels (interpolation.hpp).
#include "vc/imgproc/interpolation.hpp"

#include <cfloat>
#include <cmath>

namespace vc::imgproc {

std::string_view to_string(Interpolation i) {
  switch (i) {
    case Interpolation::Nearest:
      return "nearest";
    case Interpolation::Linear:
      return "linear";
    case Interpolation::Cubic:
      return "cubic";
    case Interpolation::Lanczos4:
      return "lanczos";
    case Interpolation::Area:
      return "area";
  }
  return "?";
}

std::optional<Interpolation> parse_interpolation(std::string_view n) {
  if (n == "nearest") return Interpolation::Nearest;
  if (n == "linear" || n == "bilinear") return Interpolation::Linear;
  if (n == "cubic" || n == "bicubic") return Interpolation::Cubic;
  if (n == "lanczos" || n == "lanczos4") return Interpolation::Lanczos4;
  if (n == "area") return Interpolation::Area;
  return std::nullopt;
}

int kernel_taps(Interpolation i) {
  switch (i) {
    case Interpolation::Nearest:
      return 1;
    case Interpolation::Cubic:
      return 4;
    case Interpolation::Lanczos4:
      return 8;
    default:
      return 2;
  }
}

void linear_weights(float t, float* w) {
  w[0] = 1.f - t;
  w[1] = t;
}

// Keys' kernel in Horner form: the outer taps (distance 1 + t and 2 - t) use the branch for
// 1 <= |x| < 2, the inner ones the branch for |x| < 1; the last weight is 1 minus the others
// so the four always sum to one.
void cubic_weights(float t, float* w) {
  const float a = -0.75f;
  w[0] = ((a * (t + 1) - 5 * a) * (t + 1) + 8 * a) * (t + 1) - 4 * a;
  w[1] = ((a + 2) * t - (a + 3)) * t * t + 1;
  w[2] = ((a + 2) * (1 - t) - (a + 3)) * (1 - t) * (1 - t) + 1;
  w[3] = 1.f - w[0] - w[1] - w[2];
}

// sinc(x) sinc(x / 4) at x = t + 3 - k, evaluated as sin(pi x / 4) sin(pi x) 16 / (pi x)^2
// by the angle-sum identity from one sine and cosine (sin(pi x) is ±sin(pi (t + 3)) and
// sin(pi x / 4) steps by 45°), then normalised.
void lanczos4_weights(float t, float* w) {
  if (t < FLT_EPSILON) {
    for (int k = 0; k < 8; ++k) w[k] = 0;
    w[3] = 1;
    return;
  }
  constexpr double s45 = 0.70710678118654752440084436210485;
  constexpr double cs[8][2] = {{1, 0},  {-s45, -s45}, {0, 1},  {s45, -s45},
                               {-1, 0}, {s45, s45},   {0, -1}, {-s45, s45}};
  const double y0 = -(t + 3) * M_PI * 0.25, s0 = std::sin(y0), c0 = std::cos(y0);
  float sum = 0;
  for (int k = 0; k < 8; ++k) {
    const double y = -(t + 3 - k) * M_PI * 0.25;
    w[k] = float((cs[k][0] * s0 + cs[k][1] * c0) / (y * y));
    sum += w[k];
  }
  sum = 1.f / sum;
  for (int k = 0; k < 8; ++k) w[k] *= sum;
}

}  // namespace vc::imgproc
