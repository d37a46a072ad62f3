#pragma once
// Inputs of the Hough tests: edge maps of synthetic lines and circles (drawn with OpenCV, so
// that the pictures do not depend on our own drawing), and scikit-image's sample photographs
// (installed with python3-skimage) with their Canny edges computed by OpenCV. Names live in
// vc::test::hough (the test files are compiled in unity batches with other tests).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "../../support/cv_mat_util.hpp"
#include "vc/core/image.hpp"
#include "vc/imgproc/colour.hpp"
#include "vc/io/image_io.hpp"

namespace vc::test::hough {

inline const char* kSkimageData = "/usr/lib/python3/dist-packages/skimage/data/";

// A copy of a cv::Mat (CV_8UC1) as our image.
inline Image<u8> from_mat(const cv::Mat& m) {
  Image<u8> img(m.cols, m.rows, m.channels());
  for (int y = 0; y < m.rows; ++y)
    std::copy_n(m.ptr<u8>(y), std::size_t(m.cols) * std::size_t(m.channels()), img.row(y));
  return img;
}

// A scikit-image sample photograph as grey u8 (camera.png, coins.png, brick.png, ...).
inline Image<u8> photo_grey(const std::string& name) {
  AnyImage a = io::read_image(std::string(kSkimageData) + name);
  EXPECT_TRUE(a.holds<u8>()) << name;
  Image<u8> img = std::move(a.get<u8>());
  if (img.channels() == 1) return img;
  Image<u8> rgb(img.width(), img.height(), 3);
  for (Index y = 0; y < img.height(); ++y)
    for (Index x = 0; x < img.width(); ++x)
      for (int c = 0; c < 3; ++c) rgb.at(x, y, c) = img.at(x, y, c);
  return imgproc::rgb_to_grey<u8>(rgb.view());
}

// cv::Canny of the photograph after a 5x5 Gaussian blur (sigma 1.2).
inline Image<u8> photo_edges(const std::string& name, double low = 50, double high = 150) {
  Image<u8> g = photo_grey(name);
  cv::Mat blurred, edges;
  cv::GaussianBlur(as_mat(g), blurred, cv::Size(5, 5), 1.2);
  cv::Canny(blurred, edges, low, high);
  return from_mat(edges);
}

// Lines through the picture at angles 0, step, 2 step, ... < 180 degrees (1 pixel, LINE_8,
// through points spread over the image), and `noise` random edge pixels.
inline Image<u8> line_edges(int w, int h, double step_deg, int noise, unsigned seed) {
  cv::Mat m = cv::Mat::zeros(h, w, CV_8U);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1);
  int k = 0;
  for (double a = 0; a < 180; a += step_deg, ++k) {
    const double t = a * CV_PI / 180;
    const cv::Point2d c(w * (0.2 + 0.6 * ((k * 37) % 11) / 10.0),
                        h * (0.2 + 0.6 * ((k * 53) % 7) / 6.0));
    const double L = 2.0 * (w + h);
    cv::line(m, cv::Point(cvRound(c.x - L * std::cos(t)), cvRound(c.y - L * std::sin(t))),
             cv::Point(cvRound(c.x + L * std::cos(t)), cvRound(c.y + L * std::sin(t))), 255);
  }
  for (int i = 0; i < noise; ++i) m.at<u8>(uy(rng), ux(rng)) = u8(1 + i % 255);
  return from_mat(m);
}

}  // namespace vc::test::hough
