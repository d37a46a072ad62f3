// Compositing benchmark: vc::imgproc::composite against pixman (the Porter–Duff engine under
// Cairo and X, SSE2/SSSE3 fast paths, one thread) on premultiplied RGBA u8, in the same run,
// ours and pixman timed in alternation, at 1 and 2 threads of ours (pixman has no threads, so
// the 2-thread rows compare our two threads with its one). Rows: the common operators over a
// whole 1920×1080 picture, and over with A of an odd size at an odd place (partly outside).
// The straight-alpha rows have no pixman counterpart (pixman is premultiplied only); they
// show what straight alpha costs against premultiplied, ours to ours.
// Besides the steady state it times the first call of each side in a fresh process of this
// program (`--child`), as a new user meets it. Prints one row per case: medians and
// ratio ours/pixman.
//   composite_bench [--runs N] [--first-runs N]
#include <pixman.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "fresh_process.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/composite.hpp"

using namespace vc;
using namespace vc::imgproc;
using Clock = std::chrono::steady_clock;

namespace {

int g_runs = 15;

struct Row {
  const char* name;
  CompositeOp op;
  pixman_op_t pop;
  Index aw, ah;  // A's size
  raster::Point at;
};
constexpr Index kW = 1920, kH = 1080;
const Row kRows[] = {
    {"over 1920x1080", CompositeOp::Over, PIXMAN_OP_OVER, kW, kH, {0, 0}},
    {"in 1920x1080", CompositeOp::In, PIXMAN_OP_IN, kW, kH, {0, 0}},
    {"atop 1920x1080", CompositeOp::Atop, PIXMAN_OP_ATOP, kW, kH, {0, 0}},
    {"xor 1920x1080", CompositeOp::Xor, PIXMAN_OP_XOR, kW, kH, {0, 0}},
    {"plus 1920x1080", CompositeOp::Plus, PIXMAN_OP_ADD, kW, kH, {0, 0}},
    {"over 1367x771 at 731,409", CompositeOp::Over, PIXMAN_OP_OVER, 1367, 771, {731, 409}},
};

// Premultiplied RGBA, as tightly packed 32-bit pixels (pixman needs stride % 4 == 0, which
// RGBA rows always have), a third of it opaque, a sixth transparent.
std::vector<std::uint32_t> picture(Index w, Index h, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::uint32_t> p(std::size_t(w * h));
  for (auto& v : p) {
    const unsigned k = rng() % 6;
    const unsigned a = k < 2 ? 255 : k == 2 ? 0 : rng() % 256;
    const unsigned r = rng() % (a + 1), g = rng() % (a + 1), b = rng() % (a + 1);
    v = r | g << 8 | b << 16 | a << 24;  // a8b8g8r8: R, G, B, A in memory
  }
  return p;
}

struct Bufs {
  std::vector<std::uint32_t> a, b;
  explicit Bufs(const Row& r) : a(picture(r.aw, r.ah, 1)), b(picture(kW, kH, 2)) {}
};

ImageView<u8> view(std::vector<std::uint32_t>& v, Index w, Index h) {
  return {reinterpret_cast<u8*>(v.data()), w, h, 4};
}

// Both sides composite in place into B, pixman's only form: the same memory traffic. B
// changes from call to call; the operators' cost depends on A's alphas, which do not.
void ours(Bufs& s, const Row& r, AlphaMode mode) {
  composite<u8>(view(s.a, r.aw, r.ah), view(s.b, kW, kH), view(s.b, kW, kH), r.op, r.at, mode);
}

void theirs(Bufs& s, const Row& r) {
  pixman_image_t* src =
      pixman_image_create_bits(PIXMAN_a8b8g8r8, int(r.aw), int(r.ah), s.a.data(), int(4 * r.aw));
  pixman_image_t* dst =
      pixman_image_create_bits(PIXMAN_a8b8g8r8, int(kW), int(kH), s.b.data(), int(4 * kW));
  pixman_image_composite32(r.pop, src, nullptr, dst, int(-r.at.x), int(-r.at.y), 0, 0, 0, 0,
                           int(kW), int(kH));
  pixman_image_unref(src);
  pixman_image_unref(dst);
}

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Medians of both sides timed in alternation, each call after an untimed one of its own.
std::pair<double, double> median_pair(const std::function<void()>& a,
                                      const std::function<void()>& b) {
  std::vector<double> ta, tb;
  for (int i = 0; i < g_runs; ++i) {
    a();
    auto t0 = Clock::now();
    a();
    ta.push_back(ms_since(t0));
    b();
    t0 = Clock::now();
    b();
    tb.push_back(ms_since(t0));
  }
  std::sort(ta.begin(), ta.end());
  std::sort(tb.begin(), tb.end());
  return {ta[ta.size() / 2], tb[tb.size() / 2]};
}

}  // namespace

int main(int argc, char** argv) {
  int first_runs = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--runs" && i + 1 < argc)
      g_runs = std::max(1, std::atoi(argv[++i]));
    else if (arg == "--first-runs" && i + 1 < argc)
      first_runs = std::max(0, std::atoi(argv[++i]));
    else if (arg == "--child" && i + 3 < argc) {
      // --child ROW SIDE THREADS: one call, its time in ms on stdout.
      const Row& r = kRows[std::atoi(argv[i + 1])];
      set_threads(std::atoi(argv[i + 3]));
      Bufs s(r);
      const auto t0 = Clock::now();
      if (std::string(argv[i + 2]) == "ours")
        ours(s, r, AlphaMode::Premultiplied);
      else
        theirs(s, r);
      std::printf("%.4f\n", ms_since(t0));
      return 0;
    } else {
      std::fprintf(stderr, "usage: composite_bench [--runs N] [--first-runs N]\n");
      return 2;
    }
  }
  std::printf("composite vs pixman %s, premultiplied RGBA u8 into 1920x1080; ms (medians of %d)\n",
              pixman_version_string(), g_runs);
  std::printf("%-28s %3s %9s %9s %6s %10s %10s %6s\n", "case", "thr", "ours", "pixman", "ratio",
              "first ours", "first pix", "ratio");
  for (int threads : {1, 2}) {
    set_threads(threads);
    for (std::size_t k = 0; k < std::size(kRows); ++k) {
      const Row& r = kRows[k];
      Bufs s(r);
      const auto [a, b] =
          median_pair([&] { ours(s, r, AlphaMode::Premultiplied); }, [&] { theirs(s, r); });
      double fa = -1, fb = -1;
      if (first_runs > 0) {
        const std::string base = std::string(argv[0]) + " --child " + std::to_string(k) + " ";
        fa = bench::median_child_ms(base + "ours " + std::to_string(threads), first_runs);
        fb = bench::median_child_ms(base + "pixman " + std::to_string(threads), first_runs);
      }
      std::printf("%-28s %3d %9.3f %9.3f %6.2f %10.3f %10.3f %6.2f\n", r.name, threads, a, b, a / b,
                  fa, fb, fb > 0 ? fa / fb : 0.0);
    }
    // Straight alpha against our own premultiplied path (no pixman counterpart).
    const Row& r = kRows[0];
    Bufs s(r);
    const auto [st, pm] = median_pair([&] { ours(s, r, AlphaMode::Straight); },
                                      [&] { ours(s, r, AlphaMode::Premultiplied); });
    std::printf("%-28s %3d %9.3f %9.3f %6.2f   (straight / our premultiplied)\n",
                "over straight 1920x1080", threads, st, pm, st / pm);
  }
  return 0;
}
