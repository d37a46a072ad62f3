// Noise and the filters that remove it (vc::imgproc): Gaussian noise is best averaged away
// (a Gaussian blur), salt-and-pepper noise is removed by a median, which ignores the
// outliers a mean would smear; the bilateral filter smooths without blurring edges. PSNR
// says how close each result is to the clean picture.
#include <cstdio>

#include "example_support.hpp"
#include "vc/imgproc/bilateral.hpp"
#include "vc/imgproc/gaussian.hpp"
#include "vc/imgproc/median.hpp"
#include "vc/imgproc/noise.hpp"
#include "vc/imgproc/quality.hpp"

using namespace vc;
using namespace vc::imgproc;

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  const Image<u8> photo = example::input_picture(argc, argv);
  const auto v = photo.cview();

  const Image<u8> speckled = add_salt_pepper<u8>(v, 0.05, 7);
  const Image<u8> by_median = median_blur<u8>(speckled.cview(), 3);
  const Image<u8> by_gaussian = gaussian_blur<u8>(speckled.cview(), 1.0);
  const Image<u8> grainy = add_gaussian_noise<u8>(v, 20, 7);
  const Image<u8> by_bilateral = bilateral_filter(grainy.cview(), 9, 60, 5);

  const double p_noisy = psnr<u8>(v, speckled.cview()), p_median = psnr<u8>(v, by_median.cview()),
               p_gauss = psnr<u8>(v, by_gaussian.cview());
  std::printf("salt and pepper: %.1f dB; median 3x3 %.1f dB; Gaussian sigma 1 %.1f dB\n", p_noisy,
              p_median, p_gauss);
  std::printf("Gaussian noise: %.1f dB; bilateral %.1f dB\n", psnr<u8>(v, grainy.cview()),
              psnr<u8>(v, by_bilateral.cview()));
  out.save("noise_filters",
           AnyImage(example::side_by_side(
               {&speckled, &by_median, &by_gaussian, &grainy, &by_bilateral})),
           "Noise and filters",
           "salt and pepper (p = 0.05); its 3x3 median; its Gaussian blur (the outliers smeared); "
           "Gaussian noise sigma 20; bilateral filter 9, 60, 5");
  return p_median > p_gauss && p_median > p_noisy ? 0 : 1;
}
