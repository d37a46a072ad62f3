// Images, views and conversion (vc::core, vc::io): an owning Image, views that share its
// pixels (a region of interest, a vertical flip by a negative stride), element-type
// conversion u8 -> f32 -> u8 (exact, since k / 255 * 255 rounds back to k), and a file round
// trip through PNG.
#include <cstdio>

#include "example_support.hpp"
#include "vc/imgproc/point_ops.hpp"

using namespace vc;

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  Image<u8> photo = example::input_picture(argc, argv);

  // A view is a window onto pixels it does not own: negating the centre of a copy through a
  // region-of-interest view changes only that rectangle of the copy.
  Image<u8> edited = photo.clone();
  const Index w = photo.width(), h = photo.height();
  ImageView<u8> centre = edited.view().sub({w / 4, h / 4, w / 2, h / 2});
  imgproc::negate<u8>(centre, centre);

  // A vertical flip costs nothing: the same pixels seen from the last row with a negative
  // stride. Copying it makes an ordinary image.
  Image<u8> flipped(w, h, 3);
  copy(photo.cview().flipped_vertically(), flipped.view());

  // u8 -> f32 in [0, 1] -> u8 is exact.
  const Image<f32> unit = convert_to<f32, u8>(photo.cview(), 1.f / 255.f);
  const Image<u8> back = convert_to<u8, f32>(unit.cview(), 255.f);
  int worst = 0;
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w * 3; ++x)
      worst = std::max(worst, std::abs(int(photo.row(y)[x]) - int(back.row(y)[x])));

  // PNG is lossless: what is written is read back bit for bit.
  const std::string png = out.dir + "/images_conversion_roundtrip.png";
  io::write_image(png, AnyImage(edited.clone()));
  const AnyImage reread = io::read_image(png);
  bool same = reread.holds<u8>() && reread.width() == w && reread.height() == h;
  for (Index y = 0; same && y < h; ++y)
    for (Index x = 0; x < w * 3; ++x) same = same && reread.get<u8>().row(y)[x] == edited.row(y)[x];
  std::remove(png.c_str());

  std::printf("u8 -> f32 -> u8: max |difference| %d; PNG round trip %s\n", worst,
              same ? "exact" : "DIFFERENT");
  out.save("images_conversion", AnyImage(example::side_by_side({&photo, &edited, &flipped})),
           "Images and views",
           "the picture; a copy negated through a region-of-interest view; a vertical flip made "
           "by a negative stride");
  return worst == 0 && same ? 0 : 1;
}
