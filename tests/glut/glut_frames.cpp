// glut_frames: checks on the frames a GLUT program wrote (VC_GLUT_CAPTURE, PPM), for
// tests/glut/teapot.sh. PATTERN is a printf pattern with one integer (frame-%d.ppm).
//   glut_frames count PATTERN N        exactly N frames: 0 .. N-1 exist, N does not
//   glut_frames same A B N             frames 0 .. N-1 of A and B are identical
//   glut_frames near OURS MESA N       ... agree as two GL implementations do (see kTolerance)
//   glut_frames shot SHOT.xwd PATTERN [last]  an xwd screenshot of the window equals one of
//                                      the frames (the last one)
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

namespace {

struct Rgb {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // top row first
  bool operator==(const Rgb&) const = default;
};

std::string frame_path(const std::string& pattern, int n) {
  char buf[4096];
  std::snprintf(buf, sizeof buf, pattern.c_str(), n);
  return buf;
}

std::optional<std::string> slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// Binary PPM (P6, maxval 255), as viscomp and freeglut_driver.c write it.
std::optional<Rgb> read_ppm(const std::string& path) {
  const auto data = slurp(path);
  if (!data) return std::nullopt;
  Rgb im;
  int maxval = 0, used = 0;
  if (std::sscanf(data->c_str(), "P6 %d %d %d%n", &im.width, &im.height, &maxval, &used) != 3 ||
      maxval != 255 || im.width <= 0 || im.height <= 0) {
    std::cerr << path << ": not a binary 8-bit PPM\n";
    std::exit(1);
  }
  const std::size_t n = std::size_t(im.width) * std::size_t(im.height) * 3;
  if (data->size() < std::size_t(used) + 1 + n) {
    std::cerr << path << ": truncated\n";
    std::exit(1);
  }
  im.pixels.assign(data->begin() + used + 1, data->begin() + used + 1 + std::ptrdiff_t(n));
  return im;
}

// An xwd dump of a 24-bit TrueColor window (ZPixmap, 32 bits a pixel, masks ff0000/ff00/ff).
Rgb read_xwd(const std::string& path) {
  const auto data = slurp(path);
  auto field = [&](int i) {
    const auto* p = reinterpret_cast<const unsigned char*>(data->data()) + 4 * i;
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
  };
  if (!data || data->size() < 100 || field(2) != 2 || field(11) != 32 || field(12) < 1 ||
      field(14) != 0xff0000 || field(16) != 0xff) {
    std::cerr << path << ": not an xwd dump of a 24-bit TrueColor window\n";
    std::exit(1);
  }
  Rgb im;
  im.width = int(field(4));
  im.height = int(field(5));
  const bool msb = field(7) == 1;
  const std::size_t line = field(12), start = field(0) + std::size_t(field(19)) * 12;
  if (data->size() < start + line * std::size_t(im.height)) {
    std::cerr << path << ": truncated\n";
    std::exit(1);
  }
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const auto* p = reinterpret_cast<const unsigned char*>(data->data()) + start +
                      std::size_t(y) * line + std::size_t(x) * 4;
      const std::uint8_t rgb[3] = {msb ? p[1] : p[2], msb ? p[2] : p[1], msb ? p[3] : p[0]};
      im.pixels.insert(im.pixels.end(), rgb, rgb + 3);
    }
  return im;
}

Rgb frame(const std::string& pattern, int n) {
  auto im = read_ppm(frame_path(pattern, n));
  if (!im) {
    std::cerr << frame_path(pattern, n) << ": missing\n";
    std::exit(1);
  }
  return *im;
}

int count(const std::string& pattern, int n) {
  for (int i = 0; i < n; ++i) frame(pattern, i);
  if (read_ppm(frame_path(pattern, n))) {
    std::cerr << pattern << ": more than " << n << " frames\n";
    return 1;
  }
  return 0;
}

// viscomp and Mesa (llvmpipe) rasterise the same triangles with the same rules; what differs
// is rounding: interpolated colours by a level here and there, and pixels on a silhouette or
// a shared edge whose centre lies within rounding of the edge, which either side may take (a
// foreground/background swap, large in value). for scale, Mesa's own llvmpipe and
// softpipe disagree on 1.4 % of a lit sphere's pixels. Measured on these frames: at most 0.3 %
// of the pixels differ at all and 0.05 % by more than 2 levels.
struct Tolerance {
  double any = 0.01;        // fraction of pixels that may differ
  double beyond_2 = 0.002;  // ... by more than 2 levels in a channel
} constexpr kTolerance;

int near(const std::string& ours, const std::string& mesa, int n) {
  int status = count(ours, n) | count(mesa, n);
  for (int i = 0; i < n; ++i) {
    const Rgb a = frame(ours, i), b = frame(mesa, i);
    if (a.width != b.width || a.height != b.height) {
      std::cerr << "frame " << i << ": " << a.width << "x" << a.height << " against " << b.width
                << "x" << b.height << "\n";
      status = 1;
      continue;
    }
    std::size_t any = 0, beyond = 0;
    for (std::size_t p = 0; p < a.pixels.size(); p += 3) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.pixels[p + c]) - b.pixels[p + c]));
      any += d > 0;
      beyond += d > 2;
    }
    const double total = double(a.width) * a.height;
    std::printf("frame %2d: %5zu pixels differ (%.3f %%), %4zu by more than 2 (%.3f %%)\n", i, any,
                100.0 * any / total, beyond, 100.0 * beyond / total);
    if (any > kTolerance.any * total || beyond > kTolerance.beyond_2 * total) status = 1;
  }
  return status;
}

int same(const std::string& a, const std::string& b, int n) {
  int status = 0;
  for (int i = 0; i < n; ++i)
    if (!(frame(a, i) == frame(b, i))) {
      std::cerr << "frame " << i << " differs\n";
      status = 1;
    }
  return status;
}

int shot(const std::string& xwd, const std::string& pattern, bool last) {
  const Rgb s = read_xwd(xwd);
  int n = 0;
  while (std::filesystem::exists(frame_path(pattern, n))) ++n;
  // Newest first: the window shows a recent frame (frames are written whole, then renamed).
  for (int i = n - 1; i >= (last ? n - 1 : 0); --i)
    if (const auto f = read_ppm(frame_path(pattern, i)); f && *f == s) {
      std::printf("%s is frame %d of %d\n", xwd.c_str(), i, n);
      return 0;
    }
  std::cerr << xwd << ": the window does not show " << (last ? "the last" : "any") << " of the "
            << n << " captured frames\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  if (a.size() == 3 && a[0] == "count") return count(a[1], std::atoi(a[2].c_str()));
  if (a.size() == 4 && a[0] == "same") return same(a[1], a[2], std::atoi(a[3].c_str()));
  if (a.size() == 4 && a[0] == "near") return near(a[1], a[2], std::atoi(a[3].c_str()));
  if ((a.size() == 3 || (a.size() == 4 && a[3] == "last")) && a[0] == "shot")
    return shot(a[1], a[2], a.size() == 4);
  std::cerr << "usage: glut_frames count|same|near|shot ... (see the source)\n";
  return 2;
}
