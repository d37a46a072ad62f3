// Convolution (vc::imgproc): a kernel slid over the image. correlate() is OpenCV's filter2D
// (the kernel as written); convolve() flips it first, as the definition of convolution does,
// so convolving with a kernel is correlating with the kernel turned by 180 degrees. A box
// blur, an emboss (not symmetric, so the flip shows), and a kernel that separates into a
// column times a row (two 1D passes instead of one 2D one).
#include <cstdio>

#include "example_support.hpp"
#include "vc/imgproc/convolve.hpp"
#include "vc/imgproc/kernel.hpp"

using namespace vc;
using namespace vc::imgproc;

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  const Image<u8> photo = example::input_picture(argc, argv);
  const Image<u8> grey = rgb_to_grey<u8>(photo.cview());
  const auto v = grey.cview();

  const Kernel box = normalised(parse_kernel("1,1,1,1,1;1,1,1,1,1;1,1,1,1,1;1,1,1,1,1;1,1,1,1,1"));
  const Kernel emboss = parse_kernel("-2,-1,0;-1,1,1;0,1,2");
  const Image<u8> boxed = correlate<u8>(v, box);
  const Image<u8> embossed = convolve<u8>(v, emboss);
  // convolve(I, k) == correlate(I, flip(k)).
  const Image<u8> via_flip = correlate<u8>(v, flipped(emboss));
  bool same = true;
  for (Index y = 0; y < grey.height(); ++y)
    for (Index x = 0; x < grey.width(); ++x) same = same && embossed.at(x, y) == via_flip.at(x, y);

  // 1 2 1 / 2 4 2 / 1 2 1 is (1 2 1) down times (1 2 1) across.
  const auto parts = separate_kernel(parse_kernel("1,2,1;2,4,2;1,2,1"));
  std::printf("convolve == correlate with the flipped kernel: %s; 3x3 binomial separable: %s\n",
              same ? "yes" : "no", parts ? "yes" : "no");

  const Image<u8> a = grey_to_rgb<u8>(v), b = grey_to_rgb<u8>(boxed.cview()),
                  c = grey_to_rgb<u8>(embossed.cview());
  out.save(
      "convolution", AnyImage(example::side_by_side({&a, &b, &c})), "Convolution",
      "grey picture; 5x5 box (mean) filter; emboss kernel -2 -1 0 / -1 1 1 / 0 1 2, convolved");
  return same && parts ? 0 : 1;
}
