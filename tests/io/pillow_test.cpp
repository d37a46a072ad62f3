// Pillow (python3-pil 9.4, run as Debian's /usr/bin/python3 on small files) as the second
// oracle: it reads our GIF, ICO, TIFF and WebP files to the pixels we wrote, and we read the
// files it writes — GIF animations it crops to sub-rectangles with disposal, interlaced GIFs,
// ICO with PNG and BMP entries, palette / Group 4 / 16-bit / float / RGBA TIFFs, WebP with
// alpha — to the pixels it decodes; and its EXIF tags and exif_transpose agree with ours.
// OpenCV 4.6 reads none of GIF or ICO, and no 2- or 4-bit TIFF: Pillow is the peer there.

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>

#include "io_test_util.hpp"
#include "vc/io/exif.hpp"

namespace vc::io::test::pillow_test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* kPython = "/usr/bin/python3";
const std::string kOracle = std::string(VC_TEST_DATA_DIR) + "/../io/pillow_oracle.py";

bool run(const std::string& args) {
  const std::string cmd = std::string(kPython) + " '" + kOracle + "' " + args;
  return std::system(cmd.c_str()) == 0;
}

json load(const fs::path& p) {
  std::ifstream f(p);
  return json::parse(f);
}

std::vector<unsigned char> slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// Any u8 image as RGBA (grey spread to RGB, opaque when it has no alpha).
Image<u8> rgba_of(const AnyImage& any) {
  const Image<u8>& img = as<u8>(any);
  Image<u8> out(img.width(), img.height(), 4);
  const int ch = img.channels();
  for (Index y = 0; y < img.height(); ++y)
    for (Index x = 0; x < img.width(); ++x) {
      const u8* p = img.row(y) + x * ch;
      u8* o = out.row(y) + 4 * x;
      o[0] = p[0], o[1] = ch >= 3 ? p[1] : p[0], o[2] = ch >= 3 ? p[2] : p[0];
      o[3] = ch == 4 ? p[3] : ch == 2 ? p[1] : 255;
    }
  return out;
}

// Pixels that differ between our image and Pillow's RGBA dump; colour under alpha 0 is
// not compared (GIF keeps none, and the two libraries need not agree on what it is).
std::int64_t rgba_differences(const AnyImage& ours, const json& frame) {
  const Image<u8> a = rgba_of(ours);
  const auto raw = slurp(frame["raw"]);
  EXPECT_EQ(a.width(), frame["size"][0].get<Index>());
  EXPECT_EQ(a.height(), frame["size"][1].get<Index>());
  if (raw.size() != std::size_t(a.width() * a.height() * 4)) return -1;
  std::int64_t n = 0;
  for (Index y = 0; y < a.height(); ++y)
    for (Index x = 0; x < a.width(); ++x) {
      const u8* p = a.row(y) + 4 * x;
      const unsigned char* q = raw.data() + 4 * (y * a.width() + x);
      if (p[3] == 0 && q[3] == 0) continue;
      n += p[0] != q[0] || p[1] != q[1] || p[2] != q[2] || p[3] != q[3];
    }
  return n;
}

template <class T>
std::int64_t raw_differences(const AnyImage& ours, const json& frame) {
  const Image<T>& a = as<T>(ours);
  const auto raw = slurp(frame["raw"]);
  if (raw.size() != std::size_t(a.width() * a.height()) * sizeof(T)) return -1;
  std::int64_t n = 0;
  for (Index y = 0; y < a.height(); ++y)
    for (Index x = 0; x < a.width(); ++x) {
      T v;
      std::memcpy(&v, raw.data() + sizeof(T) * std::size_t(y * a.width() + x), sizeof(T));
      n += v != a.at(x, y);
    }
  return n;
}

std::int64_t differences(const AnyImage& ours, const json& frame) {
  const std::string mode = frame["mode"];
  if (mode == "I;16") return raw_differences<u16>(ours, frame);
  if (mode == "F") return raw_differences<f32>(ours, frame);
  return rgba_differences(ours, frame);
}

TEST(Pillow, WeReadPillowsFiles) {
  const auto dir = temp_dir("pillow_writes");
  ASSERT_TRUE(run("write '" + dir.string() + "'"));
  const json m = load(dir / "manifest.json");
  ReadOptions stored;
  stored.apply_orientation = false;  // Pillow's decoding is of the stored pixels
  for (const json& e : m["files"]) {
    const std::string path = e["file"];
    SCOPED_TRACE(path);
    auto images = read_images(path, stored);
    if (e["format"] == "ICO") {
      // Pillow lists the sizes smallest first.
      std::sort(images.begin(), images.end(),
                [](const AnyImage& a, const AnyImage& b) { return a.width() < b.width(); });
    }
    ASSERT_EQ(images.size(), e["frames"].size());
    for (std::size_t k = 0; k < images.size(); ++k)
      EXPECT_EQ(differences(images[k], e["frames"][k]), 0) << "frame " << k;
    const ImageInfo info = decode_info(read_file(path), path);
    if (e["format"] == "GIF" && images.size() > 1) {
      for (std::size_t k = 0; k < images.size(); ++k)
        EXPECT_EQ(info.delays_ms[k], e["frames"][k]["duration"].get<int>());
      EXPECT_EQ(info.loop_count, e["loop"].get<int>());
    }
  }
  // EXIF tags as Pillow wrote them.
  const json& want = m["exif"];
  const auto jpeg = read_file((dir / "exif.jpg").string());
  const std::optional<Exif> exif = read_exif(jpeg, "exif.jpg");
  ASSERT_TRUE(exif.has_value());
  EXPECT_EQ(exif->make, want["make"]);
  EXPECT_EQ(exif->model, want["model"]);
  EXPECT_EQ(exif->orientation, want["orientation"]);
  EXPECT_DOUBLE_EQ(*exif->exposure_time_s, want["exposure_time_s"].get<double>());
  EXPECT_DOUBLE_EQ(*exif->f_number, want["f_number"].get<double>());
  EXPECT_DOUBLE_EQ(*exif->iso, want["iso"].get<double>());
  EXPECT_DOUBLE_EQ(*exif->focal_length_mm, want["focal_length_mm"].get<double>());
  EXPECT_NEAR(*exif->gps_latitude_deg, want["gps_latitude_deg"].get<double>(), 1e-12);
  EXPECT_NEAR(*exif->gps_longitude_deg, want["gps_longitude_deg"].get<double>(), 1e-12);
  EXPECT_DOUBLE_EQ(*exif->gps_altitude_m, want["gps_altitude_m"].get<double>());
  const auto model = std::find_if(exif->tags.begin(), exif->tags.end(),
                                  [](const ExifField& t) { return t.name == "Model"; });
  ASSERT_NE(model, exif->tags.end());
  EXPECT_EQ(model->value, "EOS 5D");
  // Our upright WebP is Pillow's exif_transpose.
  const AnyImage upright = read_image((dir / "exif.webp").string());
  EXPECT_EQ(differences(upright, m["upright_webp"]), 0);
}

TEST(Pillow, PillowReadsOurFiles) {
  const auto dir = temp_dir("pillow_reads");
  std::vector<std::string> paths;
  std::vector<std::vector<AnyImage>> written;
  auto add = [&](const std::string& name, std::vector<AnyImage> images,
                 const WriteOptions& o = {}) {
    const std::string p = (dir / name).string();
    write_images(p, images, o);
    paths.push_back(p);
    written.push_back(std::move(images));
  };
  auto one = [](AnyImage a) {
    std::vector<AnyImage> v;
    v.push_back(std::move(a));
    return v;
  };
  // A picture of few colours (GIF) with a transparent pixel in every sixth.
  auto few = [](Index w, Index h, int ch, std::uint32_t seed) {
    Image<u8> img(w, h, ch);
    for (Index y = 0; y < h; ++y)
      for (Index x = 0; x < w; ++x) {
        const int k = int((x * 5 + y * 3 + seed) % 50);
        for (int c = 0; c < std::min(ch, 3); ++c) img.at(x, y, c) = u8(k * (3 + c * 2));
        if (ch == 4) img.at(x, y, 3) = (x + y + seed) % 6 ? 255 : 0;
      }
    return img;
  };
  add("rgb.gif", one(AnyImage(few(21, 13, 3, 0))));
  add("grey.gif", one(AnyImage(few(21, 13, 1, 1))));
  {
    std::vector<AnyImage> frames;
    for (std::uint32_t s = 0; s < 3; ++s) frames.emplace_back(few(18, 11, 4, s * 7));
    WriteOptions o;
    o.frame_delays_ms = {60, 90, 150};
    add("anim.gif", std::move(frames), o);
  }
  {
    std::vector<AnyImage> sizes;
    sizes.emplace_back(make_pattern<u8>(16, 16, 4, 1));
    sizes.emplace_back(make_pattern<u8>(32, 32, 4, 2));
    sizes.emplace_back(make_pattern<u8>(48, 48, 4, 3));
    WriteOptions o;
    o.ico_png_from = 48;
    add("icon.ico", std::move(sizes), o);
  }
  add("rgb.tif", one(AnyImage(make_pattern<u8>(23, 9, 3, 4))));
  WriteOptions deflate;
  deflate.compression = Compression::Deflate;
  add("rgba.tif", one(AnyImage(make_pattern<u8>(23, 9, 4, 5))), deflate);
  add("grey16.tif", one(AnyImage(make_pattern<u16>(23, 9, 1, 6))));
  add("float.tif", one(AnyImage(make_float_pattern(23, 9, 1))));
  WriteOptions tiled;
  tiled.tiff_tile = 16;
  add("tiled.tif", one(AnyImage(make_pattern<u8>(37, 21, 3, 7))), tiled);
  WriteOptions indexed;
  indexed.indexed = true;
  add("pal2.tif", one(AnyImage(few(21, 13, 3, 2))), indexed);
  WriteOptions lossless;
  lossless.lossless = true;
  add("alpha.webp", one(AnyImage(make_pattern<u8>(20, 12, 4, 8))), lossless);

  std::string args = "read '" + (dir / "out.json").string() + "'";
  for (const auto& p : paths) args += " '" + p + "'";
  ASSERT_TRUE(run(args));
  const json result = load(dir / "out.json");
  ASSERT_EQ(result.size(), paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    SCOPED_TRACE(paths[i]);
    const json& e = result[i];
    ASSERT_EQ(e["frames"].size(), written[i].size());
    auto images = std::move(written[i]);
    if (e["format"] == "ICO")
      std::sort(images.begin(), images.end(),
                [](const AnyImage& a, const AnyImage& b) { return a.width() < b.width(); });
    for (std::size_t k = 0; k < images.size(); ++k) {
      // What each format keeps: GIF drops the colour of transparent pixels (compared only
      // where alpha is not 0).
      EXPECT_EQ(differences(images[k], e["frames"][k]), 0) << "frame " << k;
    }
    if (paths[i].ends_with("anim.gif")) {
      EXPECT_EQ(e["frames"][1]["duration"].get<int>(), 90);
      EXPECT_EQ(e["loop"].get<int>(), 0);
    }
  }
}

}  // namespace
}  // namespace vc::io::test::pillow_test
