#pragma once
// Synthetic noise from a seed, the same on every machine and at every thread count:
// row y draws from its own std::mt19937_64 seeded with splitmix64(seed ^ splitmix64(y)), and
// the numbers are made from the raw 64-bit outputs by formulas written here (not by
// std::*_distribution, whose algorithms differ between standard libraries):
//   uniform u = (bits >> 11) · 2^-53 in [0, 1);
//   normal  z = sqrt(-2 ln(1 - u1)) · cos(2π u2)   (Box & Muller 1958), one per element.
//
// add_salt_pepper: each pixel (all channels together) becomes 0 with probability p/2 and the
// type's full scale (255, 65535, 32767, 1.0) with probability p/2. p in [0, 1].
// add_gaussian_noise: each element gets + sigma · z, saturated (sigma ≥ 0, in pixel units).

#include <cstdint>

#include "vc/core/image.hpp"

namespace vc::imgproc {

template <PixelType T>
Image<T> add_salt_pepper(ImageView<const T> src, double probability, std::uint64_t seed);
template <PixelType T>
Image<T> add_gaussian_noise(ImageView<const T> src, double sigma, std::uint64_t seed);

}  // namespace vc::imgproc
