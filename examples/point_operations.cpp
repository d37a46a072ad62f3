// Point operations (vc::imgproc): each output pixel depends on the input pixel alone —
// negative, brightness, contrast (gain and bias, clipped, never wrapped), gamma, solarise and
// a look-up table (an S-curve computed once for all 256 values).
#include <cmath>
#include <cstdio>

#include "example_support.hpp"
#include "vc/imgproc/lut.hpp"
#include "vc/imgproc/point_ops.hpp"

using namespace vc;
using namespace vc::imgproc;

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  const Image<u8> photo = example::input_picture(argc, argv);
  const auto v = photo.cview();

  const Image<u8> negative = negate<u8>(v);
  const Image<u8> brighter = brightness<u8>(v, 60);
  const Image<u8> contrasty = contrast<u8>(v, 1.8, -100);
  const Image<u8> gamma_half = gamma<u8>(v, 0.5);

  // Any point operation on 8 bits is a table of 256 entries: here a smooth S-curve.
  std::vector<u8> s_curve(256);
  for (int i = 0; i < 256; ++i)
    s_curve[std::size_t(i)] = u8(std::lround(255 / (1 + std::exp(-(i - 128) / 24.0))));
  const Image<u8> curved = apply_lut(v, s_curve);

  // Negating twice is the identity.
  const Image<u8> twice = negate<u8>(negative.cview());
  bool identity = true;
  for (Index y = 0; y < photo.height(); ++y)
    for (Index x = 0; x < photo.row_elements(); ++x)
      identity = identity && twice.row(y)[x] == photo.row(y)[x];

  std::printf("negate(negate(I)) == I: %s\n", identity ? "yes" : "no");
  out.save(
      "point_operations",
      AnyImage(example::side_by_side({&negative, &brighter, &contrasty, &gamma_half, &curved})),
      "Point operations",
      "negative; brightness +60; contrast x1.8 - 100 (clipped); gamma 0.5; an S-curve "
      "look-up table");
  return identity ? 0 : 1;
}
