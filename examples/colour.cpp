// Colour spaces (vc::imgproc, OpenCV's ranges for 8 bits): RGB to HSV, where hue is an angle
// (stored as H/2 so that 0..360 degrees fits a byte), a hue rotation done there and back,
// and CIE L*a*b*, whose L* is lightness as the eye sees it.
#include <cstdio>

#include "example_support.hpp"
#include "vc/imgproc/channels.hpp"

using namespace vc;
using namespace vc::imgproc;

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  const Image<u8> photo = example::input_picture(argc, argv);

  // Hue rotation by 120 degrees: in HSV only the H channel changes (60 in H/2 units).
  Image<u8> hsv = convert_colour<u8>(photo.cview(), ColourSpace::Rgb, ColourSpace::Hsv);
  for (Index y = 0; y < hsv.height(); ++y)
    for (Index x = 0; x < hsv.width(); ++x) hsv.at(x, y, 0) = u8((hsv.at(x, y, 0) + 60) % 180);
  const Image<u8> rotated = convert_colour<u8>(hsv.cview(), ColourSpace::Hsv, ColourSpace::Rgb);

  // RGB -> HSV -> RGB: 8-bit hue has 180 steps, so the round trip is close, not exact.
  const Image<u8> hsv0 = convert_colour<u8>(photo.cview(), ColourSpace::Rgb, ColourSpace::Hsv);
  const Image<u8> back = convert_colour<u8>(hsv0.cview(), ColourSpace::Hsv, ColourSpace::Rgb);
  int worst = 0;
  for (Index y = 0; y < photo.height(); ++y)
    for (Index x = 0; x < photo.row_elements(); ++x)
      worst = std::max(worst, std::abs(int(photo.row(y)[x]) - int(back.row(y)[x])));

  // L* of L*a*b*: lightness, as grey.
  const Image<u8> lab = convert_colour<u8>(photo.cview(), ColourSpace::Rgb, ColourSpace::Lab);
  const Image<u8> lightness = grey_to_rgb<u8>(extract_channel<u8>(lab.cview(), 0).cview());
  const Image<u8> saturation = grey_to_rgb<u8>(extract_channel<u8>(hsv0.cview(), 1).cview());

  std::printf("RGB -> HSV -> RGB: max |difference| %d\n", worst);
  out.save("colour", AnyImage(example::side_by_side({&photo, &rotated, &saturation, &lightness})),
           "Colour spaces",
           "the picture; hue rotated by 120 degrees in HSV; HSV saturation; CIE L* lightness");
  return worst <= 8 ? 0 : 1;
}
