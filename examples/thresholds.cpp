// Thresholds (vc::imgproc): a fixed global threshold, Otsu's (the T that maximises the
// between-class variance of the histogram, Otsu 1979), and an adaptive threshold that
// compares each pixel with a Gaussian-weighted mean of its neighbourhood — the one that
// survives uneven lighting.
#include <cstdio>

#include "example_support.hpp"
#include "vc/imgproc/threshold.hpp"

using namespace vc;
using namespace vc::imgproc;

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  const Image<u8> photo = example::input_picture(argc, argv);
  const Image<u8> grey = rgb_to_grey<u8>(photo.cview());
  // Uneven lighting: a ramp from dark on the left to bright on the right.
  Image<u8> lit(grey.width(), grey.height(), 1);
  for (Index y = 0; y < grey.height(); ++y)
    for (Index x = 0; x < grey.width(); ++x)
      lit.at(x, y) = u8(grey.at(x, y) * (40 + 60 * x / grey.width()) / 100);

  const Image<u8> fixed = threshold<u8>(lit.cview(), 100, 255);
  const int t = otsu_threshold(lit.cview());
  const Image<u8> otsu = threshold<u8>(lit.cview(), t, 255);
  const Image<u8> adaptive =
      adaptive_threshold(lit.cview(), 255, AdaptiveMethod::Gaussian, ThresholdMode::Binary, 25, 5);

  std::printf("Otsu's threshold: %d\n", t);
  const Image<u8> a = grey_to_rgb<u8>(lit.cview()), b = grey_to_rgb<u8>(fixed.cview()),
                  c = grey_to_rgb<u8>(otsu.cview()), d = grey_to_rgb<u8>(adaptive.cview());
  out.save("thresholds", AnyImage(example::side_by_side({&a, &b, &c, &d})), "Thresholds",
           "unevenly lit grey picture; fixed T = 100; Otsu T = " + std::to_string(t) +
               "; adaptive Gaussian, block 25, C 5");
  return t > 0 && t < 255 ? 0 : 1;
}
