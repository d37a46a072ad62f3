#pragma once
// Helpers for the codec tests: deterministic test pictures, exact comparison, and conversion
// to and from OpenCV's BGR(A) cv::Mat (channel order is swapped, never copied as is).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "vc/core/any_image.hpp"
#include "vc/io/image_io.hpp"

namespace vc::io::test {

// PSNR in dB of two u8 images of the same shape (infinity when equal).
inline double psnr(ImageView<const u8> a, ImageView<const u8> b) {
  double se = 0;
  for (Index y = 0; y < a.height(); ++y)
    for (Index i = 0; i < a.row_elements(); ++i) {
      const double d = double(a.row(y)[i]) - double(b.row(y)[i]);
      se += d * d;
    }
  const double mse = se / double(a.height() * a.row_elements());
  return mse == 0 ? INFINITY : 10 * std::log10(255.0 * 255.0 / mse);
}

// A picture with gradients and a pseudo-random texture (fixed seed, so every run is equal).
template <PixelType T>
Image<T> make_pattern(Index w, Index h, int channels, std::uint32_t seed = 1) {
  Image<T> img(w, h, channels);
  std::uint32_t s = seed * 2654435761u + 12345u;
  const double maxv = full_scale<T>();
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        s = s * 1664525u + 1013904223u;
        const double smooth = double((x * (c + 1) + y * (3 - c)) % (w + h)) / double(w + h);
        const double noise = double(s >> 8) / double(1u << 24);
        img.at(x, y, c) =
            T(std::uint32_t((0.75 * smooth + 0.25 * noise) * maxv) & std::uint32_t(maxv));
      }
  return img;
}

// Floats with fractions, negatives and values above 1 (an HDR radiance, say), exact in half
// precision when `half_exact` (multiples of 1/256 below 8).
inline Image<f32> make_float_pattern(Index w, Index h, int channels, bool half_exact = false) {
  Image<f32> img(w, h, channels);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        const double v = std::sin(0.37 * double(x) + 0.11 * double(y * (c + 1))) * 3.0 +
                         0.5 * double(c) + 0.001 * double(x * y);
        img.at(x, y, c) = half_exact ? float(std::round(v * 256.0) / 256.0) : float(v);
      }
  return img;
}

// Writes bytes to a file of the test's temporary folder and returns its path.
inline std::string put_file(const std::filesystem::path& dir, const std::string& name,
                            std::span<const std::byte> bytes) {
  const auto path = (dir / name).string();
  write_file_atomic(path, bytes);
  return path;
}

// The image of `image`'s type T held by an AnyImage, failing the test when it holds another.
template <PixelType T>
const Image<T>& as(const AnyImage& image) {
  EXPECT_TRUE(image.holds<T>()) << "depth " << to_string(image.depth());
  static const Image<T> empty;
  return image.holds<T>() ? image.get<T>() : empty;
}

// Number of elements that differ (sizes and channels must agree, else a failure).
template <PixelType T>
std::int64_t count_differences(ImageView<const T> a, ImageView<const T> b) {
  EXPECT_EQ(a.width(), b.width());
  EXPECT_EQ(a.height(), b.height());
  EXPECT_EQ(a.channels(), b.channels());
  if (a.size() != b.size() || a.channels() != b.channels()) return -1;
  std::int64_t n = 0;
  for (Index y = 0; y < a.height(); ++y)
    for (Index i = 0; i < a.row_elements(); ++i) n += a.row(y)[i] != b.row(y)[i];
  return n;
}

// cv::Mat (BGR/BGRA order for 3/4 channels) from a vc image (RGB/RGBA order).
template <PixelType T>
cv::Mat to_mat(ImageView<const T> img) {
  using U = std::remove_const_t<T>;
  const int depth = std::is_same_v<U, u8>    ? CV_8U
                    : std::is_same_v<U, u16> ? CV_16U
                    : std::is_same_v<U, s16> ? CV_16S
                                             : CV_32F;
  cv::Mat m(int(img.height()), int(img.width()), CV_MAKETYPE(depth, img.channels()));
  for (Index y = 0; y < img.height(); ++y) {
    auto* dst = m.ptr<std::remove_const_t<T>>(int(y));
    for (Index x = 0; x < img.width(); ++x)
      for (int c = 0; c < img.channels(); ++c) {
        const int sc = (img.channels() >= 3 && c < 3) ? 2 - c : c;
        dst[x * img.channels() + c] = img.at(x, y, sc);
      }
  }
  return m;
}

// A vc image (RGB order) from a cv::Mat (BGR order).
template <PixelType T>
Image<T> from_mat(const cv::Mat& m) {
  const int ch = m.channels();
  Image<T> img(m.cols, m.rows, ch);
  for (int y = 0; y < m.rows; ++y) {
    const auto* src = m.ptr<T>(y);
    for (int x = 0; x < m.cols; ++x)
      for (int c = 0; c < ch; ++c) {
        const int sc = (ch >= 3 && c < 3) ? 2 - c : c;
        img.at(x, y, c) = src[x * ch + sc];
      }
  }
  return img;
}

inline std::vector<std::byte> to_bytes(const std::vector<unsigned char>& v) {
  std::vector<std::byte> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = std::byte(v[i]);
  return out;
}
inline std::vector<unsigned char> to_uchars(const std::vector<std::byte>& v) {
  std::vector<unsigned char> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<unsigned char>(v[i]);
  return out;
}

// A fresh empty folder for one test, under the build tree.
inline std::filesystem::path temp_dir(const std::string& name) {
  auto dir = std::filesystem::path(VC_BINARY_DIR) / "io_test_tmp" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace vc::io::test
