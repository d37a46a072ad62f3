#pragma once
// What every example shares, and nothing more: where its picture goes and the picture it
// starts from.
//
//   example OUT_DIR [IMAGE]
//
// writes OUT_DIR/<name>.png and OUT_DIR/<name>.txt (title, caption and the command, a line
// each: the gallery of `viscomp demo` shows them). The image examples work on IMAGE when one
// is given (any photograph), or on a synthetic picture made here so that they run anywhere.

#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <type_traits>

#include "vc/core/convert.hpp"
#include "vc/imgproc/colour.hpp"
#include "vc/io/image_io.hpp"
#include "vc/raster/draw.hpp"

namespace example {

struct Output {
  std::string dir = ".";
  std::string program;

  // Writes the picture and its caption file; prints where they went.
  void save(const std::string& name, const vc::AnyImage& picture, const std::string& title,
            const std::string& caption) const {
    const std::string png = dir + "/" + name + ".png";
    vc::io::write_image(png, picture);
    std::ofstream(dir + "/" + name + ".txt") << title << "\n"
                                             << caption << "\n"
                                             << program << " OUT_DIR [IMAGE]\n";
    std::printf("wrote %s\n", png.c_str());
  }
};

inline Output output(int argc, char** argv) {
  Output out;
  if (argc > 1) out.dir = argv[1];
  const std::string path = argv[0];
  out.program = path.substr(path.find_last_of('/') + 1);
  return out;
}

// A 480×320 RGB picture with what image processing needs to show something: a sky gradient,
// a horizon, bright and dark discs, a textured rectangle and fine stripes.
inline vc::Image<vc::u8> synthetic_picture() {
  using vc::Index;
  vc::Image<vc::u8> img(480, 320, 3);
  for (Index y = 0; y < img.height(); ++y)
    for (Index x = 0; x < img.width(); ++x) {
      const bool sky = y < 150 + x / 12;
      img.at(x, y, 0) = vc::u8(sky ? 90 + y / 3 : 70 + (x * y) % 23);
      img.at(x, y, 1) = vc::u8(sky ? 140 + y / 4 : 110 + (x + y) % 17);
      img.at(x, y, 2) = vc::u8(sky ? 220 - y / 5 : 60);
    }
  vc::raster::fill_circle(img.view(), {380, 70}, 38, {255, 236, 160});
  vc::raster::fill_circle(img.view(), {120, 240}, 45, {30, 30, 40});
  vc::raster::fill_circle(img.view(), {250, 250}, 25, {230, 60, 50});
  for (Index y = 190; y < 300; ++y)
    for (Index x = 330; x < 450; ++x) {
      const bool stripe = ((x + y) / 3) % 2 == 0;
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = stripe ? 240 : 20;
    }
  return img;
}

// The picture an image example works on: IMAGE converted to 8-bit RGB, or the synthetic one.
inline vc::Image<vc::u8> input_picture(int argc, char** argv) {
  if (argc <= 2) return synthetic_picture();
  const vc::AnyImage any = vc::io::read_image(argv[2]);
  vc::Image<vc::u8> img = any.visit([](const auto& i) {
    using T = typename std::remove_cvref_t<decltype(i)>::value_type;
    return vc::convert_to<vc::u8, T>(i.cview(), float(255.0 / vc::full_scale<T>()));
  });
  if (img.channels() == 1) return vc::imgproc::grey_to_rgb<vc::u8>(img.cview());
  if (img.channels() == 4) {  // drop alpha
    vc::Image<vc::u8> rgb(img.width(), img.height(), 3);
    for (vc::Index y = 0; y < img.height(); ++y)
      for (vc::Index x = 0; x < img.width(); ++x)
        for (int c = 0; c < 3; ++c) rgb.at(x, y, c) = img.at(x, y, c);
    return rgb;
  }
  return img;
}

// Pictures side by side on one canvas, for before/after figures (all the same height and
// channel count).
inline vc::Image<vc::u8> side_by_side(std::initializer_list<const vc::Image<vc::u8>*> parts) {
  vc::Index w = 0, h = 0;
  int c = 0;
  for (const auto* p : parts) {
    w += p->width() + 8;
    h = std::max(h, p->height());
    c = std::max(c, p->channels());
  }
  vc::Image<vc::u8> out(w - 8, h, c);
  vc::fill(out.view(), 255.0);
  vc::Index x0 = 0;
  for (const auto* p : parts) {
    for (vc::Index y = 0; y < p->height(); ++y)
      for (vc::Index x = 0; x < p->width(); ++x)
        for (int k = 0; k < c; ++k) out.at(x0 + x, y, k) = p->at(x, y, p->channels() == 1 ? 0 : k);
    x0 += p->width() + 8;
  }
  return out;
}

}  // namespace example
