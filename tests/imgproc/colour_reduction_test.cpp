// Palette quantisation and dithering: median cut and Floyd–Steinberg against Pillow
// (python3-pil 9.4, Image.quantize, run as Debian's /usr/bin/python3 on small files), error
// diffusion against a whole-image reference that reads like the kernels' definition, the
// Bayer matrix against the published 4×4 one, and bad arguments.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "imgproc1_util.hpp"
#include "vc/core/error.hpp"
#include "vc/imgproc/dither.hpp"
#include "vc/imgproc/palette.hpp"
#include "vc/io/image_io.hpp"

using namespace vc;
using namespace vc::imgproc;
using vc::test1::random_image;
using vc::test1::smooth_image;

namespace {

namespace fs = std::filesystem;

std::vector<unsigned char> slurp(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// Indices that differ between ours and Pillow's dump of the same size.
std::int64_t index_differences(const Image<u8>& ours, const std::vector<unsigned char>& theirs) {
  EXPECT_EQ(theirs.size(), std::size_t(ours.width() * ours.height()));
  if (theirs.size() != std::size_t(ours.width() * ours.height())) return -1;
  std::int64_t n = 0;
  for (Index y = 0; y < ours.height(); ++y)
    for (Index x = 0; x < ours.width(); ++x)
      n += ours.at(x, y) != theirs[std::size_t(y * ours.width() + x)];
  return n;
}

std::int64_t differences(const Image<u8>& a, const Image<u8>& b) {
  EXPECT_EQ(a.size(), b.size());
  std::int64_t n = 0;
  for (Index y = 0; y < a.height(); ++y)
    for (Index x = 0; x < a.width(); ++x) n += a.at(x, y) != b.at(x, y);
  return n;
}

// A whole-image error buffer: each pixel's value is its input plus the weighted errors of the
// pixels before it, divided (toward zero) once; the error is that value minus the colour
// chosen. Kernel entries are (dx, dy, weight) in scan direction.
struct Tap {
  int dx, dy, weight;
};
Image<u8> diffuse_reference(const Image<u8>& src, const Palette& pal, const std::vector<Tap>& taps,
                            int divisor, bool serpentine) {
  const Index w = src.width(), h = src.height();
  std::vector<int> acc(std::size_t(w * h * 3), 0);
  Image<u8> out(w, h, 1);
  for (Index y = 0; y < h; ++y) {
    const bool back = serpentine && y % 2 == 1;
    for (Index i = 0; i < w; ++i) {
      const Index x = back ? w - 1 - i : i;
      int v[3];
      for (int c = 0; c < 3; ++c) {
        const int in = src.at(x, y, src.channels() >= 3 ? c : 0);
        v[c] = std::clamp(in + acc[std::size_t((y * w + x) * 3 + c)] / divisor, 0, 255);
      }
      int best = 0, best_d = 1 << 30;
      for (std::size_t k = 0; k < pal.colours.size(); ++k) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d += (v[c] - pal.colours[k][c]) * (v[c] - pal.colours[k][c]);
        if (d < best_d) best_d = d, best = int(k);
      }
      out.at(x, y) = u8(best);
      for (const Tap& t : taps) {
        const Index tx = x + (back ? -t.dx : t.dx), ty = y + t.dy;
        if (tx < 0 || tx >= w || ty >= h) continue;
        for (int c = 0; c < 3; ++c)
          acc[std::size_t((ty * w + tx) * 3 + c)] +=
              t.weight * (v[c] - pal.colours[std::size_t(best)][c]);
      }
    }
  }
  return out;
}

const std::vector<Tap> kFloydSteinberg = {{1, 0, 7}, {-1, 1, 3}, {0, 1, 5}, {1, 1, 1}};
const std::vector<Tap> kAtkinson = {{1, 0, 1}, {2, 0, 1}, {-1, 1, 1},
                                    {0, 1, 1}, {1, 1, 1}, {0, 2, 1}};

Palette cube_palette() {  // the eight corners of the RGB cube
  Palette p;
  for (int i = 0; i < 8; ++i)
    p.colours.push_back({u8(i & 4 ? 255 : 0), u8(i & 2 ? 255 : 0), u8(i & 1 ? 255 : 0)});
  return p;
}

}  // namespace

// A photo-like image whose last three columns are black, white, white. Pillow's topalette
// (Convert.c) ends each row by storing the blue channel's carried errors in all three
// channels of the row-end slot, so its last column departs from Floyd–Steinberg; here the
// black column's errors are >= 0 (nothing of it rounds up to white), so the white columns
// after it stay exactly white with no error, and that slot holds zero either way.
Image<u8> fs_test_image() {
  Image<u8> img = smooth_image(97, 61, 3, 7, 3.0);
  const Index w = img.width();
  for (Index y = 0; y < img.height(); ++y)
    for (int c = 0; c < 3; ++c) {
      img.at(w - 3, y, c) = 0;
      img.at(w - 2, y, c) = img.at(w - 1, y, c) = 255;
    }
  return img;
}

// One Pillow run for all the cases: median cut at several sizes on a photo-like image, on a
// grey one, on noise of more than 65536 colours (the histogram drops low bits), on an image
// of fewer colours than asked; Floyd–Steinberg to the eight corners of the cube (a palette
// whose nearest colours Pillow's lookup cache of 4×4×8-level cells finds exactly: the
// boundaries at 127.5 fall between cells, so the dithering itself is compared).
TEST(ColourReduction, MedianCutAndFloydSteinbergAsPillow) {
  const fs::path dir = fs::temp_directory_path() / ("vc_quantise_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  struct Case {
    std::string name;
    Image<u8> img;
    int colours;  // 0: Floyd–Steinberg to the cube
  };
  Image<u8> few(23, 17, 3);
  for (Index y = 0; y < few.height(); ++y)
    for (Index x = 0; x < few.width(); ++x)
      for (int c = 0; c < 3; ++c) few.at(x, y, c) = u8(((x / 5 + y / 4) % 5) * 50 + c * 3);
  std::vector<Case> cases;
  cases.push_back({"photo7", smooth_image(97, 61, 3, 5, 6.0), 7});
  cases.push_back({"photo64", smooth_image(97, 61, 3, 5, 6.0), 64});
  cases.push_back({"photo256", smooth_image(83, 59, 3, 9, 12.0), 256});
  cases.push_back({"grey16", smooth_image(71, 53, 1, 3, 4.0), 16});
  cases.push_back({"noise32", random_image<u8>(300, 230, 3, 17), 32});
  cases.push_back({"few16", few.clone(), 16});
  cases.push_back({"fs_cube", fs_test_image(), 0});
  nlohmann::json list = nlohmann::json::array();
  for (const Case& c : cases) {
    const std::string png = (dir / (c.name + ".png")).string();
    io::write_image(png, AnyImage(c.img.clone()));
    nlohmann::json j = {{"image", png}, {"out", (dir / c.name).string()}};
    if (c.colours > 0) {
      j["kind"] = "median_cut";
      j["colours"] = c.colours;
    } else {
      j["kind"] = "floyd_steinberg";
      nlohmann::json pal = nlohmann::json::array();
      for (const Rgb8& k : cube_palette().colours) pal.push_back({k[0], k[1], k[2]});
      j["palette"] = pal;
    }
    list.push_back(j);
  }
  std::ofstream(dir / "cases.json") << list.dump();
  const std::string cmd = "/usr/bin/python3 '" + std::string(VC_TEST_DATA_DIR) +
                          "/../imgproc/pillow_quantise.py' '" + (dir / "cases.json").string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const auto idx = slurp(dir / (c.name + ".idx"));
    if (c.colours == 0) {
      const Image<u8> ours =
          dither_indices(c.img.cview(), cube_palette(), {Dither::FloydSteinberg});
      EXPECT_EQ(index_differences(ours, idx), 0);
      continue;
    }
    const Quantised q = median_cut(c.img.cview(), c.colours);
    ASSERT_LE(q.palette.colours.size(), std::size_t(c.colours));
    const auto pal = slurp(dir / (c.name + ".pal"));
    ASSERT_GE(pal.size(), 3 * q.palette.colours.size());
    for (std::size_t k = 0; k < q.palette.colours.size(); ++k)
      for (int ch = 0; ch < 3; ++ch)
        EXPECT_EQ(q.palette.colours[k][std::size_t(ch)], pal[3 * k + std::size_t(ch)])
            << "entry " << k << " channel " << ch;
    EXPECT_EQ(index_differences(q.indices, idx), 0);
  }
  // The image of five colours keeps exactly its five.
  EXPECT_EQ(median_cut(few.cview(), 16).palette.colours.size(), 5u);
  fs::remove_all(dir);
}

TEST(ColourReduction, ErrorDiffusionEqualsTheWholeImageReference) {
  const Image<u8> img = smooth_image(45, 31, 3, 11, 20.0);
  const Palette pal = median_cut(img.cview(), 12).palette;
  for (const bool serpentine : {false, true}) {
    SCOPED_TRACE(serpentine ? "serpentine" : "raster");
    EXPECT_EQ(differences(dither_indices(img.cview(), pal, {Dither::FloydSteinberg, serpentine}),
                          diffuse_reference(img, pal, kFloydSteinberg, 16, serpentine)),
              0);
    EXPECT_EQ(differences(dither_indices(img.cview(), pal, {Dither::Atkinson, serpentine}),
                          diffuse_reference(img, pal, kAtkinson, 8, serpentine)),
              0);
  }
  // Serpentine scanning changes the result (the odd rows run the other way).
  EXPECT_GT(differences(dither_indices(img.cview(), pal, {Dither::FloydSteinberg, false}),
                        dither_indices(img.cview(), pal, {Dither::FloydSteinberg, true})),
            0);
}

// 25 % grey to black and white through the 4×4 Bayer matrix
//   0  8  2 10 / 12  4 14  6 / 3 11  1  9 / 15  7 13  5   (Bayer 1973)
// lights exactly the four cells of 12 and above, in every tile.
TEST(ColourReduction, Bayer4OnQuarterGreyLightsTheTopFourThresholds) {
  static constexpr int kBayer4[4][4] = {
      {0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
  Image<u8> grey(9, 7, 1);
  for (Index y = 0; y < grey.height(); ++y)
    for (Index x = 0; x < grey.width(); ++x) grey.at(x, y) = 64;
  const Palette bw{{{0, 0, 0}, {255, 255, 255}}};
  const Image<u8> out = dither_indices(grey.cview(), bw, {Dither::Bayer4});
  for (Index y = 0; y < out.height(); ++y)
    for (Index x = 0; x < out.width(); ++x)
      EXPECT_EQ(out.at(x, y), kBayer4[y % 4][x % 4] >= 12 ? 1 : 0) << x << "," << y;
  // Every grey level in a 2x2 tile: level v lights the cells whose offset brings it to 128.
  const Image<u8> ramp = [] {
    Image<u8> r(256, 2, 1);
    for (Index x = 0; x < 256; ++x) r.at(x, 0) = r.at(x, 1) = u8(x);
    return r;
  }();
  const Image<u8> b2 = dither_indices(ramp.cview(), bw, {Dither::Bayer2});
  int lit_before = 0;
  for (Index x = 0; x + 1 < 256; x += 2) {  // pairs of columns make whole 2x2 tiles
    const int lit = b2.at(x, 0) + b2.at(x + 1, 0) + b2.at(x, 1) + b2.at(x + 1, 1);
    EXPECT_GE(lit, lit_before) << "level " << x;
    lit_before = lit;
  }
  EXPECT_EQ(b2.at(0, 0) + b2.at(1, 0), 0);
  // A palette of one colour has no spacing: every pixel is that colour.
  const Image<u8> one = dither_indices(ramp.cview(), Palette{{{128, 128, 128}}}, {Dither::Bayer8});
  for (Index x = 0; x < 256; ++x) EXPECT_EQ(one.at(x, 1), 0);
  EXPECT_EQ(b2.at(254, 1) + b2.at(255, 1), 2);
}

TEST(ColourReduction, AlphaIsKeptAndGreyStaysGrey) {
  Image<u8> rgba = smooth_image(19, 13, 4, 2, 5.0);
  const Palette pal = median_cut(rgba.cview(), 6).palette;
  const Image<u8> out = dither_to_palette(rgba.cview(), pal, {Dither::Atkinson});
  ASSERT_EQ(out.channels(), 4);
  for (Index y = 0; y < out.height(); ++y)
    for (Index x = 0; x < out.width(); ++x) {
      EXPECT_EQ(out.at(x, y, 3), rgba.at(x, y, 3));
      const Rgb8 c{out.at(x, y, 0), out.at(x, y, 1), out.at(x, y, 2)};
      EXPECT_NE(std::find(pal.colours.begin(), pal.colours.end(), c), pal.colours.end());
    }
  const Image<u8> grey = smooth_image(19, 13, 1, 2, 5.0);
  const Image<u8> g = dither_to_palette(grey.cview(), median_cut(grey.cview(), 4).palette);
  EXPECT_EQ(g.channels(), 1);
  // Nearest colour: ties go to the lower index.
  Image<u8> mid(1, 1, 1);
  mid.at(0, 0) = 15;
  EXPECT_EQ(nearest_indices(mid.cview(), Palette{{{10, 10, 10}, {20, 20, 20}}}).at(0, 0), 0);
}

TEST(ColourReduction, BadArgumentsNameTheOperation) {
  const Image<u8> img = smooth_image(8, 8, 3, 1);
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] { median_cut(img.cview(), 0); }).find("median_cut"), std::string::npos);
  EXPECT_NE(message([&] { median_cut(img.cview(), 257); }).find("colours"), std::string::npos);
  EXPECT_NE(message([&] { dither_indices(img.cview(), Palette{}); }).find("palette"),
            std::string::npos);
  Palette big;
  big.colours.resize(257);
  EXPECT_NE(message([&] { dither_to_palette(img.cview(), big); }).find("1..256"),
            std::string::npos);
  EXPECT_NE(message([&] { median_cut(Image<u8>().cview(), 4); }).find("median_cut"),
            std::string::npos);
  Image<u8> idx = Image<u8>::zeros(2, 1, 1);
  idx.at(1, 0) = 3;
  EXPECT_NE(message([&] {
              palette_colours(idx.cview(), Palette{{{1, 2, 3}}});
            }).find("index 3"),
            std::string::npos);
}
