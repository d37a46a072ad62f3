// viscomp vs OpenCV 4.6 for blobs and morphology: each operation on the same u8 picture at
// 1920×1080 and 4096×4096 (and one odd size), at 1 and 2 threads (vc::set_threads /
// cv::setNumThreads). Ours and OpenCV's calls alternate, each timed call after an untimed one
// of the same side; medians of the runs, the first call of each side, and the ratio ours/peer.
// A program, not a test. Run alone on a quiet machine:
//   regions_bench [--runs N] [--only SUBSTRING] [--size 1080|4096|999] [--threads 1|2]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <vector>

#include "structured_picture.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/connected_components.hpp"
#include "vc/imgproc/find_contours.hpp"
#include "vc/imgproc/in_range.hpp"
#include "vc/imgproc/moments.hpp"
#include "vc/imgproc/morphology.hpp"

using namespace vc;
using namespace vc::imgproc;

namespace {

using Clock = std::chrono::steady_clock;

double time_ms(const std::function<void()>& fn) {
  const auto t0 = Clock::now();
  fn();
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

Image<u8> binary_noise(Index w, Index h, double p) {
  Image<u8> img(w, h, 1);
  std::mt19937 rng(9);
  std::bernoulli_distribution on(p);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x) img.at(x, y) = on(rng) ? 255 : 0;
  return img;
}

cv::Mat mat(const Image<u8>& img) {
  return cv::Mat(int(img.height()), int(img.width()), CV_8UC1, const_cast<u8*>(img.data()),
                 std::size_t(img.stride_bytes()));
}

struct Row {
  std::string name;
  std::function<void()> ours, peer;
};

}  // namespace

int main(int argc, char** argv) {
  int runs = 9, only_size = 0, only_threads = 0;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--help")) {
      std::printf(
          "regions_bench [--runs N] [--only SUBSTRING] [--size 1080|4096|999] "
          "[--threads 1|2]\n");
      return 0;
    }
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc) only_size = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) only_threads = std::atoi(argv[++i]);
  }
  std::printf("%-34s %-10s %3s %9s %9s %6s %10s %10s\n", "operation", "size", "thr", "ours_ms",
              "opencv_ms", "ratio", "1st_ours", "1st_opencv");
  const std::vector<std::pair<Index, Index>> sizes = {{1920, 1080}, {4096, 4096}, {999, 777}};
  for (auto [w, h] : sizes) {
    if (only_size != 0 && only_size != int(h) && only_size != int(w)) continue;
    const Image<u8> grey = bench::structured_picture(w, h);
    Image<u8> bin(w, h, 1);
    for (Index y = 0; y < h; ++y)
      for (Index x = 0; x < w; ++x) bin.at(x, y) = grey.at(x, y) > 128 ? 255 : 0;
    const Image<u8> noise = binary_noise(w, h, 0.5);
    const cv::Mat mgrey = mat(grey), mbin = mat(bin), mnoise = mat(noise);
    Image<s32> labels(w, h, 1);
    std::vector<ComponentStats> stats;
    Image<u8> mask(w, h, 1);
    cv::Mat cl, cs, cc, cmask, cdst;
    std::vector<std::vector<cv::Point>> ccontours;
    std::vector<cv::Vec4i> chier;
    const double lo = 100, hi = 180;
    Image<u8> dst(w, h, 1);
    Image<f32> greyf(w, h, 1), dstf(w, h, 1);
    for (Index y = 0; y < h; ++y)
      for (Index x = 0; x < w; ++x) greyf.at(x, y) = float(grey.at(x, y)) / 255.f;
    const cv::Mat mgreyf(int(h), int(w), CV_32FC1, greyf.data(), std::size_t(greyf.stride_bytes()));
    const StructuringElement r3 = structuring_element(MorphShape::Rect, 3, 3);
    const StructuringElement r21 = structuring_element(MorphShape::Rect, 21, 21);
    const StructuringElement r51 = structuring_element(MorphShape::Rect, 51, 51);
    const StructuringElement e7 = structuring_element(MorphShape::Ellipse, 7, 7);
    const StructuringElement e21 = structuring_element(MorphShape::Ellipse, 21, 21);
    const cv::Mat k3 = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
    const cv::Mat k21 = cv::getStructuringElement(cv::MORPH_RECT, {21, 21});
    const cv::Mat k51 = cv::getStructuringElement(cv::MORPH_RECT, {51, 51});
    const cv::Mat ke7 = cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7});
    const cv::Mat ke21 = cv::getStructuringElement(cv::MORPH_ELLIPSE, {21, 21});
    std::vector<Row> rows = {
        {"connectedComponentsWithStats 8",
         [&] {
           (void)connected_components<s32>(bin.view(), labels.view(), Connectivity::Eight, &stats);
         },
         [&] { cv::connectedComponentsWithStats(mbin, cl, cs, cc, 8, CV_32S); }},
        {"connectedComponentsWithStats 4",
         [&] {
           (void)connected_components<s32>(bin.view(), labels.view(), Connectivity::Four, &stats);
         },
         [&] { cv::connectedComponentsWithStats(mbin, cl, cs, cc, 4, CV_32S); }},
        {"connectedComponents 8",
         [&] { (void)connected_components<s32>(bin.view(), labels.view(), Connectivity::Eight); },
         [&] { cv::connectedComponents(mbin, cl, 8, CV_32S); }},
        {"CCwithStats 8, 50% noise",
         [&] {
           (void)connected_components<s32>(noise.view(), labels.view(), Connectivity::Eight,
                                           &stats);
         },
         [&] { cv::connectedComponentsWithStats(mnoise, cl, cs, cc, 8, CV_32S); }},
        {"CCwithStats 4, 50% noise",
         [&] {
           (void)connected_components<s32>(noise.view(), labels.view(), Connectivity::Four, &stats);
         },
         [&] { cv::connectedComponentsWithStats(mnoise, cl, cs, cc, 4, CV_32S); }},
        {"findContours tree simple",
         [&] { (void)find_contours(bin.view(), ContourMode::Tree, ContourApprox::Simple); },
         [&] { cv::findContours(mbin, ccontours, chier, cv::RETR_TREE, cv::CHAIN_APPROX_SIMPLE); }},
        {"findContours external none",
         [&] { (void)find_contours(bin.view(), ContourMode::External, ContourApprox::None); },
         [&] {
           cv::findContours(mbin, ccontours, chier, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
         }},
        {"findContours tree simple, noise",
         [&] { (void)find_contours(noise.view(), ContourMode::Tree, ContourApprox::Simple); },
         [&] {
           cv::findContours(mnoise, ccontours, chier, cv::RETR_TREE, cv::CHAIN_APPROX_SIMPLE);
         }},
        {"findContours list none, noise",
         [&] { (void)find_contours(noise.view(), ContourMode::List, ContourApprox::None); },
         [&] { cv::findContours(mnoise, ccontours, chier, cv::RETR_LIST, cv::CHAIN_APPROX_NONE); }},
        {"inRange grey 100..180",
         [&] { in_range<u8>(grey.view(), mask.view(), std::span(&lo, 1), std::span(&hi, 1)); },
         [&] { cv::inRange(mgrey, cv::Scalar(100), cv::Scalar(180), cmask); }},
        {"erode 3x3", [&] { erode<u8>(grey.view(), dst.view(), r3); },
         [&] { cv::erode(mgrey, cdst, k3); }},
        {"dilate 3x3", [&] { dilate<u8>(grey.view(), dst.view(), r3); },
         [&] { cv::dilate(mgrey, cdst, k3); }},
        {"erode 21x21", [&] { erode<u8>(grey.view(), dst.view(), r21); },
         [&] { cv::erode(mgrey, cdst, k21); }},
        {"dilate 21x21", [&] { dilate<u8>(grey.view(), dst.view(), r21); },
         [&] { cv::dilate(mgrey, cdst, k21); }},
        {"erode 51x51", [&] { erode<u8>(grey.view(), dst.view(), r51); },
         [&] { cv::erode(mgrey, cdst, k51); }},
        {"erode ellipse 7x7", [&] { erode<u8>(grey.view(), dst.view(), e7); },
         [&] { cv::erode(mgrey, cdst, ke7); }},
        {"erode ellipse 21x21", [&] { erode<u8>(grey.view(), dst.view(), e21); },
         [&] { cv::erode(mgrey, cdst, ke21); }},
        {"open 3x3", [&] { morphology<u8>(grey.view(), dst.view(), MorphOp::Open, r3); },
         [&] { cv::morphologyEx(mgrey, cdst, cv::MORPH_OPEN, k3); }},
        {"close 21x21", [&] { morphology<u8>(grey.view(), dst.view(), MorphOp::Close, r21); },
         [&] { cv::morphologyEx(mgrey, cdst, cv::MORPH_CLOSE, k21); }},
        {"erode 3x3 f32", [&] { erode<f32>(greyf.view(), dstf.view(), r3); },
         [&] { cv::erode(mgreyf, cdst, k3); }},
        {"moments grey", [&] { (void)moments<u8>(grey.view()); },
         [&] { (void)cv::moments(mgrey); }},
        {"moments binary", [&] { (void)moments<u8>(bin.view(), true); },
         [&] { (void)cv::moments(mbin, true); }},
    };
    for (int t : {1, 2}) {
      if (only_threads != 0 && only_threads != t) continue;
      set_threads(t);
      cv::setNumThreads(t);
      for (const Row& r : rows) {
        if (!only.empty() && r.name.find(only) == std::string::npos) continue;
        const double first_ours = time_ms(r.ours), first_peer = time_ms(r.peer);
        std::vector<double> a, b;
        for (int i = 0; i < runs; ++i) {
          r.ours();
          a.push_back(time_ms(r.ours));
          r.peer();
          b.push_back(time_ms(r.peer));
        }
        const double ma = median(a), mb = median(b);
        std::printf("%-34s %4lldx%-5lld %3d %9.3f %9.3f %6.2f %10.3f %10.3f\n", r.name.c_str(),
                    (long long)w, (long long)h, t, ma, mb, ma / mb, first_ours, first_peer);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
