// The study JPEG encoder: its DCT against the formula and OpenCV's cv::dct, its quantisation
// and Huffman tables against the ones libjpeg-turbo writes, and its files decoded by
// libjpeg-turbo with the quality libjpeg-turbo's own files have at the same setting.
#include "vc/io/compression/jpeg_study.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <random>

#include "vc/core/error.hpp"
#include "vc/io/image_io.hpp"

namespace vc::io::compression {
namespace {

using Bytes = std::vector<std::uint8_t>;

// 10 log10(255² / MSE).
double psnr(ImageView<const u8> a, ImageView<const u8> b) {
  double se = 0;
  for (Index y = 0; y < a.height(); ++y)
    for (Index i = 0; i < a.row_elements(); ++i) {
      const double d = double(a.row(y)[i]) - double(b.row(y)[i]);
      se += d * d;
    }
  return 10 * std::log10(255.0 * 255.0 * double(a.height() * a.row_elements()) / se);
}

TEST(JpegStudy, DctIsTheFormulaAndOpenCVs) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    Block f;
    cv::Mat m(8, 8, CV_64F);
    for (int i = 0; i < 64; ++i) {
      f[std::size_t(i)] = float(int(rng() % 256) - 128);
      m.at<double>(i / 8, i % 8) = f[std::size_t(i)];
    }
    cv::Mat cvF;
    cv::dct(m, cvF);
    const Block ref = dct8x8_reference(f), fast = dct8x8(f), back = idct8x8(fast);
    for (int i = 0; i < 64; ++i) {
      // Coefficients reach ±1024: 1e-5 of that range, the bound (float rounding of
      // the separable passes is about 1e-4 absolute).
      EXPECT_NEAR(ref[std::size_t(i)], cvF.at<double>(i / 8, i % 8), 1e-5 * 1024) << i;
      EXPECT_NEAR(fast[std::size_t(i)], ref[std::size_t(i)], 1e-5 * 1024) << i;
      EXPECT_NEAR(back[std::size_t(i)], f[std::size_t(i)], 1e-3) << i;
    }
  }
}

// The payload of every segment with `marker` in a JPEG file.
std::vector<Bytes> segments(const Bytes& file, std::uint8_t marker) {
  std::vector<Bytes> out;
  for (std::size_t i = 2; i + 4 <= file.size() && file[i] == 0xFF;) {
    const std::uint8_t m = file[i + 1];
    const std::size_t len = std::size_t(file[i + 2]) << 8 | file[i + 3];
    if (m == marker)
      out.emplace_back(file.begin() + std::ptrdiff_t(i + 4),
                       file.begin() + std::ptrdiff_t(i + 2 + len));
    if (m == 0xDA) break;
    i += 2 + len;
  }
  return out;
}

Image<u8> picture(Index w, Index h) {
  Image<u8> img(w, h, 3);
  std::mt19937 rng(2);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x) {
      img.at(x, y, 0) = u8(128 + 100 * std::sin(double(x) / 9) + rng() % 9);
      img.at(x, y, 1) = u8((x * 255 / w + y * 255 / h) / 2);
      img.at(x, y, 2) = u8(((x / 12 + y / 12) % 2) * 200 + 20);
    }
  return img;
}

Bytes libjpeg_file(const Image<u8>& img, int quality) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "vc_jpeg_study_ref.jpg").string();
  WriteOptions w;
  w.quality = quality;
  write_image(path, AnyImage(img.clone()), w);
  std::ifstream in(path, std::ios::binary);
  Bytes b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(path);
  return b;
}

TEST(JpegStudy, TablesAreTheOnesLibjpegWrites) {
  const Image<u8> img = picture(40, 24);
  for (int q : {1, 10, 25, 50, 75, 90, 100}) {
    const Bytes theirs = libjpeg_file(img, q);
    const Bytes ours = jpeg_study_encode(img.cview(), {.quality = q, .subsample = true});
    const auto their_dqt = segments(theirs, 0xDB), our_dqt = segments(ours, 0xDB);
    // libjpeg writes one DQT segment per table, we write both in one: compare the tables.
    Bytes a, b;
    for (const Bytes& s : their_dqt) a.insert(a.end(), s.begin(), s.end());
    for (const Bytes& s : our_dqt) b.insert(b.end(), s.begin(), s.end());
    EXPECT_EQ(a, b) << "quality " << q;
    Bytes ha, hb;
    for (const Bytes& s : segments(theirs, 0xC4)) ha.insert(ha.end(), s.begin(), s.end());
    for (const Bytes& s : segments(ours, 0xC4)) hb.insert(hb.end(), s.begin(), s.end());
    EXPECT_EQ(ha, hb) << "quality " << q;
  }
}

TEST(JpegStudy, FilesDecodeInLibjpegAsWellAsItsOwn) {
  // Odd sizes: partial MCUs on both edges; grey and colour, 4:2:0 and 4:4:4.
  const Image<u8> rgb = picture(101, 67);
  Image<u8> grey(101, 67, 1);
  for (Index y = 0; y < 67; ++y)
    for (Index x = 0; x < 101; ++x) grey.at(x, y) = rgb.at(x, y, 0);
  const std::string path = (std::filesystem::temp_directory_path() / "vc_jpeg_study.jpg").string();
  const Image<u8>* images[] = {&rgb, &grey};
  for (const Image<u8>* img : images)
    for (int q : {30, 75, 95})
      for (bool sub : {true, false}) {
        const Bytes ours = jpeg_study_encode(img->cview(), {.quality = q, .subsample = sub});
        std::ofstream(path, std::ios::binary)
            .write(reinterpret_cast<const char*>(ours.data()), std::streamsize(ours.size()));
        const AnyImage back = read_image(path);
        ASSERT_EQ(back.width(), 101);
        ASSERT_EQ(back.height(), 67);
        ASSERT_EQ(back.channels(), img->channels());
        const double p_ours = psnr(img->cview(), back.get<u8>().cview());
        const Bytes theirs = libjpeg_file(*img, q);
        std::ofstream(path, std::ios::binary)
            .write(reinterpret_cast<const char*>(theirs.data()), std::streamsize(theirs.size()));
        const double p_theirs = psnr(img->cview(), read_image(path).get<u8>().cview());
        // Same tables, same subsampling (libjpeg subsamples 4:2:0 by default: compare with it
        // only then); the float DCT and rounding differ from libjpeg's integer ones, so the
        // quality may differ by a fraction of a dB and the size by a few per cent.
        if (sub || img->channels() == 1) {
          EXPECT_NEAR(p_ours, p_theirs, 0.5) << "q " << q << " channels " << img->channels();
          EXPECT_NEAR(double(ours.size()), double(theirs.size()), 0.05 * double(theirs.size()))
              << "q " << q << " channels " << img->channels();
        } else {
          EXPECT_GT(p_ours, p_theirs - 0.5) << "4:4:4 keeps at least 4:2:0's quality";
        }
      }
  std::filesystem::remove(path);
}

TEST(JpegStudy, BadArgumentsAreErrors) {
  Image<u8> rgba(4, 4, 4), g(4, 4, 1);
  EXPECT_THROW(jpeg_study_encode(rgba.cview()), Error);
  EXPECT_THROW(jpeg_study_encode(g.cview(), {.quality = 0, .subsample = true}), Error);
  EXPECT_THROW(jpeg_study_encode(Image<u8>().cview()), Error);
}

}  // namespace
}  // namespace vc::io::compression
