// Geometric transforms (vc::imgproc) by reverse mapping: every output pixel asks where it
// comes from in the input and interpolates there, so there are no holes. Enlarging with
// nearest, linear and cubic interpolation, shrinking by area averaging, a rotation about the
// centre and a perspective warp.
#include <cstdio>

#include "example_support.hpp"
#include "vc/imgproc/geometry.hpp"
#include "vc/imgproc/quality.hpp"
#include "vc/imgproc/resize.hpp"
#include "vc/imgproc/warp.hpp"

using namespace vc;
using namespace vc::imgproc;

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  const Image<u8> photo = example::input_picture(argc, argv);
  const auto v = photo.cview();
  const Index w = photo.width(), h = photo.height();

  // A small part enlarged 3.5 times: the interpolations differ most there.
  const Image<u8> part = resize<u8>(v.sub({w / 2, h / 2, w / 7, h / 7}), {w / 7, h / 7});
  const Size2 big{Index(3.5 * double(part.width())), Index(3.5 * double(part.height()))};
  const Image<u8> nearest = resize<u8>(part.cview(), big, Interpolation::Nearest);
  const Image<u8> linear = resize<u8>(part.cview(), big, Interpolation::Linear);
  const Image<u8> cubic = resize<u8>(part.cview(), big, Interpolation::Cubic);

  // Down by 2 with area averaging and up again: close to the original, not equal.
  const Image<u8> half = resize<u8>(v, {w / 2, h / 2}, Interpolation::Area);
  const Image<u8> again = resize<u8>(half.cview(), {w, h}, Interpolation::Linear);
  const double db = psnr<u8>(v, again.cview());

  RotateOptions ro;
  ro.warp.interp = Interpolation::Cubic;
  const Image<u8> turned = rotate<u8>(v, 30, ro);
  // A perspective warp (x, y) -> ((x + 0.25 y) / d, y / d) with d = 1 + 0.0015 y: rows further
  // down shrink towards the left edge, as if the picture leant back.
  const math::Mat3d tilt = math::Mat3d::from_rows(math::Vec3d(1, 0.25, 0), math::Vec3d(0, 1, 0),
                                                  math::Vec3d(0, 0.0015, 1));
  const Image<u8> tilted = warp_perspective<u8>(v, tilt);

  std::printf("area down by 2 and linear up again: PSNR %.1f dB\n", db);
  const Image<u8> row1 = example::side_by_side({&nearest, &linear, &cubic});
  out.save("geometric_transforms", AnyImage(example::side_by_side({&turned, &tilted})),
           "Geometric transforms",
           "rotated 30 degrees about the centre (cubic); a perspective warp");
  out.save("geometric_interpolation", AnyImage(row1.clone()), "Interpolation when enlarging",
           "a detail enlarged 3.5 times: nearest, bilinear, bicubic");
  return db > 20 ? 0 : 1;
}
