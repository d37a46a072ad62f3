#pragma once
// Inputs shared by the blob and morphology tests: random binary images, and photographs
// thresholded (scikit-image's sample images, installed with python3-skimage, the test-only
// peer of these chapters). Names live in vc::test::regions (the test files are compiled in
// unity batches with other tests).
#include <gtest/gtest.h>

#include <random>
#include <unistd.h>
#include <string>

#include "vc/core/image.hpp"
#include "vc/imgproc/colour.hpp"
#include "vc/imgproc/threshold.hpp"
#include "vc/io/image_io.hpp"

namespace vc::test::regions {

inline const char* kSkimageData = "/usr/lib/python3/dist-packages/skimage/data/";

// Pixels are 255 with probability p (u8, one channel).
inline Image<u8> random_binary(Index w, Index h, double p, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution on(p);
  Image<u8> img(w, h, 1);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x) img.at(x, y) = on(rng) ? 255 : 0;
  return img;
}

// A scikit-image sample photograph as grey u8 (coins.png, camera.png, horse.png, ...).
inline Image<u8> skimage_grey(const std::string& name) {
  AnyImage a = io::read_image(std::string(kSkimageData) + name);
  EXPECT_TRUE(a.holds<u8>()) << name;
  Image<u8> img = std::move(a.get<u8>());
  if (img.channels() == 1) return img;
  if (img.channels() == 4) {
    Image<u8> rgb(img.width(), img.height(), 3);
    for (Index y = 0; y < img.height(); ++y)
      for (Index x = 0; x < img.width(); ++x)
        for (int c = 0; c < 3; ++c) rgb.at(x, y, c) = img.at(x, y, c);
    return imgproc::rgb_to_grey<u8>(rgb.view());
  }
  return imgproc::rgb_to_grey<u8>(img.view());
}

// The photograph thresholded by Otsu (bright objects are foreground, 255).
inline Image<u8> skimage_otsu(const std::string& name) {
  const Image<u8> g = skimage_grey(name);
  return imgproc::threshold<u8>(g.view(), imgproc::otsu_threshold(g.view()), 255);
}

}  // namespace vc::test::regions

#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

namespace vc::test::regions {

// Runs `script` with Debian's /usr/bin/python3 (NumPy, SciPy, scikit-image) and returns its
// stdout. The script reads its input from the file named by sys.argv[1], into which `input` is
// written first. Fails the test (and returns "") when Python exits with an error.
inline std::string run_python(const std::string& script, const std::string& input) {
  char in_name[] = "/tmp/vc_regions_inXXXXXX";
  const int fd = mkstemp(in_name);
  EXPECT_GE(fd, 0);
  if (fd < 0) return "";
  close(fd);
  std::ofstream(in_name) << input;
  char py_name[] = "/tmp/vc_regions_pyXXXXXX";
  const int pfd = mkstemp(py_name);
  EXPECT_GE(pfd, 0);
  if (pfd < 0) return "";
  close(pfd);
  std::ofstream(py_name) << script;
  const std::string cmd = std::string("/usr/bin/python3 ") + py_name + " " + in_name;
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  EXPECT_NE(p, nullptr);
  if (p) {
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    EXPECT_EQ(pclose(p), 0) << "python failed: " << cmd;
  }
  std::remove(in_name);
  std::remove(py_name);
  return out;
}

// An image as text for run_python: "w h" then the values row by row.
template <class T>
std::string image_text(const Image<T>& img) {
  std::ostringstream s;
  s.precision(9);
  s << img.width() << " " << img.height() << "\n";
  for (Index y = 0; y < img.height(); ++y) {
    for (Index x = 0; x < img.width(); ++x) s << double(img.at(x, y)) << " ";
    s << "\n";
  }
  return s.str();
}

// Whitespace-separated numbers, as the scripts print them.
inline std::vector<double> numbers(const std::string& text) {
  std::istringstream s(text);
  std::vector<double> v;
  double x;
  while (s >> x) v.push_back(x);
  return v;
}

}  // namespace vc::test::regions
