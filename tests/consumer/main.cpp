// The consumer check: make an image, convert it to float and back, draw on it, write a PNG,
// read it back and compare. Exits 0 when everything round-trips.
//   app OUT.png
#include <cstdio>

#include "vc/core/convert.hpp"
#include "vc/io/image_io.hpp"
#include "vc/raster/draw.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: app OUT.png\n");
    return 2;
  }
  try {
    vc::Image<vc::u8> img(64, 48, 3);
    for (vc::Index y = 0; y < img.height(); ++y)
      for (vc::Index x = 0; x < img.width(); ++x)
        for (int c = 0; c < 3; ++c) img.at(x, y, c) = vc::u8((x * 4 + y * 5 + c * 60) % 256);
    vc::raster::draw_line(img.view(), {0, 0}, {63, 47}, {255, 255, 255});
    const auto f = vc::convert_to<vc::f32, vc::u8>(img.cview(), 1.f / 255.f);
    vc::AnyImage back(vc::convert_to<vc::u8, vc::f32>(f.cview(), 255.f));
    vc::io::write_image(argv[1], back);
    const vc::AnyImage read = vc::io::read_image(argv[1]);
    const auto& r = read.get<vc::u8>();
    for (vc::Index y = 0; y < img.height(); ++y)
      for (vc::Index x = 0; x < img.width(); ++x)
        for (int c = 0; c < 3; ++c)
          if (r.at(x, y, c) != img.at(x, y, c)) {
            std::fprintf(stderr, "app: pixel (%td, %td) changed\n", x, y);
            return 1;
          }
    std::printf("consumer ok: %tdx%td written to %s (SIMD %s)\n", r.width(), r.height(), argv[1],
                vc::simd_target_name());
    return 0;
  } catch (const vc::Error& e) {
    std::fprintf(stderr, "app: %s\n", e.what());
    return 1;
  }
}
