// Seeded noise: per-row generators so rows can run in parallel and still give the same bytes.
#include "vc/imgproc/noise.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc {

namespace {
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
std::mt19937_64 row_rng(std::uint64_t seed, Index y) {
  return std::mt19937_64(splitmix64(seed ^ splitmix64(std::uint64_t(y))));
}
double uniform(std::mt19937_64& g) {
  return double(g() >> 11) * 0x1.0p-53;
}
}  // namespace

template <PixelType T>
Image<T> add_salt_pepper(ImageView<const T> src, double p, std::uint64_t seed) {
  check_arg(p >= 0 && p <= 1, "add_salt_pepper", "probability", "must be in [0, 1]");
  Image<T> out(src.width(), src.height(), src.channels());
  const int ch = src.channels();
  const T hi = T(full_scale<T>());
  parallel_rows(src.height(), src.width(), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      std::mt19937_64 g = row_rng(seed, y);
      for (Index x = 0; x < src.width(); ++x) {
        const double u = uniform(g);
        for (int c = 0; c < ch; ++c)
          out.at(x, y, c) = u < p / 2 ? T(0) : u < p ? hi : src.at(x, y, c);
      }
    }
  });
  return out;
}

template <PixelType T>
Image<T> add_gaussian_noise(ImageView<const T> src, double sigma, std::uint64_t seed) {
  check_arg(std::isfinite(sigma) && sigma >= 0, "add_gaussian_noise", "sigma", "must be >= 0");
  Image<T> out(src.width(), src.height(), src.channels());
  parallel_rows(src.height(), src.width(), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      std::mt19937_64 g = row_rng(seed, y);
      for (Index i = 0; i < src.row_elements(); ++i) {
        const double u1 = uniform(g), u2 = uniform(g);
        const double z = std::sqrt(-2 * std::log(1 - u1)) * std::cos(2 * std::numbers::pi * u2);
        out.row(y)[i] = saturate<T>(double(src.row(y)[i]) + sigma * z);
      }
    }
  });
  return out;
}

#define VC_NOISE(T)                                                                \
  template Image<T> add_salt_pepper<T>(ImageView<const T>, double, std::uint64_t); \
  template Image<T> add_gaussian_noise<T>(ImageView<const T>, double, std::uint64_t);
VC_NOISE(u8)
VC_NOISE(u16)
VC_NOISE(s16)
VC_NOISE(f32)

}  // namespace vc::imgproc
