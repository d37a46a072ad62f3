// The pkg-config half of the consumer check: compiled with
//   c++ pkgconfig_main.cpp $(pkg-config --cflags --libs viscomp)
#include <cstdio>

#include "vc/core/convert.hpp"
#include "vc/io/image_io.hpp"

int main() {
  vc::Image<vc::u8> img(8, 8, 1);
  vc::fill(img.view(), 200.0);
  const auto png = vc::io::encode_image(vc::AnyImage(img.clone()), vc::io::ImageFormat::Png);
  const auto back = vc::io::decode_image(png, "memory.png");
  const bool ok = back.get<vc::u8>().at(3, 3) == 200;
  std::printf("pkg-config consumer %s (%zu bytes of PNG)\n", ok ? "ok" : "FAILED", png.size());
  return ok ? 0 : 1;
}
