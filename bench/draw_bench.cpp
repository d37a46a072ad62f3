// viscomp vs OpenCV 4 drawing (vc::raster drawing.hpp / text.hpp against cv::line, circle,
// ellipse, fillPoly, fillConvexPoly, putText): the same batch of shapes drawn by both on a copy
// of the same RGB picture, alternating ours and OpenCV's, median of several batches, and the
// first batch of each apart (first_ms: cold caches, first use of the font tables). Drawing is
// serial in both libraries, so this runs at one thread (cv::setNumThreads(1)).
// A program, not a test. Run alone on a quiet machine:
//   draw_bench [--quick] [--runs N] [--only SUBSTRING]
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

#include "vc/core/parallel.hpp"
#include "vc/raster/drawing.hpp"
#include "vc/raster/text.hpp"

using namespace vc;
using namespace vc::raster;

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct Row {
  std::string name;
  std::function<void(ImageView<u8>)> ours;
  std::function<void(cv::Mat&)> peer;
};

cv::Point cvp(Point p) {
  return {int(p.x), int(p.y)};
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 15;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--help")) {
      std::printf("draw_bench [--quick] [--runs N] [--only SUBSTRING]\n");
      return 0;
    }
    if (!std::strcmp(argv[i], "--quick")) runs = 5;
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
  }
  vc::set_threads(1);
  cv::setNumThreads(1);
  std::printf("%-34s %-10s %9s %9s %9s %9s %7s\n", "operation (batch)", "size", "ours_ms",
              "opencv_ms", "first_us", "cv_first", "ratio");
  for (const auto [w, h] : {std::pair<Index, Index>{1920, 1080}, {1001, 777}}) {
    std::mt19937 rng(3);
    std::uniform_int_distribution<Index> ux(-w / 10, w + w / 10), uy(-h / 10, h + h / 10);
    std::uniform_int_distribution<Index> ur(5, std::min(w, h) / 4);
    auto random_point = [&] { return Point{ux(rng), uy(rng)}; };
    std::vector<std::pair<Point, Point>> segments(200);
    for (auto& s : segments) s = {random_point(), random_point()};
    std::vector<std::pair<Point, Index>> discs(100);
    for (auto& d : discs) d = {random_point(), ur(rng)};
    std::vector<std::vector<Point>> polys(60);
    for (auto& p : polys) {
      const Point c = random_point();
      for (int k = 0; k < 20; ++k) {
        const double a = k * 2 * 3.14159265 / 20, r = double(ur(rng));
        p.push_back({c.x + Index(r * std::cos(a)), c.y + Index(r * std::sin(a))});
      }
    }
    std::vector<std::vector<Point>> convex(60);
    for (auto& p : convex) {
      const Point c = random_point();
      const double r = double(ur(rng));
      for (int k = 0; k < 12; ++k) {
        const double a = k * 2 * 3.14159265 / 12;
        p.push_back({c.x + Index(r * std::cos(a)), c.y + Index(r * std::sin(a))});
      }
    }
    std::vector<std::vector<cv::Point>> cv_polys, cv_convex;
    for (const auto& p : polys) {
      cv_polys.emplace_back();
      for (const Point& q : p) cv_polys.back().push_back(cvp(q));
    }
    for (const auto& p : convex) {
      cv_convex.emplace_back();
      for (const Point& q : p) cv_convex.back().push_back(cvp(q));
    }
    const std::string text = "Hough lines: 42 found, rho = 1.5 px, theta = 0.0175 rad";
    const Colour col{40, 200, 255, 255};
    const cv::Scalar cvcol(40, 200, 255, 255);

    auto lines = [&](int t, LineType type, int cv_type) {
      return Row{"line x200 t=" + std::to_string(t) + (type == LineType::AntiAliased ? " AA" : ""),
                 [=, &segments](ImageView<u8> v) {
                   for (const auto& [a, b] : segments) line(v, a, b, col, {t, type, 0});
                 },
                 [=, &segments](cv::Mat& m) {
                   for (const auto& [a, b] : segments)
                     cv::line(m, cvp(a), cvp(b), cvcol, t, cv_type);
                 }};
    };
    auto circles = [&](int t, LineType type, int cv_type) {
      return Row{
          "circle x100 t=" + std::to_string(t) + (type == LineType::AntiAliased ? " AA" : ""),
          [=, &discs](ImageView<u8> v) {
            for (const auto& [c, r] : discs) circle(v, c, r, col, {t, type, 0});
          },
          [=, &discs](cv::Mat& m) {
            for (const auto& [c, r] : discs) cv::circle(m, cvp(c), int(r), cvcol, t, cv_type);
          }};
    };
    std::vector<Row> rows = {
        lines(1, LineType::Eight, cv::LINE_8),
        lines(1, LineType::AntiAliased, cv::LINE_AA),
        lines(5, LineType::Eight, cv::LINE_8),
        lines(5, LineType::AntiAliased, cv::LINE_AA),
        circles(1, LineType::Eight, cv::LINE_8),
        circles(kFilled, LineType::Eight, cv::LINE_8),
        circles(2, LineType::AntiAliased, cv::LINE_AA),
        {"ellipse arc x100 t=2",
         [&](ImageView<u8> v) {
           for (const auto& [c, r] : discs) ellipse(v, c, {r, r / 2}, 30, 10, 300, col, {2});
         },
         [&](cv::Mat& m) {
           for (const auto& [c, r] : discs)
             cv::ellipse(m, cvp(c), cv::Size(int(r), int(r / 2)), 30, 10, 300, cvcol, 2);
         }},
        {"fillPoly 60x20 vertices", [&](ImageView<u8> v) { fill_poly(v, polys, col); },
         [&](cv::Mat& m) { cv::fillPoly(m, cv_polys, cvcol); }},
        {"fillPoly 60x20 vertices AA",
         [&](ImageView<u8> v) {
           fill_poly(v, polys, col, FillRule::EvenOdd, LineType::AntiAliased);
         },
         [&](cv::Mat& m) { cv::fillPoly(m, cv_polys, cvcol, cv::LINE_AA); }},
        {"fillConvexPoly x60",
         [&](ImageView<u8> v) {
           for (const auto& p : convex) fill_convex_poly(v, p, col);
         },
         [&](cv::Mat& m) {
           for (const auto& p : cv_convex) cv::fillConvexPoly(m, p, cvcol);
         }},
        {"putText x20 simplex 1.0 t=1",
         [&](ImageView<u8> v) {
           for (int k = 0; k < 20; ++k) put_text(v, text, {10, 40 + 50 * k}, {}, 1.0, col);
         },
         [&](cv::Mat& m) {
           for (int k = 0; k < 20; ++k)
             cv::putText(m, text, {10, 40 + 50 * k}, cv::FONT_HERSHEY_SIMPLEX, 1.0, cvcol);
         }},
        {"putText x20 complex 0.6 t=1 AA",
         [&](ImageView<u8> v) {
           FontChoice f;
           f.hershey.face = HersheyFace::Complex;
           for (int k = 0; k < 20; ++k)
             put_text(v, text, {10, 30 + 30 * k}, f, 0.6, col, 1, LineType::AntiAliased);
         },
         [&](cv::Mat& m) {
           for (int k = 0; k < 20; ++k)
             cv::putText(m, text, {10, 30 + 30 * k}, cv::FONT_HERSHEY_COMPLEX, 0.6, cvcol, 1,
                         cv::LINE_AA);
         }},
        {"putText x20 triplex 2.0 t=3",
         [&](ImageView<u8> v) {
           FontChoice f;
           f.hershey.face = HersheyFace::Triplex;
           for (int k = 0; k < 20; ++k) put_text(v, text, {10, 60 + 60 * k}, f, 2.0, col, 3);
         },
         [&](cv::Mat& m) {
           for (int k = 0; k < 20; ++k)
             cv::putText(m, text, {10, 60 + 60 * k}, cv::FONT_HERSHEY_TRIPLEX, 2.0, cvcol, 3);
         }},
    };
    Image<u8> base(w, h, 3);
    for (Index y = 0; y < h; ++y)
      for (Index x = 0; x < w * 3; ++x) base.row(y)[x] = u8((x * 7 + y * 3) & 255);
    for (const Row& r : rows) {
      if (!only.empty() && r.name.find(only) == std::string::npos) continue;
      Image<u8> ours = base.clone();
      // OpenCV's copy with our row stride (rows are padded to 64 bytes).
      cv::Mat storage(int(h), int(base.stride_bytes()), CV_8U);
      std::memcpy(storage.data, base.data(), std::size_t(base.stride_bytes() * h));
      cv::Mat theirs_view(int(h), int(w), CV_8UC3, storage.data, std::size_t(base.stride_bytes()));
      auto t0 = Clock::now();
      r.ours(ours.view());
      const double first_ours = ms_since(t0);
      t0 = Clock::now();
      r.peer(theirs_view);
      const double first_peer = ms_since(t0);
      std::vector<double> a, b;
      for (int k = 0; k < runs; ++k) {
        t0 = Clock::now();
        r.ours(ours.view());
        a.push_back(ms_since(t0));
        t0 = Clock::now();
        r.peer(theirs_view);
        b.push_back(ms_since(t0));
      }
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      const double ma = a[a.size() / 2], mb = b[b.size() / 2];
      std::printf("%-34s %4lldx%-5lld %9.3f %9.3f %9.1f %9.1f %7.2f\n", r.name.c_str(),
                  (long long)w, (long long)h, ma, mb, first_ours * 1e3, first_peer * 1e3, ma / mb);
      std::fflush(stdout);
    }
  }
  return 0;
}
