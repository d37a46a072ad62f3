// find_contours against cv::findContours (OpenCV 4.6): the same contours, point for point, in
// the same order, with the same hierarchy, for every mode and both approximations.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <string>

#include "../../support/cv_mat_util.hpp"
#include "regions_test_util.hpp"
#include "vc/imgproc/find_contours.hpp"

namespace vc::test::find_contours_test {
namespace {

using namespace imgproc;

constexpr ContourMode kModes[] = {ContourMode::External, ContourMode::List, ContourMode::CComp,
                                  ContourMode::Tree};
constexpr ContourApprox kApprox[] = {ContourApprox::None, ContourApprox::Simple};

int cv_mode(ContourMode m) {
  switch (m) {
    case ContourMode::External:
      return cv::RETR_EXTERNAL;
    case ContourMode::List:
      return cv::RETR_LIST;
    case ContourMode::CComp:
      return cv::RETR_CCOMP;
    case ContourMode::Tree:
      return cv::RETR_TREE;
  }
  return -1;
}

// Ours equal OpenCV's for one mode and approximation; returns the number of contours.
std::size_t expect_as_opencv(const Image<u8>& mask, ContourMode mode, ContourApprox approx,
                             raster::Point offset, const std::string& what) {
  std::vector<std::vector<cv::Point>> want;
  std::vector<cv::Vec4i> want_h;
  cv::findContours(as_mat(mask), want, want_h, cv_mode(mode),
                   approx == ContourApprox::None ? cv::CHAIN_APPROX_NONE : cv::CHAIN_APPROX_SIMPLE,
                   cv::Point(int(offset.x), int(offset.y)));
  const Contours got = find_contours(mask.view(), mode, approx, offset);
  const std::string ctx =
      what + " mode " + std::to_string(int(mode)) + " approx " + std::to_string(int(approx));
  EXPECT_EQ(got.contours.size(), want.size()) << ctx;
  EXPECT_EQ(got.hierarchy.size(), want.size()) << ctx;
  if (got.contours.size() != want.size() || got.hierarchy.size() != want.size()) return 0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    const auto& g = got.contours[i];
    bool same = g.size() == want[i].size();
    for (std::size_t k = 0; same && k < g.size(); ++k)
      same = g[k].x == want[i][k].x && g[k].y == want[i][k].y;
    EXPECT_TRUE(same) << ctx << " contour " << i << " (" << g.size() << " against "
                      << want[i].size() << " points)";
    for (int j = 0; j < 4; ++j)
      EXPECT_EQ(got.hierarchy[i][std::size_t(j)], want_h[i][j]) << ctx << " hierarchy " << i;
    if (!same) return 0;
  }
  return want.size();
}

void expect_all_modes(const Image<u8>& mask, const std::string& what, raster::Point offset = {}) {
  for (ContourMode m : kModes)
    for (ContourApprox a : kApprox) expect_as_opencv(mask, m, a, offset, what);
}

Image<u8> from_rows(const std::vector<std::string>& rows) {
  Image<u8> img = Image<u8>::zeros(Index(rows[0].size()), Index(rows.size()), 1);
  for (std::size_t y = 0; y < rows.size(); ++y)
    for (std::size_t x = 0; x < rows[y].size(); ++x)
      img.at(Index(x), Index(y)) = rows[y][x] == '#' ? 255 : 0;
  return img;
}

// Squares nested `levels` deep, alternately foreground and background, wall `wall` wide,
// the outermost one on the image's edge.
Image<u8> nested_squares(Index size, Index wall, int levels) {
  Image<u8> img = Image<u8>::zeros(size, size, 1);
  for (int l = 0; l < levels; ++l) {
    const Index m = l * wall;
    if (2 * m >= size) break;
    for (Index y = m; y < size - m; ++y)
      for (Index x = m; x < size - m; ++x) img.at(x, y) = l % 2 == 0 ? 255 : 0;
  }
  return img;
}

TEST(FindContours, RandomImagesOfManySizes) {
  unsigned seed = 1;
  for (auto [w, h] : {std::pair<Index, Index>{1, 1},
                      {2, 3},
                      {5, 1},
                      {1, 6},
                      {7, 5},
                      {31, 17},
                      {64, 64},
                      {129, 67},
                      {200, 131}})
    for (double p : {0.2, 0.5, 0.8})
      expect_all_modes(regions::random_binary(w, h, p, seed++),
                       std::to_string(w) + "x" + std::to_string(h) + " p " + std::to_string(p));
}

// Noise has thousands of borders: their 7-bit numbers repeat many times, and a parent is found
// among several borders of the same number.
TEST(FindContours, ManyBordersWithRepeatedNumbers) {
  const Image<u8> img = regions::random_binary(301, 257, 0.55, 77);
  EXPECT_GT(expect_as_opencv(img, ContourMode::Tree, ContourApprox::Simple, {}, "tree"), 1000u);
  expect_as_opencv(img, ContourMode::CComp, ContourApprox::None, {}, "ccomp");
}

// Border numbers are 7-bit: the ring's hole (number 3) and the L-shaped blob found 124 borders
// later (number 3 again, its box around the ring's wall) both name the wall pixel that the scan
// passes before the pixel inside the ring. Its parent is the hole, found by following both.
TEST(FindContours, ParentAmongBordersOfTheSameNumber) {
  Image<u8> img = Image<u8>::zeros(300, 40, 1);
  for (Index y = 2; y <= 30; ++y)
    for (Index x = 260; x <= 280; ++x)
      img.at(x, y) = y == 2 || y == 30 || x == 260 || x == 280 ? 255 : 0;
  for (Index k = 0; k < 124; ++k) img.at(2 * k, 5) = 255;
  for (Index y = 6; y <= 35; ++y) img.at(250, y) = 255;
  for (Index x = 250; x <= 285; ++x) img.at(x, 35) = 255;
  img.at(262, 20) = 255;
  EXPECT_EQ(expect_as_opencv(img, ContourMode::Tree, ContourApprox::None, {}, "tree"), 128u);
  const Contours c = find_contours(img.view(), ContourMode::Tree);
  ASSERT_FALSE(c.contours.empty());
  std::size_t inner = 0;
  for (std::size_t i = 0; i < c.contours.size(); ++i)
    if (c.contours[i][0] == raster::Point{262, 20}) inner = i;
  ASSERT_GE(c.hierarchy[inner][3], 0);
  EXPECT_TRUE(c.is_hole[std::size_t(c.hierarchy[inner][3])]);
}

// In OpenCV's 7-bit numbering the ring's outer border and its hole both have number 3 (124
// borders apart) and both pass its one-pixel right wall, which the outer border marked −3 (its
// east is 0). The pixel right of the wall is an outer border whose LNBD is the wall pixel
// (5, 1): it is named by the outer border that marked it, not by the newer hole that passed it,
// so the pixel is the ring's sibling.
TEST(FindContours, LnbdNamesTheBorderThatMarkedIt) {
  Image<u8> img = Image<u8>::zeros(260, 5, 1);
  img.at(0, 0) = 255;
  for (Index y = 0; y < 4; ++y)
    for (Index x = 2; x < 6; ++x) img.at(x, y) = y == 0 || y == 3 || x == 2 || x == 5 ? 255 : 0;
  for (Index k = 0; k < 124; ++k) img.at(10 + 2 * k, 0) = 255;
  img.at(7, 1) = 255;
  expect_all_modes(img, "ring wall");
  const Contours c = find_contours(img.view(), ContourMode::Tree);
  for (std::size_t i = 0; i < c.contours.size(); ++i) {
    if (c.contours[i][0] == raster::Point{7, 1}) {
      EXPECT_EQ(c.hierarchy[i][3], -1);
    }
  }
}

TEST(FindContours, NestedHolesAndTheImageEdge) {
  for (Index wall : {1, 2, 3})
    for (Index size : {17, 24, 41})
      expect_all_modes(nested_squares(size, wall, 12),
                       "nested " + std::to_string(size) + " wall " + std::to_string(wall));
  // The outermost square inset by one: it no longer touches the edge.
  const Image<u8> sq = nested_squares(23, 2, 9);
  Image<u8> inset = Image<u8>::zeros(25, 25, 1);
  for (Index y = 0; y < 23; ++y)
    for (Index x = 0; x < 23; ++x) inset.at(x + 1, y + 1) = sq.at(x, y);
  expect_all_modes(inset, "inset nested");
  Image<u8> full(9, 4, 1);
  for (Index y = 0; y < 4; ++y)
    for (Index x = 0; x < 9; ++x) full.at(x, y) = u8(1 + x * 30);
  expect_all_modes(full, "all foreground");
  expect_all_modes(Image<u8>::zeros(6, 5, 1), "all background");
}

TEST(FindContours, PixelsLinesAndOffsets) {
  expect_all_modes(from_rows({"#...#", ".....", "..#..", ".....", "#...#"}), "single pixels");
  expect_all_modes(from_rows({"#######", ".......", "...#...", "...#...", "...#..."}), "lines");
  expect_all_modes(from_rows({"#.....", ".#....", "..#...", "...#.#", "....#.", "...#.#"}),
                   "diagonals");
  expect_all_modes(from_rows({".#####.", ".#...#.", ".#.#.#.", ".#...#.", ".#####."}),
                   "one-pixel ring around a pixel");
  expect_all_modes(from_rows({"..#..", ".#.#.", "#.#.#", ".#.#.", "..#.."}), "diamond rings");
  expect_all_modes(from_rows({"####", "#..#", "####", "#..#", "####"}), "two holes");
  expect_all_modes(regions::random_binary(23, 19, 0.5, 5), "offset", {-7, 13});
  expect_all_modes(regions::random_binary(23, 19, 0.5, 5), "offset", {100000, -3});
}

TEST(FindContours, ThresholdedPhotographs) {
  for (const char* name : {"coins.png", "horse.png"}) {
    const Image<u8> mask = regions::skimage_otsu(name);
    expect_as_opencv(mask, ContourMode::Tree, ContourApprox::Simple, {}, name);
    expect_as_opencv(mask, ContourMode::External, ContourApprox::None, {}, name);
  }
}

TEST(FindContours, HolesAreFlagged) {
  const Contours c = find_contours(from_rows({"####", "#..#", "####"}).view(), ContourMode::Tree);
  ASSERT_EQ(c.contours.size(), 2u);
  EXPECT_FALSE(c.is_hole[0]);
  EXPECT_TRUE(c.is_hole[1]);
  EXPECT_EQ(c.hierarchy[1], (ContourLinks{-1, -1, -1, 0}));
}

TEST(FindContours, BadInput) {
  EXPECT_THROW((void)find_contours(Image<u8>(3, 3, 3).view(), ContourMode::List), Error);
  EXPECT_THROW((void)find_contours(Image<u8>().view(), ContourMode::List), Error);
}

}  // namespace
}  // namespace vc::test::find_contours_test
