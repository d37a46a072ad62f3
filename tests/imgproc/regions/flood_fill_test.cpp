// flood_fill against cv::floodFill: the painted image, the mask, the area and the rectangle,
// for u8 (1 and 3 channels), s32 and f32 (1 and 3), 4- and 8-connectivity, floating and fixed
// ranges with asymmetric and fractional bounds, barriers in a mask, mask-only fills, and a
// thresholded photograph; then the errors.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "../../support/cv_mat_util.hpp"
#include "regions_test_util.hpp"
#include "vc/imgproc/flood_fill.hpp"

namespace vc::test::flood_fill_test {
namespace {

using namespace imgproc;

// Values in a narrow band (0..5 steps of `step`) so that regions are neither single pixels nor
// the whole image.
template <class T>
Image<T> steps_image(Index w, Index h, int ch, unsigned seed, double step) {
  std::mt19937 rng(seed);
  Image<T> img(w, h, ch);
  for (Index y = 0; y < h; ++y)
    for (Index i = 0; i < w * ch; ++i)
      img.row(y)[i] = T(double(std::uniform_int_distribution<int>(0, 5)(rng)) * step);
  return img;
}

template <class T>
void check_case(const Image<T>& src, raster::Point seed, Connectivity conn, bool fixed, double lo,
                double up, bool with_mask, bool mask_only, const std::string& what) {
  const int ch = src.channels();
  Image<T> ours = src.clone();
  cv::Mat theirs = as_mat(src).clone();
  // OpenCV's mask has a one-pixel frame; ours is its inside.
  cv::Mat cmask = cv::Mat::zeros(int(src.height()) + 2, int(src.width()) + 2, CV_8U);
  if (with_mask) {
    std::mt19937 rng(7);
    for (int y = 1; y <= int(src.height()); ++y)
      for (int x = 1; x <= int(src.width()); ++x)
        if (rng() % 9 == 0) cmask.at<u8>(y, x) = 255;
    cmask.at<u8>(int(seed.y) + 1, int(seed.x) + 1) = 0;
  }
  Image<u8> mask(src.width(), src.height(), 1);
  for (Index y = 0; y < src.height(); ++y)
    for (Index x = 0; x < src.width(); ++x) mask.at(x, y) = cmask.at<u8>(int(y) + 1, int(x) + 1);
  const double nv[3] = {250, 3, 77};
  FloodFillOptions o;
  o.connectivity = conn;
  o.fixed_range = fixed;
  o.lo = std::span(&lo, 1);
  o.up = std::span(&up, 1);
  o.mask_value = 200;
  o.mask_only = mask_only;
  const FloodFillResult r = flood_fill<T>(ours.view(), seed, std::span(nv, std::size_t(ch)), o,
                                          with_mask || mask_only ? mask.view() : ImageView<u8>{});
  const int flags = int(conn) | (200 << 8) | (fixed ? cv::FLOODFILL_FIXED_RANGE : 0) |
                    (mask_only ? cv::FLOODFILL_MASK_ONLY : 0);
  cv::Rect rect;
  const cv::Scalar cnv(nv[0], nv[1], nv[2]);
  const int area = with_mask || mask_only
                       ? cv::floodFill(theirs, cmask, {int(seed.x), int(seed.y)}, cnv, &rect,
                                       cv::Scalar::all(lo), cv::Scalar::all(up), flags)
                       : cv::floodFill(theirs, {int(seed.x), int(seed.y)}, cnv, &rect,
                                       cv::Scalar::all(lo), cv::Scalar::all(up), flags);
  ASSERT_EQ(r.area, area) << what;
  EXPECT_EQ(r.rect, (Rect{rect.x, rect.y, rect.width, rect.height})) << what;
  for (Index y = 0; y < src.height(); ++y) {
    ASSERT_EQ(
        std::memcmp(ours.row(y), theirs.ptr(int(y)), std::size_t(ours.row_elements()) * sizeof(T)),
        0)
        << what << ", image row " << y;
    if (with_mask || mask_only) {
      for (Index x = 0; x < src.width(); ++x)
        ASSERT_EQ(mask.at(x, y), cmask.at<u8>(int(y) + 1, int(x) + 1)) << what << " mask";
    }
  }
}

template <class T>
void cases(int ch, double step) {
  const Image<T> src = steps_image<T>(53, 41, ch, unsigned(ch * 13 + sizeof(T)), step);
  for (Connectivity conn : {Connectivity::Four, Connectivity::Eight})
    for (bool fixed : {false, true})
      for (auto [lo, up] :
           {std::pair{0.0, 0.0}, std::pair{step, 0.0}, std::pair{1.5 * step, 2.7 * step}})
        for (raster::Point seed :
             {raster::Point{0, 0}, raster::Point{26, 20}, raster::Point{52, 40}}) {
          const std::string what = std::to_string(ch) + " channels conn " +
                                   std::to_string(int(conn)) + (fixed ? " fixed" : " floating") +
                                   " lo " + std::to_string(lo) + " up " + std::to_string(up) +
                                   " seed " + std::to_string(seed.x);
          check_case<T>(src, seed, conn, fixed, lo, up, false, false, what);
          check_case<T>(src, seed, conn, fixed, lo, up, true, false, what + " mask");
        }
  check_case<T>(src, {5, 5}, Connectivity::Eight, false, step, step, true, true, "mask only");
}

TEST(FloodFill, MatchesOpenCV) {
  cases<u8>(1, 1);
  cases<u8>(3, 1);
  cases<s32>(1, 1000);
  cases<f32>(1, 0.1);
  cases<f32>(3, 0.1);
  // A photograph: the sky of camera.png from its top-left corner, floating range 3.
  const Image<u8> cam = regions::skimage_grey("camera.png");
  check_case<u8>(cam, {0, 0}, Connectivity::Eight, false, 3, 3, false, false, "camera floating");
  check_case<u8>(cam, {0, 0}, Connectivity::Four, true, 20, 20, false, false, "camera fixed");
}

TEST(FloodFill, BadArguments) {
  Image<u8> img = Image<u8>::zeros(6, 4, 1);
  const double v = 9, neg = -1;
  EXPECT_THROW((void)flood_fill<u8>(img.view(), {6, 0}, std::span(&v, 1)), Error);
  EXPECT_THROW((void)flood_fill<u8>(img.view(), {-1, 2}, std::span(&v, 1)), Error);
  FloodFillOptions o;
  o.lo = std::span(&neg, 1);
  EXPECT_THROW((void)flood_fill<u8>(img.view(), {0, 0}, std::span(&v, 1), o), Error);
  Image<u8> small(3, 3, 1);
  EXPECT_THROW((void)flood_fill<u8>(img.view(), {0, 0}, std::span(&v, 1), {}, small.view()), Error);
  const double two[2] = {1, 2};
  EXPECT_THROW((void)flood_fill<u8>(img.view(), {0, 0}, std::span(two, 2)), Error);
  EXPECT_THROW((void)flood_fill<u8>(ImageView<u8>{}, {0, 0}, std::span(&v, 1)), Error);
  // A seed on a barrier fills nothing; the whole image otherwise.
  Image<u8> m = Image<u8>::zeros(6, 4, 1);
  m.at(0, 0) = 1;
  EXPECT_EQ(flood_fill<u8>(img.view(), {0, 0}, std::span(&v, 1), {}, m.view()).area, 0);
  EXPECT_EQ(flood_fill<u8>(img.view(), {3, 3}, std::span(&v, 1)).area, 24);
}

}  // namespace
}  // namespace vc::test::flood_fill_test
