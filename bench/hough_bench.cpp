// viscomp vs OpenCV 4.6, the Hough transforms: cv::HoughLines and cv::HoughLinesP on 1920x1080
// edge maps (Canny of a photograph scaled up, and a synthetic scene of lines) and on an odd-sized
// one with non-integer steps; cv::HoughCircles (both methods) on a picture of discs and on a
// photograph of coins at odd sizes and dp, at 1 and 2 threads (vc::set_threads /
// cv::setNumThreads), ours and OpenCV's alternating, median of several runs, the first call apart,
// and the ratio ours / OpenCV's. Both compute the same results (the tests hold them to each other);
// the bench checks the counts agree. A program, not a test. Run alone on a quiet machine:
//   hough_bench [--quick] [--runs N] [--only SUBSTRING] [--threads 1|2]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <vector>

#include "vc/core/parallel.hpp"
#include "vc/imgproc/hough_circles.hpp"
#include "vc/imgproc/hough_lines.hpp"
#include "vc/imgproc/hough_lines_p.hpp"

using namespace vc;
using namespace vc::imgproc;

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

Image<u8> from_mat(const cv::Mat& m) {
  Image<u8> img(m.cols, m.rows, m.channels());
  for (int y = 0; y < m.rows; ++y)
    std::copy_n(m.ptr<u8>(y), std::size_t(m.cols) * std::size_t(m.channels()), img.row(y));
  return img;
}

// A photograph from scikit-image's samples scaled to w x h (grey), or a synthetic scene when the
// package is missing.
cv::Mat picture(const char* name, int w, int h) {
  cv::Mat g = cv::imread(std::string("/usr/lib/python3/dist-packages/skimage/data/") + name,
                         cv::IMREAD_GRAYSCALE);
  cv::Mat out;
  if (g.empty()) {
    out = cv::Mat(h, w, CV_8U, cv::Scalar(90));
    std::mt19937 rng(5);
    for (int k = 0; k < 60; ++k)
      cv::line(out, {int(rng() % w), int(rng() % h)}, {int(rng() % w), int(rng() % h)},
               cv::Scalar(double(rng() % 256)), 3);
    return out;
  }
  cv::resize(g, out, cv::Size(w, h), 0, 0, cv::INTER_LINEAR);
  return out;
}

cv::Mat edges_of(const cv::Mat& grey) {
  cv::Mat b, e;
  cv::GaussianBlur(grey, b, cv::Size(5, 5), 1.5);
  cv::Canny(b, e, 60, 160);
  return e;
}

// Lines of every direction, some dashed, and sparse noise.
cv::Mat synthetic_lines(int w, int h) {
  cv::Mat m = cv::Mat::zeros(h, w, CV_8U);
  std::mt19937 rng(7);
  for (int k = 0; k < 120; ++k) {
    cv::LineIterator it(m, {int(rng() % w), int(rng() % h)}, {int(rng() % w), int(rng() % h)});
    const bool dashed = k % 3 == 0;
    for (int i = 0; i < it.count; ++i, ++it)
      if (!dashed || i % 20 < 15) **it = 255;
  }
  for (int i = 0; i < w * h / 200; ++i) m.at<u8>(int(rng() % h), int(rng() % w)) = 255;
  return m;
}

// Discs and rings of random greys, centres and radii (8..70) on a grey gradient, noise, blurred.
cv::Mat discs_picture(int w, int h) {
  cv::Mat m(h, w, CV_8U);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at<u8>(y, x) = u8(60 + 40 * x / w);
  std::mt19937 rng(11);
  for (int k = 0; k < 60; ++k)
    cv::circle(m, {int(rng() % w), int(rng() % h)}, 8 + int(rng() % 63),
               cv::Scalar(double(120 + rng() % 136)), k % 4 == 0 ? 3 : cv::FILLED);
  cv::Mat noise(h, w, CV_8S);
  cv::randn(noise, 0, 10);
  cv::Mat out;
  cv::add(m, noise, out, cv::noArray(), CV_8U);
  cv::GaussianBlur(out, out, cv::Size(5, 5), 1.5);
  return out;
}

std::vector<HoughCircle> opencv_circles(const cv::Mat& grey, const HoughCirclesOptions& o) {
  std::vector<cv::Vec4f> c;
  cv::HoughCircles(
      grey, c,
      o.method == HoughCirclesMethod::Gradient ? cv::HOUGH_GRADIENT : cv::HOUGH_GRADIENT_ALT, o.dp,
      o.min_dist, o.param1, o.param2, o.min_radius, o.max_radius);
  return std::vector<HoughCircle>(c.size());
}

struct Row {
  std::string name;
  std::function<std::size_t()> ours, peer;  // the number of results
};

}  // namespace

int main(int argc, char** argv) {
  int runs = 11, only_threads = 0;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--help")) {
      std::printf("hough_bench [--quick] [--runs N] [--only SUBSTRING] [--threads 1|2]\n");
      return 0;
    }
    if (!std::strcmp(argv[i], "--quick")) runs = 3;
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) only_threads = std::atoi(argv[++i]);
  }
  const cv::Mat photo = picture("camera.png", 1920, 1080);
  const cv::Mat photo_edges = edges_of(photo), lines_edges = synthetic_lines(1920, 1080);
  const Image<u8> photo_edges_v = from_mat(photo_edges), lines_edges_v = from_mat(lines_edges);
  std::printf("edge points: photograph %d, synthetic lines %d\n", cv::countNonZero(photo_edges),
              cv::countNonZero(lines_edges));

  std::vector<Row> rows;
  for (const auto& [label, mat, img] : {std::tuple{"photo", &photo_edges, &photo_edges_v},
                                        std::tuple{"lines", &lines_edges, &lines_edges_v}}) {
    const cv::Mat& m = *mat;
    const Image<u8>& v = *img;
    rows.push_back(
        {std::string("HoughLines 1920x1080 ") + label + " rho 1 theta 1deg thr 200",
         [&v] {
           return hough_lines(v.view(), {.rho = 1, .theta = CV_PI / 180, .threshold = 200}).size();
         },
         [&m] {
           std::vector<cv::Vec2f> l;
           cv::HoughLines(m, l, 1, CV_PI / 180, 200);
           return l.size();
         }});
    rows.push_back({std::string("HoughLinesP 1920x1080 ") + label + " thr 50 len 50 gap 10",
                    [&v] {
                      return hough_lines_p(v.view(), {.rho = 1,
                                                      .theta = CV_PI / 180,
                                                      .threshold = 50,
                                                      .min_length = 50,
                                                      .max_gap = 10})
                          .size();
                    },
                    [&m] {
                      std::vector<cv::Vec4i> l;
                      cv::HoughLinesP(m, l, 1, CV_PI / 180, 50, 50, 10);
                      return l.size();
                    }});
  }

  // Off the easy grid: an odd size, a fractional distance step and an angle step that does not
  // divide 180 degrees.
  const cv::Mat odd_edges = edges_of(picture("camera.png", 1013, 757));
  const Image<u8> odd_edges_v = from_mat(odd_edges);
  rows.push_back({"HoughLines 1013x757 photo rho 1.5 theta 0.7deg thr 150",
                  [&] {
                    return hough_lines(odd_edges_v.view(),
                                       {.rho = 1.5, .theta = 0.7 * CV_PI / 180, .threshold = 150})
                        .size();
                  },
                  [&] {
                    std::vector<cv::Vec2f> l;
                    cv::HoughLines(odd_edges, l, 1.5, 0.7 * CV_PI / 180, 150);
                    return l.size();
                  }});
  rows.push_back({"HoughLinesP 1013x757 photo rho 1.5 theta 0.7deg thr 40",
                  [&] {
                    return hough_lines_p(odd_edges_v.view(), {.rho = 1.5,
                                                              .theta = 0.7 * CV_PI / 180,
                                                              .threshold = 40,
                                                              .min_length = 30,
                                                              .max_gap = 5})
                        .size();
                  },
                  [&] {
                    std::vector<cv::Vec4i> l;
                    cv::HoughLinesP(odd_edges, l, 1.5, 0.7 * CV_PI / 180, 40, 30, 5);
                    return l.size();
                  }});

  // Circles: the grey pictures themselves (HoughCircles runs its own Sobel and Canny).
  const cv::Mat discs = discs_picture(1280, 720);
  cv::Mat coins;
  cv::medianBlur(picture("coins.png", 1013, 757), coins, 5);
  cv::Mat coins_small;
  cv::medianBlur(picture("coins.png", 641, 479), coins_small, 5);
  const Image<u8> discs_v = from_mat(discs), coins_v = from_mat(coins),
                  coins_small_v = from_mat(coins_small);
  struct CircleRow {
    const char* name;
    const cv::Mat* mat;
    const Image<u8>* img;
    HoughCirclesOptions o;
  };
  constexpr auto kAlt = HoughCirclesMethod::GradientAlt;
  for (const CircleRow& c : {
           CircleRow{"HoughCircles 1280x720 discs dp 1 r 8..80 p2 30",
                     &discs,
                     &discs_v,
                     {.dp = 1,
                     .min_dist = 10,
                     .param1 = 100,
                     .param2 = 30,
                     .min_radius = 8,
                     .max_radius = 80}},
           CircleRow{"HoughCircles 1013x757 coins dp 1.5 r 20..100 p2 40",
                     &coins,
                     &coins_v,
                     {.dp = 1.5,
                     .min_dist = 30,
                     .param1 = 120,
                     .param2 = 40,
                     .min_radius = 20,
                     .max_radius = 100}},
           CircleRow{"HoughCircles 641x479 coins dp 2 default radii p2 30",
                     &coins_small,
                     &coins_small_v,
                     {.dp = 2, .min_dist = 20, .param1 = 120, .param2 = 30}},
           CircleRow{"HoughCircles ALT 1280x720 discs dp 1.5 p2 0.8",
                     &discs,
                     &discs_v,
                     {.method = kAlt,
                     .dp = 1.5,
                     .min_dist = 10,
                     .param1 = 150,
                     .param2 = 0.8,
                     .max_radius = 80}},
       }) {
    rows.push_back({c.name, [c] { return hough_circles(c.img->view(), c.o).size(); },
                    [c] { return opencv_circles(*c.mat, c.o).size(); }});
  }

  std::printf("%-58s %3s %9s %9s %9s %9s %7s %6s\n", "operation", "thr", "ours_ms", "opencv_ms",
              "first_ms", "cv_first", "ratio", "found");
  for (const int t : {1, 2}) {
    if (only_threads && only_threads != t) continue;
    vc::set_threads(t);
    cv::setNumThreads(t);
    for (const Row& r : rows) {
      if (!only.empty() && r.name.find(only) == std::string::npos) continue;
      auto t0 = Clock::now();
      const std::size_t n_ours = r.ours();
      const double first_ours = ms_since(t0);
      t0 = Clock::now();
      const std::size_t n_peer = r.peer();
      const double first_peer = ms_since(t0);
      std::vector<double> a, b;
      for (int k = 0; k < runs; ++k) {
        t0 = Clock::now();
        (void)r.ours();
        a.push_back(ms_since(t0));
        t0 = Clock::now();
        (void)r.peer();
        b.push_back(ms_since(t0));
      }
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      const double ma = a[a.size() / 2], mb = b[b.size() / 2];
      std::printf("%-58s %3d %9.3f %9.3f %9.3f %9.3f %7.2f %6zu%s\n", r.name.c_str(), t, ma, mb,
                  first_ours, first_peer, ma / mb, n_ours,
                  n_ours == n_peer ? "" : "  (OpenCV found a different number)");
      std::fflush(stdout);
    }
  }
  return 0;
}
