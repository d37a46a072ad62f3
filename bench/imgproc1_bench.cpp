// imgproc1 benchmark: point ops, histograms, thresholds, colour and geometry against OpenCV
// in the same run, on 1920×1080 grey and RGB and 4096×4096 grey, at 1 and 2 threads; plus
// a STREAM-style copy bandwidth. Prints one table row per case: the medians of both and
// the ratio ours/OpenCV (< 1: we are faster); for point operations also our GB/s (bytes
// read + written) and that as % of the STREAM copy. The 4096² image (16 MiB in, 16 MiB out)
// partly stays in the last-level cache between runs, so those can pass 100 %; the
// "copy" row of each size is the same bytes copied row by row, for comparison. Ours and
// the peer are timed in alternation, call by call; rows of short calls take more pairs
// (median_pair_ms).
// The resize grid (rows "resize <interp> WxH", after the main table) takes a 1920×1080
// source of each pixel type and channel count to sizes off the easy ratios (non-integer,
// up and down, different x and y factors, odd sizes); besides the steady state it times the
// first call: each side's returning form (a fresh output) called once in a fresh process of
// this program (`--child`), as a new user meets it — thread pools, dispatch, scratch and
// the output's page faults included. Medians of --first-runs processes per side.
//   imgproc1_bench [--runs N] [--only SUBSTRING[,SUBSTRING...]] [--warm-ms MS]
//                  [--first-runs N]
// (--filter: the same as --only; --warm-ms 0: one untimed call per timed call, as before;
// --first-runs 0: no first-call columns)
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "vc/core/convert.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/clahe.hpp"
#include "vc/imgproc/colour.hpp"
#include "vc/imgproc/equalize.hpp"
#include "vc/imgproc/geometry.hpp"
#include "vc/imgproc/histogram.hpp"
#include "vc/imgproc/lut.hpp"
#include "vc/imgproc/point_ops.hpp"
#include "vc/imgproc/remap.hpp"
#include "vc/imgproc/resize.hpp"
#include "vc/imgproc/threshold.hpp"
#include "vc/imgproc/warp.hpp"

using namespace vc;
using namespace vc::imgproc;
using Clock = std::chrono::steady_clock;

namespace {

int g_runs = 7;
constexpr int kMaxRunsFactor = 15;  // at most this many times N pairs for short rows
double g_warm_ms = 0.5;             // untimed calls of a side before each timed one at 2+ threads

double median_ms(const std::function<void()>& f) {
  f();  // warm-up
  std::vector<double> ms;
  for (int i = 0; i < g_runs; ++i) {
    const auto t0 = Clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

cv::Mat as_mat(ImageView<u8> v) {
  return cv::Mat(int(v.height()), int(v.width()), CV_8UC(v.channels()), v.data(),
                 std::size_t(v.stride_bytes()));
}

Image<u8> picture(Index w, Index h, int ch) {
  Image<u8> img(w, h, ch);
  std::mt19937 rng(1);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w * ch; ++x)
      img.row(y)[x] = u8((x / ch * 255 / w + y * 255 / h) / 2 + (rng() & 31));
  return img;
}

// Medians of ours and the peer timed in alternation (ours, peer, ours, peer, ...), so a
// change of the host's load or clock is shared by both: timing all of ours first favoured
// whichever ran when the host was quieter (negate at one thread measured 1.14–1.39 that
// way, 0.95–1.05 alternating). Each timed call follows an untimed call of the same side, so
// it finds the caches and the thread pool as a loop of its own calls leaves them: right
// after the other side's call, its threads (OpenCV's TBB arena shares oneTBB's workers
// with ours) were still busy or asleep, which cost a 50 µs threshold at two threads 60 %.
// One untimed call is not enough for the shortest threaded rows: on two cores oneTBB has
// one worker, shared by both arenas, and it needs a fraction of a millisecond to leave the
// other side's arena; so the untimed calls go on until g_warm_ms have passed (a 50 µs
// call gets about ten, a call of 0.5 ms or more one), for both sides alike, at two threads
// or more. One thread has no worker to wait for and keeps the one untimed call (more of them
// made OpenCV's one-thread threshold bimodal, 0.05 or 0.08–0.10 ms at 1080p).
std::pair<double, double> median_pair_ms(const std::function<void()>& ours,
                                         const std::function<void()>& theirs) {
  std::vector<double> a, b;
  const double warm_ms = threads() > 1 ? g_warm_ms : 0.0;
  const auto timed = [warm_ms](const std::function<void()>& f) {
    const auto w0 = Clock::now();
    do f();
    while (std::chrono::duration<double, std::milli>(Clock::now() - w0).count() < warm_ms);
    const auto t0 = Clock::now();
    f();
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  // Short rows take more pairs: N runs of single calls of 0.05–0.2 ms moved a 1080p row's
  // ratio by 0.8–1.5 run to run on this shared host. A row whose first pair took t ms (the
  // slower side) takes N × clamp(2 / t, 1, 15) pairs, so a call of 2 ms or more keeps N.
  a.push_back(timed(ours));
  b.push_back(timed(theirs));
  const int pairs = g_runs * std::clamp(int(2.0 / std::max({a[0], b[0], 1e-3})), 1, kMaxRunsFactor);
  for (int i = 1; i < pairs; ++i) {
    a.push_back(timed(ours));
    b.push_back(timed(theirs));
  }
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return {a[a.size() / 2], b[b.size() / 2]};
}

// Returns GB/s.
double stream_copy() {
  const std::size_t n = std::size_t(256) << 20;
  std::vector<char> a(n, 1), b(n, 0);
  const double ms = median_ms([&] { std::memcpy(b.data(), a.data(), n); });
  // STREAM counts the bytes read plus the bytes written.
  const double gbs = 2.0 * double(n) / (ms * 1e6);
  std::printf("STREAM-style copy (memcpy 256 MiB): %.1f GB/s (read + write), %.2f ms\n\n", gbs, ms);
  return gbs;
}

// A 3 × 3 matrix as a cv::Mat of doubles (rows × 3).
cv::Mat cv_matrix(const math::Mat3d& m, int rows) {
  cv::Mat out(rows, 3, CV_64F);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < 3; ++c) out.at<double>(r, c) = m(r, c);
  return out;
}

// Whether `name` contains one of the comma-separated substrings of `filter` (empty: all).
bool matches(const std::string& filter, const std::string& name) {
  if (filter.empty()) return true;
  for (std::size_t b = 0; b <= filter.size();) {
    const std::size_t e = std::min(filter.find(',', b), filter.size());
    if (e > b && name.find(filter.substr(b, e - b)) != std::string::npos) return true;
    b = e + 1;
  }
  return false;
}

struct Case {
  std::string name;
  std::function<void()> ours, theirs;
  double bytes = 0;  // bytes read + written by one call, for point ops
};

// ---- The resize grid.

struct GridSource {
  const char* name;
  int depth;  // CV_8U, CV_16U or CV_32F
  int ch;
};
constexpr GridSource kGridSources[] = {
    {"1080p-rgb", CV_8U, 3},     {"1080p-grey", CV_8U, 1},   {"1080p-ga", CV_8U, 2},
    {"1080p-rgba", CV_8U, 4},    {"1080p-rgb16", CV_16U, 3}, {"1080p-rgbf", CV_32F, 3},
    {"1080p-grey16", CV_16U, 1}, {"1080p-greyf", CV_32F, 1}, {"1080p-rgbaf", CV_32F, 4}};

struct GridRow {
  Interpolation interp;
  Index w, h;
};
// Off the easy grid: 2/3 and 0.711 (1366x768) down, 4/3 up, odd sizes (801x451), x down
// with y up (1500x1300), an integer third (640x360) and an enlargement by 1.37 × 1.21.
const GridRow kGridRgb[] = {
    {Interpolation::Linear, 1280, 720},   {Interpolation::Linear, 1366, 768},
    {Interpolation::Linear, 801, 451},    {Interpolation::Linear, 1500, 1300},
    {Interpolation::Linear, 2560, 1440},  {Interpolation::Linear, 2630, 1307},
    {Interpolation::Linear, 640, 360},    {Interpolation::Area, 1280, 720},
    {Interpolation::Area, 1366, 768},     {Interpolation::Area, 801, 451},
    {Interpolation::Area, 1500, 1000},    {Interpolation::Area, 640, 360},
    {Interpolation::Area, 2560, 1440},    {Interpolation::Cubic, 1366, 768},
    {Interpolation::Cubic, 801, 451},     {Interpolation::Cubic, 2560, 1440},
    {Interpolation::Lanczos4, 1366, 768}, {Interpolation::Lanczos4, 2560, 1440},
    {Interpolation::Nearest, 1366, 768},  {Interpolation::Nearest, 2560, 1440}};
const GridRow kGridOther[] = {
    {Interpolation::Linear, 1366, 768},   {Interpolation::Linear, 2560, 1440},
    {Interpolation::Area, 1366, 768},     {Interpolation::Cubic, 1366, 768},
    {Interpolation::Lanczos4, 1366, 768}, {Interpolation::Nearest, 1366, 768}};
const GridRow kGridFew[] = {{Interpolation::Linear, 1366, 768},
                            {Interpolation::Area, 1366, 768},
                            {Interpolation::Cubic, 1366, 768}};

std::span<const GridRow> grid_rows(const GridSource& s) {
  if (s.depth == CV_8U && s.ch == 3) return kGridRgb;
  if (s.depth == CV_8U || s.ch == 3) return kGridOther;
  return kGridFew;
}

std::string grid_name(const GridRow& r) {
  return "resize " + std::string(to_string(r.interp)) + " " + std::to_string(r.w) + "x" +
         std::to_string(r.h);
}

// A 1920x1080 source of the grid (the picture of the main table, widened for u16 / f32).
cv::Mat grid_picture(const GridSource& s) {
  Image<u8> p = picture(1920, 1080, s.ch);
  cv::Mat m = as_mat(p.view()).clone(), out;
  if (s.depth == CV_8U) return m;
  m.convertTo(out, s.depth, s.depth == CV_16U ? 257.0 : 1.0 / 255.0);
  return out;
}

// ours(src, dst) into a view, or the returning form.
template <class T>
ImageView<T> as_view(cv::Mat& m) {
  return {m.ptr<T>(), Index(m.cols), Index(m.rows), m.channels(), Index(m.step)};
}

int cv_flag(Interpolation i) {
  switch (i) {
    case Interpolation::Nearest:
      return cv::INTER_NEAREST;
    case Interpolation::Cubic:
      return cv::INTER_CUBIC;
    case Interpolation::Lanczos4:
      return cv::INTER_LANCZOS4;
    case Interpolation::Area:
      return cv::INTER_AREA;
    default:
      return cv::INTER_LINEAR;
  }
}

// One call of a side: into `dst` (steady state), or the returning form when dst is null.
void grid_call(bool ours, const GridSource& gs, const GridRow& r, cv::Mat& src, cv::Mat* dst) {
  const cv::Size size(int(r.w), int(r.h));
  if (!ours) {
    if (dst) return cv::resize(src, *dst, size, 0, 0, cv_flag(r.interp));
    cv::Mat fresh;
    cv::resize(src, fresh, size, 0, 0, cv_flag(r.interp));
    return;
  }
  auto run = [&](auto tag) {
    using T = decltype(tag);
    const ImageView<const T> s = as_view<T>(src);
    if (dst) return resize<T>(s, as_view<T>(*dst), r.interp);
    (void)resize<T>(s, Size2{r.w, r.h}, r.interp);
  };
  if (gs.depth == CV_8U) return run(u8{});
  if (gs.depth == CV_16U) return run(u16{});
  run(f32{});
}

// A child process: the first call of one side, printed in ms.
int grid_child(const char* source, const char* row, int threads, bool ours) {
  for (const auto& gs : kGridSources) {
    if (std::string(gs.name) != source) continue;
    for (const auto& r : grid_rows(gs)) {
      if (grid_name(r) != row) continue;
      cv::Mat src = grid_picture(gs);
      set_threads(threads);
      cv::setNumThreads(threads);
      const auto t0 = Clock::now();
      grid_call(ours, gs, r, src, nullptr);
      std::printf("%.4f\n", std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      return 0;
    }
  }
  return 1;
}

// Median first-call time of a side over `runs` fresh processes of this program.
double first_call_ms(const std::string& self, const GridSource& gs, const GridRow& r, int threads,
                     bool ours, int runs) {
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const std::string cmd = "'" + self + "' --child " + gs.name + " '" + grid_name(r) + "' " +
                            std::to_string(threads) + (ours ? " ours" : " cv");
    FILE* p = popen(cmd.c_str(), "r");
    double v = -1;
    if (p) {
      if (std::fscanf(p, "%lf", &v) != 1) v = -1;
      pclose(p);
    }
    if (v >= 0) ms.push_back(v);
  }
  if (ms.empty()) return -1;
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

void resize_grid(const std::string& filter, const std::string& self, int first_runs) {
  std::printf("\nresize grid, 1920x1080 sources; first call: median of %d fresh processes a side\n",
              first_runs);
  std::printf("%-34s %-11s %3s %10s %10s %7s %10s %10s %7s\n", "op", "image", "thr", "ours_ms",
              "cv_ms", "ratio", "1st_ours", "1st_cv", "ratio");
  for (const auto& gs : kGridSources) {
    cv::Mat src;
    for (const auto& r : grid_rows(gs)) {
      const std::string name = grid_name(r);
      if (!matches(filter, name + " " + gs.name)) continue;
      if (src.empty()) src = grid_picture(gs);
      cv::Mat ours_dst(int(r.h), int(r.w), src.type()), cv_dst;
      for (int t : {1, 2}) {
        set_threads(t);
        cv::setNumThreads(t);
        const auto [ours, theirs] = median_pair_ms([&] { grid_call(true, gs, r, src, &ours_dst); },
                                                   [&] { grid_call(false, gs, r, src, &cv_dst); });
        std::printf("%-34s %-11s %3d %10.3f %10.3f %7.2f", name.c_str(), gs.name, t, ours, theirs,
                    ours / theirs);
        if (first_runs > 0) {
          const double a = first_call_ms(self, gs, r, t, true, first_runs);
          const double b = first_call_ms(self, gs, r, t, false, first_runs);
          std::printf(" %10.3f %10.3f %7.2f", a, b, a / b);
        }
        std::printf("\n");
        std::fflush(stdout);
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 6 && std::string(argv[1]) == "--child")
    return grid_child(argv[2], argv[3], std::atoi(argv[4]), std::string(argv[5]) == "ours");
  std::string filter;
  int first_runs = 5;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--first-runs") first_runs = std::max(0, std::atoi(argv[i + 1]));
    if (std::string(argv[i]) == "--runs") g_runs = std::max(1, std::atoi(argv[i + 1]));
    if (std::string(argv[i]) == "--filter" || std::string(argv[i]) == "--only")
      filter = argv[i + 1];
    if (std::string(argv[i]) == "--warm-ms") g_warm_ms = std::max(0.0, std::atof(argv[i + 1]));
  }
  std::printf(
      "imgproc1 benchmark: median of %d runs (rows under 2 ms: up to %d × as many), each after "
      "%.2f ms of untimed calls at 2+ threads; ours vs OpenCV %s\n",
      g_runs, kMaxRunsFactor, g_warm_ms, CV_VERSION);
  const double copy_gbs = stream_copy();
  std::printf("%-34s %-10s %3s %10s %10s %7s %9s %6s\n", "op", "image", "thr", "ours_ms", "cv_ms",
              "ratio", "ours_GB/s", "%copy");
  struct Sz {
    const char* name;
    Index w, h;
    int ch;
  } sizes[] = {
      {"1080p-grey", 1920, 1080, 1}, {"1080p-rgb", 1920, 1080, 3}, {"4k2-grey", 4096, 4096, 1}};
  for (const auto& sz : sizes) {
    Image<u8> src = picture(sz.w, sz.h, sz.ch);
    Image<u8> dst(sz.w, sz.h, sz.ch);
    Image<u8> half(sz.w / 2, sz.h / 2, sz.ch), big(sz.w * 3 / 2, sz.h * 3 / 2, sz.ch);
    Image<u8> grey(sz.w, sz.h, 1);
    cv::Mat s = as_mat(src.view()), d = as_mat(dst.view()), cvout;
    std::vector<u8> table(256);
    for (int i = 0; i < 256; ++i) table[std::size_t(i)] = u8(255 - i);
    const cv::Mat cvtable(1, 256, CV_8U, table.data());
    // cv::LUT takes 8-bit tables only: the u16 look-up is timed against cv's copy of the
    // same u16 image (the same bytes read and written, in the same layout), so its ratio is
    // the look-up's cost over a copy: 80 % of the copy's bandwidth is a ratio of 1.25.
    Image<u16> src16(sz.w, sz.h, sz.ch), dst16(sz.w, sz.h, sz.ch);
    for (Index y = 0; y < sz.h; ++y)
      for (Index x = 0; x < sz.w * sz.ch; ++x) src16.row(y)[x] = u16(src.row(y)[x] * 257 + x % 257);
    // 8-bit values in a u16 image (a u8 picture widened, as a 16-bit pipeline holds it): every
    // block of values lies within 256 of each other, the look-up's register path.
    Image<u16> src16n(sz.w, sz.h, sz.ch);
    for (Index y = 0; y < sz.h; ++y)
      for (Index x = 0; x < sz.w * sz.ch; ++x) src16n.row(y)[x] = u16(src.row(y)[x]);
    const cv::Mat s16(int(sz.h), int(sz.w), CV_16UC(sz.ch), src16.data(),
                      std::size_t(src16.cview().stride_bytes()));
    const cv::Mat s16n(int(sz.h), int(sz.w), CV_16UC(sz.ch), src16n.data(),
                       std::size_t(src16n.cview().stride_bytes()));
    cv::Mat d16(int(sz.h), int(sz.w), CV_16UC(sz.ch), dst16.data(),
                std::size_t(dst16.cview().stride_bytes()));
    std::vector<u16> table16(65536);
    for (std::size_t i = 0; i < table16.size(); ++i) table16[i] = u16(65535 - i);
    const double px_bytes = double(sz.w) * double(sz.h) * sz.ch * 2;
    const auto rot = rotation_matrix(sz.w / 2.0, sz.h / 2.0, 17.0);
    const cv::Mat cvrot = cv_matrix(rot, 2);
    // A keystone: w = 1.1 - 0.2 y / h, so rows shrink by 1/w (more at the top).
    math::Mat3d persp = math::Mat3d::identity();
    persp(2, 1) = -0.2 / double(sz.h);
    persp(2, 2) = 1.1;
    const cv::Mat cvpersp = cv_matrix(persp, 3);
    // A barrel-like map: positions moved towards the centre by a radius-dependent factor.
    Image<f32> map_x(sz.w, sz.h, 1), map_y(sz.w, sz.h, 1);
    for (Index y = 0; y < sz.h; ++y)
      for (Index x = 0; x < sz.w; ++x) {
        const double u = (x - sz.w / 2.0) / sz.w, v = (y - sz.h / 2.0) / sz.h;
        const double k = 1 + 0.15 * (u * u + v * v);
        map_x.at(x, y) = f32(sz.w / 2.0 + u * k * sz.w);
        map_y.at(x, y) = f32(sz.h / 2.0 + v * k * sz.h);
      }
    const cv::Mat cvmx(int(sz.h), int(sz.w), CV_32F, map_x.data(),
                       std::size_t(map_x.cview().stride_bytes()));
    const cv::Mat cvmy(int(sz.h), int(sz.w), CV_32F, map_y.data(),
                       std::size_t(map_y.cview().stride_bytes()));
    // Tables the peer's idiom builds per call (OpenCV has no gamma or solarise).
    auto cv_table_lut = [&](auto f) {
      u8 t[256];
      for (int i = 0; i < 256; ++i) t[i] = cv::saturate_cast<u8>(f(double(i)));
      cv::LUT(s, cv::Mat(1, 256, CV_8U, t), d);
    };
    std::vector<Case> cases = {
        {"copy (vc::copy; cv: copyTo)", [&] { copy<u8>(src.cview(), dst.view()); },
         [&] { s.copyTo(d); }, px_bytes},
        {"lut (table look-up)",
         [&] { apply_lut(src.cview(), dst.view(), std::span<const u8>(table)); },
         [&] { cv::LUT(s, cvtable, d); }, px_bytes},
        {"lut u16 (peer: u16 copyTo)",
         [&] { apply_lut(src16.cview(), dst16.view(), std::span<const u16>(table16)); },
         [&] { s16.copyTo(d16); }, 2 * px_bytes},
        {"lut u16 8-bit values (peer: copyTo)",
         [&] { apply_lut(src16n.cview(), dst16.view(), std::span<const u16>(table16)); },
         [&] { s16n.copyTo(d16); }, 2 * px_bytes},
        {"negate", [&] { negate<u8>(src.cview(), dst.view()); }, [&] { cv::bitwise_not(s, d); },
         px_bytes},
        {"contrast gain 1.5 bias -20", [&] { contrast<u8>(src.cview(), dst.view(), 1.5, -20); },
         [&] { s.convertTo(d, CV_8U, 1.5, -20); }, px_bytes},
        {"brightness +40", [&] { brightness<u8>(src.cview(), dst.view(), 40); },
         [&] { cv::add(s, cv::Scalar::all(40), d); }, px_bytes},
        {"gamma 0.45 (cv: LUT of pow)", [&] { gamma<u8>(src.cview(), dst.view(), 0.45); },
         [&] { cv_table_lut([](double v) { return 255 * std::pow(v / 255, 0.45); }); }, px_bytes},
        {"solarise 128 (cv: LUT)", [&] { solarise<u8>(src.cview(), dst.view(), 128); },
         [&] { cv_table_lut([](double v) { return v > 128 ? 255 - v : v; }); }, px_bytes},
        {"threshold binary 128", [&] { threshold<u8>(src.cview(), dst.view(), 128, 255); },
         [&] { cv::threshold(s, d, 128, 255, cv::THRESH_BINARY); }, px_bytes},
        {"histogram 256 bins", [&] { (void)histogram<u8>(src.cview(), 256); },
         [&] {
           // Ours counts every channel: so does the peer, one calcHist per channel.
           const int bins[] = {256};
           const float r[] = {0, 256};
           const float* rs[] = {r};
           for (int c = 0; c < sz.ch; ++c) {
             const int chs[] = {c};
             cv::calcHist(&s, 1, chs, cv::Mat(), cvout, 1, bins, rs);
           }
         }},
        {"flip horizontal", [&] { flip<u8>(src.cview(), dst.view(), FlipMode::Horizontal); },
         [&] { cv::flip(s, d, 1); }, px_bytes},
        {"resize linear 1/2", [&] { resize<u8>(src.cview(), half.view(), Interpolation::Linear); },
         [&] {
           cv::resize(s, cvout, cv::Size(int(sz.w / 2), int(sz.h / 2)), 0, 0, cv::INTER_LINEAR);
         }},
        {"resize linear 1.5x", [&] { resize<u8>(src.cview(), big.view(), Interpolation::Linear); },
         [&] {
           cv::resize(s, cvout, cv::Size(int(sz.w * 3 / 2), int(sz.h * 3 / 2)), 0, 0,
                      cv::INTER_LINEAR);
         }},
        {"resize cubic 1.5x", [&] { resize<u8>(src.cview(), big.view(), Interpolation::Cubic); },
         [&] {
           cv::resize(s, cvout, cv::Size(int(sz.w * 3 / 2), int(sz.h * 3 / 2)), 0, 0,
                      cv::INTER_CUBIC);
         }},
        {"resize area 1/2", [&] { resize<u8>(src.cview(), half.view(), Interpolation::Area); },
         [&] {
           cv::resize(s, cvout, cv::Size(int(sz.w / 2), int(sz.h / 2)), 0, 0, cv::INTER_AREA);
         }},
        {"warp_affine rotate 17 linear", [&] { warp_affine<u8>(src.cview(), dst.view(), rot); },
         [&] { cv::warpAffine(s, d, cvrot, s.size()); }},
        {"warp_perspective keystone linear",
         [&] { warp_perspective<u8>(src.cview(), dst.view(), persp); },
         [&] { cv::warpPerspective(s, d, cvpersp, s.size()); }},
        {"remap barrel linear",
         [&] { remap<u8>(src.cview(), dst.view(), map_x.cview(), map_y.cview()); },
         [&] { cv::remap(s, d, cvmx, cvmy, cv::INTER_LINEAR); }},
    };
    if (sz.ch == 1) {
      // cv::normalize stretches with the image's min and max over all channels: grey only.
      cases.push_back({"stretch min-max (cv: normalize)",
                       [&] { stretch<u8>(src.cview(), dst.view(), 0); },
                       [&] { cv::normalize(s, d, 0, 255, cv::NORM_MINMAX); }, px_bytes});
      cases.push_back({"equalize_hist", [&] { equalize_hist<u8>(src.cview(), dst.view()); },
                       [&] { cv::equalizeHist(s, d); }});
      cases.push_back({"clahe clip 2 tiles 8",
                       [&] {
                         clahe(src.cview(), dst.view(), {2.0, 8, 8});
                       },
                       [&] { cv::createCLAHE(2.0, cv::Size(8, 8))->apply(s, d); }});
      // cv::threshold with THRESH_OTSU chooses T and writes the thresholded image; it cannot
      // do the first alone, so ours does both too (timing our choice of T alone was unfair).
      cases.push_back(
          {"otsu threshold (choose T, apply)",
           [&] { threshold<u8>(src.cview(), dst.view(), otsu_threshold(src.cview()), 255); },
           [&] { cv::threshold(s, d, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU); }});
      cases.push_back({"adaptive mean block 11",
                       [&] {
                         adaptive_threshold(src.cview(), dst.view(), 255, AdaptiveMethod::Mean,
                                            ThresholdMode::Binary, 11, 2);
                       },
                       [&] {
                         cv::adaptiveThreshold(s, d, 255, cv::ADAPTIVE_THRESH_MEAN_C,
                                               cv::THRESH_BINARY, 11, 2);
                       }});
    } else {
      cases.push_back({"rgb -> grey",
                       [&] {
                         convert_colour<u8>(src.cview(), grey.view(), ColourSpace::Rgb,
                                            ColourSpace::Grey);
                       },
                       [&] { cv::cvtColor(s, cvout, cv::COLOR_RGB2GRAY); }});
      cases.push_back(
          {"rgb -> hsv",
           [&] { convert_colour<u8>(src.cview(), dst.view(), ColourSpace::Rgb, ColourSpace::Hsv); },
           [&] { cv::cvtColor(s, cvout, cv::COLOR_RGB2HSV); }});
      cases.push_back({"rgb -> ycrcb",
                       [&] {
                         convert_colour<u8>(src.cview(), dst.view(), ColourSpace::Rgb,
                                            ColourSpace::YCrCb);
                       },
                       [&] { cv::cvtColor(s, cvout, cv::COLOR_RGB2YCrCb); }});
      cases.push_back(
          {"rgb -> lab",
           [&] { convert_colour<u8>(src.cview(), dst.view(), ColourSpace::Rgb, ColourSpace::Lab); },
           [&] { cv::cvtColor(s, cvout, cv::COLOR_RGB2Lab); }});
    }
    for (const auto& c : cases) {
      if (!matches(filter, c.name)) continue;
      for (int t : {1, 2}) {
        set_threads(t);
        cv::setNumThreads(t);
        const auto [ours, theirs] = median_pair_ms(c.ours, c.theirs);
        char gbs[32] = "", pct[16] = "";
        if (c.bytes > 0) {
          const double g = c.bytes / (ours * 1e6);
          std::snprintf(gbs, sizeof gbs, "%9.1f", g);
          std::snprintf(pct, sizeof pct, "%5.0f%%", 100 * g / copy_gbs);
        }
        std::printf("%-34s %-10s %3d %10.3f %10.3f %7.2f %9s %6s\n", c.name.c_str(), sz.name, t,
                    ours, theirs, ours / theirs, gbs, pct);
        std::fflush(stdout);
      }
    }
  }
  char self[4096] = {};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  resize_grid(filter, n > 0 ? std::string(self, std::size_t(n)) : std::string(argv[0]), first_runs);
  return 0;
}
