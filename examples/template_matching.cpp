// Template matching (vc::imgproc, OpenCV's methods): slide a small picture over a big one and
// score every position. The normalised correlation coefficient subtracts each window's mean
// and divides by its spread, so a patch is found again even when its brightness changed.
#include <cstdio>

#include "example_support.hpp"
#include "vc/imgproc/point_ops.hpp"
#include "vc/imgproc/template_match.hpp"

using namespace vc;
using namespace vc::imgproc;

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  Image<u8> scene = example::input_picture(argc, argv);
  const Image<u8> grey = rgb_to_grey<u8>(scene.cview());

  // The template: a patch cut from the picture, then made darker and less contrasty.
  const Index tx = grey.width() * 5 / 8, ty = grey.height() / 2, tw = 48, th = 40;
  const Image<u8> patch = contrast<u8>(grey.cview().sub({tx, ty, tw, th}), 0.7, -20);

  const Image<f32> scores =
      match_template<u8>(grey.cview(), patch.cview(), MatchMethod::CCoeffNormed);
  const Match best = best_matches(scores.cview(), MatchMethod::CCoeffNormed, 1, tw, th).front();
  std::printf("patch cut at (%td, %td), found at (%td, %td), score %.3f\n", tx, ty, best.x, best.y,
              double(best.score));

  raster::draw_rect(scene.view(), {best.x, best.y, tw, th}, {255, 0, 0});
  raster::draw_rect(scene.view(), {best.x - 1, best.y - 1, tw + 2, th + 2}, {255, 255, 255});
  const Image<u8> show_scores =
      grey_to_rgb<u8>(convert_to<u8, f32>(scores.cview(), 127.5f, 127.5f).cview());
  const Image<u8> show_patch = grey_to_rgb<u8>(patch.cview());
  out.save("template_matching",
           AnyImage(example::side_by_side({&scene, &show_scores, &show_patch})),
           "Template matching",
           "the best match of the patch (right, darkened) boxed in red; the score of every "
           "position (normalised correlation coefficient, white = 1)");
  return best.x == tx && best.y == ty ? 0 : 1;
}
