// Codec and conversion speed against the peers, measured in the same run: PNG, JPEG, TIFF (LZW),
// WebP (lossy, quality 90) and OpenEXR (half, ZIP) decode and encode (ours: libspng / our PNG
// encoder, libjpeg-turbo, libtiff, libwebp, OpenEXR through vc::io; OpenCV: imdecode / imencode
// over the same libraries), GIF against giflib called directly (OpenCV 4.6 has no GIF codec:
// DGifSlurp / EGifSpew of the same 256-colour picture), and the u8 <-> f32 conversion
// (vc::convert vs Mat::convertTo), on a 1920x1080 RGB picture with photo-like content, at 1
// and 2 threads. Prints the median of several runs of each and the ratio ours / peer (below
// 1: ours is faster). PNG encoding is timed at each side's default (ours level 1, OpenCV's
// imwrite without parameters: level 1, Z_RLE) and at level 6, on that picture and on an
// odd-sized RGBA one (1001x777), in the steady state and as a first call: one encode in a
// fresh process of this program (`--child`), thread pool start, dispatch and allocation
// included, median of --first-runs processes a side.
//
//   codec_bench [--runs N] [--first-runs N]
#include <gif_lib.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <opencv2/core.hpp>

#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>
#include <vector>

#include "fresh_process.hpp"
#include "vc/core/convert.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"
#include "vc/imgproc/palette.hpp"
#include "vc/io/image_io.hpp"
#include "vc/raster/draw.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// Smooth shading, hard-edged shapes and a little sensor noise: what a codec sees in a photo
// (pure noise would be incompressible, pure gradients trivially compressible).
vc::Image<vc::u8> photo_like(vc::Index w, vc::Index h) {
  vc::Image<vc::u8> img(w, h, 3);
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.f, 3.f);
  for (vc::Index y = 0; y < h; ++y)
    for (vc::Index x = 0; x < w; ++x) {
      const double u = double(x) / double(w), v = double(y) / double(h);
      const double sky = 0.5 + 0.5 * std::cos(std::numbers::pi * v);
      const double base[3] = {90 + 120 * sky * u + 20 * std::sin(9 * u + 4 * v),
                              110 + 100 * sky + 25 * std::sin(7 * v - 3 * u),
                              140 + 90 * sky * (1 - u) + 15 * std::cos(11 * u * v)};
      for (int c = 0; c < 3; ++c)
        img.at(x, y, c) = vc::saturate<vc::u8>(base[c] + double(noise(rng)));
    }
  std::uniform_int_distribution<vc::Index> px(0, w - 1), py(0, h - 1), pr(10, 120);
  std::uniform_real_distribution<double> col(0, 255);
  for (int i = 0; i < 60; ++i)
    vc::raster::fill_circle(img.view(), {px(rng), py(rng)}, pr(rng),
                            {col(rng), col(rng), col(rng)});
  for (int i = 0; i < 30; ++i) {
    std::vector<vc::raster::Contour> poly(1);
    const double cx = double(px(rng)), cy = double(py(rng));
    for (int k = 0; k < 7; ++k)
      poly[0].push_back({cx + 150 * std::cos(k * 0.9 + i), cy + 110 * std::sin(k * 1.3 + i)});
    vc::raster::fill_polygon(img.view(), poly, vc::raster::FillRule::EvenOdd,
                             {col(rng), col(rng), col(rng)});
  }
  // Mild texture over the shapes so they are not flat.
  for (vc::Index y = 0; y < h; ++y)
    for (vc::Index x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        img.at(x, y, c) = vc::saturate<vc::u8>(int(img.at(x, y, c)) + int(noise(rng) * 0.5f));
  return img;
}

template <class F>
double median_ms(int runs, F&& fn) {
  fn();  // warm-up
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = Clock::now();
    fn();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms.size() % 2 ? ms[ms.size() / 2] : 0.5 * (ms[ms.size() / 2 - 1] + ms[ms.size() / 2]);
}

// giflib on its own: the peer of our GIF codec (the same library, without vc::io around it).
struct GifBuffer {
  std::vector<unsigned char> bytes;
  std::size_t pos = 0;
};
int gif_read(GifFileType* g, GifByteType* buf, int n) {
  auto* b = static_cast<GifBuffer*>(g->UserData);
  const std::size_t k = std::min<std::size_t>(std::size_t(n), b->bytes.size() - b->pos);
  std::memcpy(buf, b->bytes.data() + b->pos, k);
  b->pos += k;
  return int(k);
}
int gif_write(GifFileType* g, const GifByteType* buf, int n) {
  auto* b = static_cast<GifBuffer*>(g->UserData);
  b->bytes.insert(b->bytes.end(), buf, buf + n);
  return n;
}
void giflib_decode(const std::vector<unsigned char>& bytes) {
  GifBuffer in{bytes};
  int err = 0;
  GifFileType* g = DGifOpen(&in, gif_read, &err);
  DGifSlurp(g);
  DGifCloseFile(g, &err);
}
void giflib_encode(const std::vector<GifByteType>& indices, int w, int h, ColorMapObject* map) {
  GifBuffer out;
  int err = 0;
  GifFileType* g = EGifOpen(&out, gif_write, &err);
  EGifPutScreenDesc(g, w, h, 8, 0, map);
  EGifPutImageDesc(g, 0, 0, w, h, false, nullptr);
  for (int y = 0; y < h; ++y)
    EGifPutLine(g, const_cast<GifByteType*>(indices.data()) + std::size_t(y) * std::size_t(w), w);
  EGifCloseFile(g, &err);
}

// The picture of a PNG row: "photo" 1920x1080 RGB, or "rgba" 1001x777 RGBA (the photo's
// top-left corner with a radial alpha).
vc::AnyImage png_picture(const std::string& name) {
  vc::Image<vc::u8> photo = photo_like(1920, 1080);
  if (name == "photo") return vc::AnyImage(std::move(photo));
  const vc::Index w = 1001, h = 777;
  vc::Image<vc::u8> img(w, h, 4);
  for (vc::Index y = 0; y < h; ++y)
    for (vc::Index x = 0; x < w; ++x) {
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = photo.at(x, y, c);
      const double r = std::hypot(double(x - w / 2), double(y - h / 2)) / double(w / 2);
      img.at(x, y, 3) = vc::saturate<vc::u8>(255.0 * std::max(0.0, 1.0 - r * r));
    }
  return vc::AnyImage(std::move(img));
}

// One PNG encode of a side: ours at `level` (0: our default), OpenCV at `level` (0: imencode
// without parameters).
struct PngEncode {
  const vc::AnyImage& img;
  cv::Mat mat;
  int level;
  explicit PngEncode(const vc::AnyImage& image, int lv) : img(image), level(lv) {
    const auto& px = img.get<vc::u8>();
    mat = cv::Mat(int(px.height()), int(px.width()), CV_8UC(px.channels()),
                  const_cast<vc::u8*>(px.data()), size_t(px.stride_bytes()));
  }
  std::size_t ours() const {
    vc::io::WriteOptions o;
    if (level > 0) o.png_compression = level;
    return vc::io::encode_image(img, vc::io::ImageFormat::Png, o).size();
  }
  std::size_t opencv() const {
    std::vector<uchar> b;
    std::vector<int> params;
    if (level > 0) params = {cv::IMWRITE_PNG_COMPRESSION, level};
    cv::imencode(".png", mat, b, params);
    return b.size();
  }
};

// A child process: the first PNG encode of one side, printed in ms.
int png_child(const std::string& picture, int level, int threads, bool ours) {
  const vc::AnyImage img = png_picture(picture);
  const PngEncode enc(img, level);
  vc::set_threads(threads);
  cv::setNumThreads(threads);
  const auto t0 = Clock::now();
  (void)(ours ? enc.ours() : enc.opencv());
  std::printf("%.4f\n", std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  return 0;
}

// Median first-encode time of a side over `runs` fresh processes of this program.
double first_png_ms(const std::string& self, const std::string& picture, int level, int threads,
                    bool ours, int runs) {
  return vc::bench::median_child_ms("'" + self + "' --child " + picture + " " +
                                        std::to_string(level) + " " + std::to_string(threads) +
                                        (ours ? " ours" : " cv"),
                                    runs);
}

// PNG encode rows: steady state and first call, both sides, at each side's default and at
// level 6.
void png_encode_rows(const std::string& self, int runs, int first_runs) {
  std::printf("\nPNG encode; first call: median of %d fresh processes a side\n", first_runs);
  std::printf("%-24s %7s %9s %9s %10s %10s %7s %9s %9s %7s\n", "op", "threads", "ours_B",
              "opencv_B", "ours_ms", "opencv_ms", "ratio", "first_ours", "first_cv", "ratio");
  for (const char* picture : {"photo", "rgba"}) {
    const vc::AnyImage img = png_picture(picture);
    for (int level : {0, 6}) {
      const PngEncode enc(img, level);
      const std::size_t ours_b = enc.ours(), cv_b = enc.opencv();
      for (int threads : {1, 2}) {
        vc::set_threads(threads);
        cv::setNumThreads(threads);
        const double a = median_ms(runs, [&] { (void)enc.ours(); });
        const double b = median_ms(runs, [&] { (void)enc.opencv(); });
        double fa = -1, fb = -1;
        if (first_runs > 0) {
          fa = first_png_ms(self, picture, level, threads, true, first_runs);
          fb = first_png_ms(self, picture, level, threads, false, first_runs);
        }
        const std::string op =
            std::string("png_encode ") + picture + (level == 0 ? " default" : " level6");
        std::printf("%-24s %7d %9zu %9zu %10.3f %10.3f %7.2f %9.3f %9.3f %7.2f\n", op.c_str(),
                    threads, ours_b, cv_b, a, b, a / b, fa, fb, fb > 0 ? fa / fb : 0.0);
        std::fflush(stdout);
      }
    }
  }
}

void row(const std::string& op, int threads, double ours, double theirs) {
  std::printf("%-22s %7d %10.3f %10.3f %7.2f\n", op.c_str(), threads, ours, theirs, ours / theirs);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 6 && std::strcmp(argv[1], "--child") == 0)
    return png_child(argv[2], std::atoi(argv[3]), std::atoi(argv[4]),
                     std::strcmp(argv[5], "ours") == 0);
  int runs = 9, first_runs = 5;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else if (std::strcmp(argv[i], "--first-runs") == 0 && i + 1 < argc)
      first_runs = std::max(0, std::atoi(argv[++i]));
  }
  const vc::Index w = 1920, h = 1080;
  vc::AnyImage photo(photo_like(w, h));
  const vc::Image<vc::u8>& px = photo.get<vc::u8>();
  // OpenCV sees the same bytes (it calls them BGR; the work is the same).
  cv::Mat mat(int(h), int(w), CV_8UC3, const_cast<vc::u8*>(px.data()), size_t(px.stride_bytes()));

  vc::io::WriteOptions png_opts;
  png_opts.png_compression = 6;
  vc::io::WriteOptions jpg_opts;
  jpg_opts.quality = 95;
  const std::vector<int> cv_png{cv::IMWRITE_PNG_COMPRESSION, 6};
  const std::vector<int> cv_jpg{cv::IMWRITE_JPEG_QUALITY, 95};

  const auto png = vc::io::encode_image(photo, vc::io::ImageFormat::Png, png_opts);
  const auto jpg = vc::io::encode_image(photo, vc::io::ImageFormat::Jpeg, jpg_opts);
  std::vector<uchar> cv_png_bytes, cv_jpg_bytes;
  cv::imencode(".png", mat, cv_png_bytes, cv_png);
  cv::imencode(".jpg", mat, cv_jpg_bytes, cv_jpg);

  std::printf("codec_bench: %lldx%lld RGB u8, median of %d runs, SIMD target %s\n", (long long)w,
              (long long)h, runs, vc::simd_target_name());
  std::printf("sizes: PNG level 6 ours %zu B, OpenCV %zu B; JPEG q95 ours %zu B, OpenCV %zu B\n",
              png.size(), cv_png_bytes.size(), jpg.size(), cv_jpg_bytes.size());
  std::printf(
      "decoders read the same bytes (ours' encoding, PNG level 6); encoders use the same "
      "settings\n\n");

  // TIFF (LZW), WebP (lossy q90), EXR (half, ZIP), GIF (256 colours).
  vc::io::WriteOptions webp_opts;
  webp_opts.quality = 90;
  const std::vector<int> cv_tiff{cv::IMWRITE_TIFF_COMPRESSION, 5};
  const std::vector<int> cv_webp{cv::IMWRITE_WEBP_QUALITY, 90};
  const std::vector<int> cv_exr{cv::IMWRITE_EXR_TYPE, cv::IMWRITE_EXR_TYPE_HALF};
  const auto tif = vc::io::encode_image(photo, vc::io::ImageFormat::Tiff);
  const auto webp = vc::io::encode_image(photo, vc::io::ImageFormat::Webp, webp_opts);
  vc::AnyImage photo_f(vc::convert_to<vc::f32, vc::u8>(px.cview(), 1.f / 255.f));
  const auto exr = vc::io::encode_image(photo_f, vc::io::ImageFormat::Exr);
  cv::Mat mat_f;
  mat.convertTo(mat_f, CV_32F, 1.0 / 255.0);
  std::vector<uchar> cv_tif_bytes, cv_webp_bytes, cv_exr_bytes;
  cv::imencode(".tiff", mat, cv_tif_bytes, cv_tiff);
  cv::imencode(".webp", mat, cv_webp_bytes, cv_webp);
  cv::imencode(".exr", mat_f, cv_exr_bytes, cv_exr);
  const auto q = vc::imgproc::median_cut(px.cview(), 256);
  vc::AnyImage photo_256(vc::imgproc::palette_colours(q.indices.cview(), q.palette));
  const auto gif = vc::io::encode_image(photo_256, vc::io::ImageFormat::Gif);
  std::vector<GifByteType> gif_indices(std::size_t(w * h));
  for (vc::Index y = 0; y < h; ++y)
    for (vc::Index x = 0; x < w; ++x) gif_indices[std::size_t(y * w + x)] = q.indices.at(x, y);
  std::vector<GifColorType> colours(256, GifColorType{0, 0, 0});
  for (std::size_t i = 0; i < q.palette.colours.size(); ++i)
    colours[i] = {q.palette.colours[i][0], q.palette.colours[i][1], q.palette.colours[i][2]};
  ColorMapObject* gif_map = GifMakeMapObject(256, colours.data());
  std::printf(
      "sizes: TIFF LZW ours %zu B, OpenCV %zu B; WebP q90 ours %zu B, OpenCV %zu B; "
      "EXR half ZIP ours %zu B, OpenCV %zu B; GIF ours %zu B\n",
      tif.size(), cv_tif_bytes.size(), webp.size(), cv_webp_bytes.size(), exr.size(),
      cv_exr_bytes.size(), gif.size());
  auto as_uchars = [](const std::vector<std::byte>& b) {
    return std::vector<uchar>(reinterpret_cast<const uchar*>(b.data()),
                              reinterpret_cast<const uchar*>(b.data()) + b.size());
  };
  const auto tif_u = as_uchars(tif), webp_u = as_uchars(webp), exr_u = as_uchars(exr),
             gif_u = as_uchars(gif);
  ::setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 1);
  std::printf("%-22s %7s %10s %10s %7s\n", "op", "threads", "ours_ms", "peer_ms", "ratio");

  const std::vector<uchar> png_u(reinterpret_cast<const uchar*>(png.data()),
                                 reinterpret_cast<const uchar*>(png.data()) + png.size());
  const std::vector<uchar> jpg_u(reinterpret_cast<const uchar*>(jpg.data()),
                                 reinterpret_cast<const uchar*>(jpg.data()) + jpg.size());
  vc::Image<vc::f32> f(w, h, 3);
  vc::Image<vc::u8> back(w, h, 3);
  cv::Mat cv_f, cv_back;
  vc::convert<vc::u8, vc::f32>(px.cview(), f.view(), 1.f / 255.f);
  mat.convertTo(cv_f, CV_32F, 1.0 / 255.0);

  for (int threads : {1, 2}) {
    vc::set_threads(threads);
    cv::setNumThreads(threads);
    row("png_decode", threads,
        median_ms(runs, [&] { (void)vc::io::decode_image(png, "bench.png"); }),
        median_ms(runs, [&] { (void)cv::imdecode(png_u, cv::IMREAD_UNCHANGED); }));
    row("jpeg_decode", threads,
        median_ms(runs, [&] { (void)vc::io::decode_image(jpg, "bench.jpg"); }),
        median_ms(runs, [&] { (void)cv::imdecode(jpg_u, cv::IMREAD_UNCHANGED); }));
    row("jpeg_encode", threads,
        median_ms(runs,
                  [&] { (void)vc::io::encode_image(photo, vc::io::ImageFormat::Jpeg, jpg_opts); }),
        median_ms(runs, [&] {
          std::vector<uchar> b;
          cv::imencode(".jpg", mat, b, cv_jpg);
        }));
    row("tiff_decode", threads,
        median_ms(runs, [&] { (void)vc::io::decode_image(tif, "bench.tif"); }),
        median_ms(runs, [&] { (void)cv::imdecode(tif_u, cv::IMREAD_UNCHANGED); }));
    row("tiff_encode", threads,
        median_ms(runs, [&] { (void)vc::io::encode_image(photo, vc::io::ImageFormat::Tiff); }),
        median_ms(runs, [&] {
          std::vector<uchar> b;
          cv::imencode(".tiff", mat, b, cv_tiff);
        }));
    row("webp_decode", threads,
        median_ms(runs, [&] { (void)vc::io::decode_image(webp, "bench.webp"); }),
        median_ms(runs, [&] { (void)cv::imdecode(webp_u, cv::IMREAD_UNCHANGED); }));
    row("webp_encode", threads,
        median_ms(runs,
                  [&] { (void)vc::io::encode_image(photo, vc::io::ImageFormat::Webp, webp_opts); }),
        median_ms(runs, [&] {
          std::vector<uchar> b;
          cv::imencode(".webp", mat, b, cv_webp);
        }));
    row("exr_decode", threads,
        median_ms(runs, [&] { (void)vc::io::decode_image(exr, "bench.exr"); }),
        median_ms(runs, [&] { (void)cv::imdecode(exr_u, cv::IMREAD_UNCHANGED); }));
    row("exr_encode", threads,
        median_ms(runs, [&] { (void)vc::io::encode_image(photo_f, vc::io::ImageFormat::Exr); }),
        median_ms(runs, [&] {
          std::vector<uchar> b;
          cv::imencode(".exr", mat_f, b, cv_exr);
        }));
    row("gif_decode (giflib)", threads,
        median_ms(runs, [&] { (void)vc::io::decode_image(gif, "bench.gif"); }),
        median_ms(runs, [&] { giflib_decode(gif_u); }));
    row("gif_encode (giflib)", threads,
        median_ms(runs, [&] { (void)vc::io::encode_image(photo_256, vc::io::ImageFormat::Gif); }),
        median_ms(runs, [&] { giflib_encode(gif_indices, int(w), int(h), gif_map); }));
    // Conversions write into existing buffers on both sides (no allocation timed).
    row("convert_u8_f32", threads,
        median_ms(3 * runs,
                  [&] { vc::convert<vc::u8, vc::f32>(px.cview(), f.view(), 1.f / 255.f); }),
        median_ms(3 * runs, [&] { mat.convertTo(cv_f, CV_32F, 1.0 / 255.0); }));
    row("convert_f32_u8", threads,
        median_ms(3 * runs, [&] { vc::convert<vc::f32, vc::u8>(f.cview(), back.view(), 255.f); }),
        median_ms(3 * runs, [&] { cv_f.convertTo(cv_back, CV_8U, 255.0); }));
  }
  GifFreeMapObject(gif_map);
  char self[4096] = {};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  png_encode_rows(n > 0 ? std::string(self, std::size_t(n)) : std::string(argv[0]), runs,
                  first_runs);
  return 0;
}
