// Gradients and edges (vc::imgproc): the Sobel derivatives in x and y, the gradient magnitude
// sqrt(gx^2 + gy^2), and Canny's detector (Canny 1986): Gaussian-smoothed gradient, thinned
// to one pixel by non-maximum suppression along the gradient direction, then hysteresis
// between a low and a high threshold so that strong edges carry weak ones along.
#include <cstdio>

#include "example_support.hpp"
#include "vc/imgproc/canny.hpp"
#include "vc/imgproc/gaussian.hpp"
#include "vc/imgproc/gradient.hpp"

using namespace vc;
using namespace vc::imgproc;

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  const Image<u8> photo = example::input_picture(argc, argv);
  const Image<u8> grey = rgb_to_grey<u8>(photo.cview());

  const Image<f32> gx = sobel<f32, u8>(grey.cview(), 1, 0), gy = sobel<f32, u8>(grey.cview(), 0, 1);
  const Image<f32> magnitude = gradient_magnitude<f32>(gx.cview(), gy.cview());
  // Signed derivatives shown around mid-grey; the magnitude scaled to fit a byte.
  const Image<u8> show_gx = convert_to<u8, f32>(gx.cview(), 0.25f, 128.f);
  const Image<u8> show_gy = convert_to<u8, f32>(gy.cview(), 0.25f, 128.f);
  const Image<u8> show_mag = convert_to<u8, f32>(magnitude.cview(), 0.25f);
  const Image<u8> blurred = gaussian_blur<u8>(grey.cview(), 1.4);
  const Image<u8> edges = canny(blurred.cview(), 40, 120);

  // The edge map is binary: 255 on an edge, 0 elsewhere.
  long long on = 0, other = 0;
  for (Index y = 0; y < edges.height(); ++y)
    for (Index x = 0; x < edges.width(); ++x) {
      const u8 e = edges.at(x, y);
      on += e == 255;
      other += e != 0 && e != 255;
    }
  std::printf("Canny: %lld edge pixels\n", on);

  const Image<u8> a = grey_to_rgb<u8>(show_gx.cview()), b = grey_to_rgb<u8>(show_gy.cview()),
                  c = grey_to_rgb<u8>(show_mag.cview()), d = grey_to_rgb<u8>(edges.cview());
  out.save("edges", AnyImage(example::side_by_side({&a, &b, &c, &d})), "Gradients and edges",
           "Sobel gx and gy (mid-grey is 0); gradient magnitude; Canny 40 / 120 after a "
           "Gaussian blur of sigma 1.4");
  return on > 0 && other == 0 ? 0 : 1;
}
