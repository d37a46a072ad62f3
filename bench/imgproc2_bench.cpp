// viscomp vs OpenCV 4 for the filters, gradients, edges and template matching of imgproc2:
// each operation on the same grey u8 picture, 1920×1080 and 4096×4096, at 1 and 2 threads
// (vc::set_threads / cv::setNumThreads), median of several runs, both times and ours/peer.
// RGB rows (bilateral, matchTemplate) run the 3-channel paths on the same picture in colour.
// SAD matching (not in OpenCV) is timed against OpenCV's TM_SQDIFF; the Constant-border
// bilateral against OpenCV's BORDER_CONSTANT (which lets the zero padding take part).
// A program, not a test. Run alone on a quiet machine:
//   imgproc2_bench [--quick] [--runs N] [--only SUBSTRING] [--size 1080|4096] [--threads 1|2]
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
#include "vc/core/convert.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/canny.hpp"
#include "vc/imgproc/filter.hpp"
#include "vc/imgproc/gradient.hpp"
#include "vc/imgproc/template_match.hpp"

using namespace vc;
using namespace vc::imgproc;

namespace {

double median_ms(const std::function<void()>& fn, int runs) {
  fn();  // warm-up
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

struct Row {
  std::string name;
  std::function<void()> ours, peer;
  int runs;
};

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int base_runs = 9, only_size = 0, only_threads = 0;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--help")) {
      std::printf(
          "imgproc2_bench [--quick] [--runs N] [--only SUBSTRING] [--size 1080|4096] "
          "[--threads 1|2]\n");
      return 0;
    }
    if (!std::strcmp(argv[i], "--quick")) quick = true;
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
      base_runs = std::max(1, std::atoi(argv[++i]));
    if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc) only_size = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) only_threads = std::atoi(argv[++i]);
  }
  if (quick) base_runs = 3;
  std::printf("%-26s %-10s %3s %10s %10s %7s\n", "operation", "size", "thr", "ours_ms", "opencv_ms",
              "ratio");
  const std::vector<std::pair<Index, Index>> sizes =
      quick ? std::vector<std::pair<Index, Index>>{{1920, 1080}}
            : std::vector<std::pair<Index, Index>>{{1920, 1080}, {4096, 4096}};
  for (auto [w, h] : sizes) {
    if (only_size != 0 && only_size != int(h)) continue;
    Image<u8> src = bench::structured_picture(w, h);
    // The colour picture: the grey one in three differently shifted channels.
    Image<u8> rgb(w, h, 3);
    for (Index y = 0; y < h; ++y)
      for (Index x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c) rgb.at(x, y, c) = src.at((x + 7 * c) % w, y);
    cv::Mat mrgb(int(h), int(w), CV_8UC3, rgb.data(), size_t(rgb.stride_bytes()));
    Image<u8> tpl3(24, 24, 3);
    for (Index y = 0; y < 24; ++y)
      for (Index x = 0; x < 24; ++x)
        for (int c = 0; c < 3; ++c) tpl3.at(x, y, c) = rgb.at(x + w / 3, y + h / 3, c);
    cv::Mat ctpl3(24, 24, CV_8UC3, tpl3.data(), size_t(tpl3.stride_bytes()));
    Image<f32> srcf(w, h, 1), tplf(24, 24, 1);
    convert<u8, f32>(src.view(), srcf.view(), 1.f / 255);
    for (Index y = 0; y < 24; ++y)
      for (Index x = 0; x < 24; ++x) tplf.at(x, y) = srcf.at(x + w / 3, y + h / 3);
    cv::Mat msrcf(int(h), int(w), CV_32FC1, srcf.data(), size_t(srcf.stride_bytes()));
    cv::Mat ctplf(24, 24, CV_32FC1, tplf.data(), size_t(tplf.stride_bytes()));
    cv::Mat m(int(h), int(w), CV_8UC1, src.data(), size_t(src.stride_bytes()));
    Image<u8> dst8(w, h, 1);
    Image<s16> dst16(w, h, 1);
    cv::Mat cdst;
    const Index tw = 24, th = 24;
    Image<u8> tpl(tw, th, 1);
    for (Index y = 0; y < th; ++y)
      for (Index x = 0; x < tw; ++x) tpl.at(x, y) = src.at(x + w / 3, y + h / 3);
    cv::Mat ctpl(int(th), int(tw), CV_8UC1, tpl.data(), size_t(tpl.stride_bytes()));
    // Square grey templates cut from the picture for the FFT rows (32, 64, 128).
    std::vector<Image<u8>> tpls;
    std::vector<cv::Mat> ctpls;
    for (Index n : {32, 64, 128}) {
      Image<u8> t(n, n, 1);
      for (Index y = 0; y < n; ++y)
        for (Index x = 0; x < n; ++x) t.at(x, y) = src.at(x + w / 3, y + h / 3);
      tpls.push_back(std::move(t));
    }
    for (const Image<u8>& t : tpls)
      ctpls.emplace_back(int(t.height()), int(t.width()), CV_8UC1, const_cast<u8*>(t.data()),
                         size_t(t.stride_bytes()));
    const Image<u8>& tpl64 = tpls[1];
    const cv::Mat& ctpl64 = ctpls[1];
    Kernel k3(3, 3, {0.05f, 0.1f, 0.05f, 0.1f, 0.4f, 0.1f, 0.05f, 0.1f, 0.05f});
    k3.values[0] = 0.06f;  // not separable: the 2D path
    Kernel k7(7, 7, std::vector<float>(49, 1.f / 49));
    k7.values[3] = 0.03f;
    cv::Mat ck3(3, 3, CV_32F, k3.values.data()), ck7(7, 7, CV_32F, k7.values.data());
    const std::vector<float> sx = {1, 4, 6, 4, 1}, sy = {-1, -2, 0, 2, 1};
    cv::Mat csx(sx), csy(sy);
    const int slow = std::max(1, base_runs / 3);
    std::vector<Row> rows = {
        {"filter2D 3x3", [&] { correlate<u8, u8>(src.view(), dst8.view(), k3); },
         [&] { cv::filter2D(m, cdst, CV_8U, ck3); }, base_runs},
        {"filter2D 7x7", [&] { correlate<u8, u8>(src.view(), dst8.view(), k7); },
         [&] { cv::filter2D(m, cdst, CV_8U, ck7); }, base_runs},
        {"sepFilter2D 5x5 ->s16",
         [&] { separable_filter<u8, s16>(src.view(), dst16.view(), sx, sy); },
         [&] { cv::sepFilter2D(m, cdst, CV_16S, csx, csy); }, base_runs},
        {"GaussianBlur 5x5",
         [&] {
           gaussian_blur<u8>(src.view(), dst8.view(), GaussianParams{0, 5});
         },
         [&] { cv::GaussianBlur(m, cdst, cv::Size(5, 5), 0); }, base_runs},
        {"GaussianBlur sigma 3",
         [&] { gaussian_blur<u8>(src.view(), dst8.view(), GaussianParams{3.0}); },
         [&] { cv::GaussianBlur(m, cdst, cv::Size(0, 0), 3.0); }, base_runs},
        {"blur 5x5", [&] { box_filter<u8, u8>(src.view(), dst8.view(), 5, 5); },
         [&] { cv::blur(m, cdst, cv::Size(5, 5)); }, base_runs},
        {"medianBlur 3", [&] { median_blur<u8>(src.view(), dst8.view(), 3); },
         [&] { cv::medianBlur(m, cdst, 3); }, base_runs},
        {"medianBlur 5", [&] { median_blur<u8>(src.view(), dst8.view(), 5); },
         [&] { cv::medianBlur(m, cdst, 5); }, base_runs},
        {"bilateralFilter 9,75,75", [&] { (void)bilateral_filter(src.view(), 9, 75, 75); },
         [&] { cv::bilateralFilter(m, cdst, 9, 75, 75); }, slow},
        {"Sobel dx 3 ->s16", [&] { sobel<u8, s16>(src.view(), dst16.view(), 1, 0, 3); },
         [&] { cv::Sobel(m, cdst, CV_16S, 1, 0, 3); }, base_runs},
        {"Scharr dx ->s16", [&] { sobel<u8, s16>(src.view(), dst16.view(), 1, 0, -1); },
         [&] { cv::Scharr(m, cdst, CV_16S, 1, 0); }, base_runs},
        {"Laplacian 3 ->s16", [&] { laplacian<u8, s16>(src.view(), dst16.view(), 3); },
         [&] { cv::Laplacian(m, cdst, CV_16S, 3); }, base_runs},
        {"Canny 50,150", [&] { (void)canny(src.view(), 50, 150); },
         [&] { cv::Canny(m, cdst, 50, 150); }, base_runs},
        {"matchTemplate 24 ccoeff_n",
         [&] { (void)match_template<u8>(src.view(), tpl.view(), MatchMethod::CCoeffNormed); },
         [&] { cv::matchTemplate(m, ctpl, cdst, cv::TM_CCOEFF_NORMED); }, slow},
        {"matchTemplate 24 sqdiff",
         [&] { (void)match_template<u8>(src.view(), tpl.view(), MatchMethod::SqDiff); },
         [&] { cv::matchTemplate(m, ctpl, cdst, cv::TM_SQDIFF); }, slow},
        // Templates of 32², 64² and 128²: our FFT path (real 2D FFT in double, SIMD across
        // columns) against OpenCV's DFT (crossCorr, float).
        {"matchTemplate 32 ccoeff_n",
         [&] { (void)match_template<u8>(src.view(), tpls[0].view(), MatchMethod::CCoeffNormed); },
         [&] { cv::matchTemplate(m, ctpls[0], cdst, cv::TM_CCOEFF_NORMED); }, slow},
        {"matchTemplate 64 ccoeff_n",
         [&] { (void)match_template<u8>(src.view(), tpl64.view(), MatchMethod::CCoeffNormed); },
         [&] { cv::matchTemplate(m, ctpl64, cdst, cv::TM_CCOEFF_NORMED); }, slow},
        {"matchTemplate 64 sqdiff",
         [&] { (void)match_template<u8>(src.view(), tpl64.view(), MatchMethod::SqDiff); },
         [&] { cv::matchTemplate(m, ctpl64, cdst, cv::TM_SQDIFF); }, slow},
        {"matchTemplate 128 ccoeff_n",
         [&] { (void)match_template<u8>(src.view(), tpls[2].view(), MatchMethod::CCoeffNormed); },
         [&] { cv::matchTemplate(m, ctpls[2], cdst, cv::TM_CCOEFF_NORMED); }, slow},
        // Our SAD has no OpenCV counterpart: the peer is TM_SQDIFF (the nearest in cost), and
        // our own sqdiff is the row above.
        {"matchTemplate 24 SAD/cvsqd",
         [&] { (void)match_template<u8>(src.view(), tpl.view(), MatchMethod::Sad); },
         [&] { cv::matchTemplate(m, ctpl, cdst, cv::TM_SQDIFF); }, slow},
        // Constant border: ours drops the outside taps, OpenCV pads with zeros that take part
        // (different results at the frame; the same work).
        {"bilateralFilter 9 Constant",
         [&] { (void)bilateral_filter(src.view(), 9, 75, 75, Border::Constant); },
         [&] { cv::bilateralFilter(m, cdst, 9, 75, 75, cv::BORDER_CONSTANT); }, slow},
        {"bilateralFilter RGB 9,75", [&] { (void)bilateral_filter(rgb.view(), 9, 75, 75); },
         [&] { cv::bilateralFilter(mrgb, cdst, 9, 75, 75); }, slow},
        {"matchTemplate RGB ccoeff_n",
         [&] { (void)match_template<u8>(rgb.view(), tpl3.view(), MatchMethod::CCoeffNormed); },
         [&] { cv::matchTemplate(mrgb, ctpl3, cdst, cv::TM_CCOEFF_NORMED); }, slow},
        {"matchTemplate RGB sqdiff",
         [&] { (void)match_template<u8>(rgb.view(), tpl3.view(), MatchMethod::SqDiff); },
         [&] { cv::matchTemplate(mrgb, ctpl3, cdst, cv::TM_SQDIFF); }, slow},
        {"matchTemplate f32 ccoeff_n",
         [&] { (void)match_template<f32>(srcf.view(), tplf.view(), MatchMethod::CCoeffNormed); },
         [&] { cv::matchTemplate(msrcf, ctplf, cdst, cv::TM_CCOEFF_NORMED); }, slow},
    };
    for (int t : {1, 2}) {
      if (only_threads != 0 && only_threads != t) continue;
      vc::set_threads(t);
      cv::setNumThreads(t);
      for (const Row& r : rows) {
        if (!only.empty() && r.name.find(only) == std::string::npos) continue;
        const double a = median_ms(r.ours, r.runs), b = median_ms(r.peer, r.runs);
        std::printf("%-26s %4ldx%-5ld %3d %10.3f %10.3f %7.2f\n", r.name.c_str(), long(w), long(h),
                    t, a, b, a / b);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
