// viscomp demo section "Image processing: filters, edges, matching" (imgproc2).
#include <fmt/format.h>

#include "demo.hpp"
#include "vc/core/convert.hpp"
#include "vc/core/saturate.hpp"
#include "vc/imgproc/canny.hpp"
#include "vc/imgproc/colour.hpp"
#include "vc/imgproc/edges.hpp"
#include "vc/imgproc/filter.hpp"
#include "vc/imgproc/gradient.hpp"
#include "vc/imgproc/noise.hpp"
#include "vc/imgproc/quality.hpp"
#include "vc/imgproc/sharpen.hpp"
#include "vc/imgproc/template_match.hpp"

namespace vc::cli::demo_imgproc2 {
namespace {

void pictures(DemoGallery& g) {
  using namespace imgproc;
  const Image<u8> card_rgb = demo_test_card();
  const Image<u8> grey = rgb_to_grey<u8>(card_rgb.view());
  const auto v = grey.view();
  g.add("Gaussian blur, sigma 2 (bit-exact with OpenCV)", "ip2_gaussian.png",
        AnyImage(gaussian_blur<u8>(v, 2.0)), "",
        "viscomp blur ip1_grey.png ip2_gaussian.png --gaussian 2");
  const Image<u8> sp = add_salt_pepper<u8>(v, 0.05, 1);
  const Image<u8> med = median_blur<u8>(sp.view(), 3);
  g.add("Salt and pepper noise, p = 0.05", "ip2_salt_pepper.png", AnyImage(sp.clone()), "",
        "viscomp noise ip1_grey.png ip2_salt_pepper.png --salt-pepper 0.05 --seed 1");
  g.add("... removed by a 3×3 median", "ip2_median.png", AnyImage(med.clone()),
        fmt::format("PSNR {:.1f} dB -> {:.1f} dB", psnr<u8>(v, sp.view()), psnr<u8>(v, med.view())),
        "viscomp blur ip2_salt_pepper.png ip2_median.png --median 3");
  g.add("Bilateral filter 9, 75, 75", "ip2_bilateral.png",
        AnyImage(bilateral_filter(sp.view(), 9, 75, 75)), "",
        "viscomp blur ip2_salt_pepper.png ip2_bilateral.png --bilateral 9,75,75");
  g.add("Unsharp mask, amount 1.5, sigma 2", "ip2_sharpen.png",
        AnyImage(unsharp_mask<u8>(v, 1.5, 2.0)), "",
        "viscomp sharpen ip1_grey.png ip2_sharpen.png --amount 1.5 --sigma 2");
  const Image<f32> gx = sobel<f32, u8>(v, 1, 0), gy = sobel<f32, u8>(v, 0, 1);
  g.add("Sobel gradient magnitude (L2)", "ip2_sobel_magnitude.png",
        AnyImage(convert_to<u8, f32>(gradient_magnitude<f32>(gx.view(), gy.view()).view(), 0.25f)));
  g.add("Course edge map: |gx| > 100 OR |gy| > 100 (Sobel)", "ip2_edge_map.png",
        AnyImage(edge_map<u8>(v, EdgeOperator::Sobel, 100)), "",
        "viscomp edges ip1_grey.png ip2_edge_map.png --op sobel --threshold 100");
  g.add("Canny 50 / 150 (OpenCV defaults: aperture 3, L1)", "ip2_canny.png",
        AnyImage(canny(v, 50, 150)), "",
        "viscomp canny ip1_grey.png ip2_canny.png --low 50 --high 150");
  // Template matching: a patch of the card found again.
  const Index tx = 300, ty = 200, tw = 40, th = 30;
  Image<u8> tpl(tw, th, 1);
  for (Index y = 0; y < th; ++y)
    for (Index x = 0; x < tw; ++x) tpl.at(x, y) = grey.at(tx + x, ty + y);
  const Image<f32> s = match_template<u8>(v, tpl.view(), MatchMethod::CCoeffNormed);
  const auto best = best_matches(s.view(), MatchMethod::CCoeffNormed, 1, tw, th).front();
  Image<u8> scores = convert_to<u8, f32>(s.view(), 127.5f, 127.5f);
  g.add("Template matching scores (normalised correlation coefficient)", "ip2_match_scores.png",
        AnyImage(std::move(scores)),
        fmt::format("best match at ({}, {}), score {:.3f}; the patch was cut at ({}, {})", best.x,
                    best.y, best.score, tx, ty));
}

const bool registered =
    register_demo_section({"Image processing: filters, edges, template matching", 45, pictures});

}  // namespace
}  // namespace vc::cli::demo_imgproc2
