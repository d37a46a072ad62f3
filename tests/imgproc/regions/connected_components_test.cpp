// Connected components against OpenCV 4.6's connectedComponentsWithStats (default algorithm):
// labels identical (same numbering), stats identical, centroids to the bit; the run-based fast
// path and the two-pass reference both, at 1, 2 and 7 threads, on random images of three
// densities, odd sizes, images taller than a stripe (the stitching), sub-views and thresholded
// photographs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>

#include "../../support/cv_mat_util.hpp"
#include "../../support/hwy_targets.hpp"
#include "imgproc/regions/nonzero_bits.hpp"
#include "regions_test_util.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/connected_components.hpp"

namespace vc::test::connected_components_test {
namespace {

using imgproc::ComponentStats;
using imgproc::Connectivity;

struct CvResult {
  int n = 0;
  cv::Mat labels, stats, centroids;
};

CvResult opencv_components(ImageView<const u8> src, Connectivity c) {
  CvResult r;
  r.n =
      cv::connectedComponentsWithStats(as_mat(src), r.labels, r.stats, r.centroids, int(c), CV_32S);
  return r;
}

bool same_double(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

// Labels, stats and centroids equal OpenCV's exactly.
template <class L>
void expect_matches(const CvResult& cv, ImageView<const L> labels, Index count,
                    const std::vector<ComponentStats>& stats) {
  ASSERT_EQ(count, cv.n);
  ASSERT_EQ(Index(stats.size()), count);
  for (Index y = 0; y < labels.height(); ++y)
    for (Index x = 0; x < labels.width(); ++x)
      ASSERT_EQ(int(labels.at(x, y)), cv.labels.at<int>(int(y), int(x)))
          << "label at (" << x << ", " << y << ")";
  for (int l = 0; l < cv.n; ++l) {
    const ComponentStats& s = stats[std::size_t(l)];
    const int* row = cv.stats.ptr<int>(l);
    EXPECT_EQ(s.left, row[cv::CC_STAT_LEFT]) << "label " << l;
    EXPECT_EQ(s.top, row[cv::CC_STAT_TOP]) << "label " << l;
    EXPECT_EQ(s.width, row[cv::CC_STAT_WIDTH]) << "label " << l;
    EXPECT_EQ(s.height, row[cv::CC_STAT_HEIGHT]) << "label " << l;
    EXPECT_EQ(s.area, row[cv::CC_STAT_AREA]) << "label " << l;
    EXPECT_TRUE(same_double(s.cx, cv.centroids.at<double>(l, 0))) << "label " << l;
    EXPECT_TRUE(same_double(s.cy, cv.centroids.at<double>(l, 1))) << "label " << l;
  }
}

// Fast path at 1, 2 and 7 threads and the reference, all equal to OpenCV at 1 and 2 threads.
void check_all(ImageView<const u8> src, Connectivity c) {
  SCOPED_TRACE(testing::Message() << src.width() << "x" << src.height() << " connectivity "
                                  << int(c));
  for (int cv_threads : {1, 2}) {
    cv::setNumThreads(cv_threads);
    const CvResult cv = opencv_components(src, c);
    for (int t : {1, 2, 7}) {
      set_threads(t);
      Image<s32> labels(src.width(), src.height(), 1);
      std::vector<ComponentStats> stats;
      const Index n = imgproc::connected_components<s32>(src, labels.view(), c, &stats);
      expect_matches<s32>(cv, labels.view(), n, stats);
    }
    Image<s32> ref(src.width(), src.height(), 1);
    std::vector<ComponentStats> ref_stats;
    const Index n =
        imgproc::detail::connected_components_reference<s32>(src, ref.view(), c, &ref_stats);
    expect_matches<s32>(cv, ref.view(), n, ref_stats);
  }
  set_threads(0);
  cv::setNumThreads(-1);
}

TEST(ConnectedComponents, RandomImagesMatchOpenCV) {
  struct Case {
    Index w, h;
    double p;
  };
  // Densities below, near and above the percolation threshold; widths around 64 (the bit
  // words) and heights across the 128-row stripes, one of them odd.
  for (const Case& k : {Case{1, 1, 1.0}, Case{1, 40, 0.5}, Case{40, 1, 0.5}, Case{63, 65, 0.3},
                        Case{65, 300, 0.5}, Case{130, 257, 0.7}, Case{200, 131, 0.45}})
    for (Connectivity c : {Connectivity::Four, Connectivity::Eight})
      check_all(regions::random_binary(k.w, k.h, k.p, unsigned(k.w * 7 + k.h)).view(), c);
}

TEST(ConnectedComponents, ShapesThatJoinLate) {
  // A U open at the top that joins across a stripe boundary, a comb, diagonal chains (joined
  // by 8-connectivity only), and a pixel at (0, 1) before one at (10, 0): OpenCV's block order.
  Image<u8> img = Image<u8>::zeros(40, 300, 1);
  for (Index y = 0; y < 200; ++y) img.at(2, y) = img.at(30, y) = 255;
  for (Index x = 2; x <= 30; ++x) img.at(x, 200) = 255;
  for (Index y = 0; y < 260; ++y) img.at(10 + (y % 2), y) = 255;  // a zig-zag
  for (Index x = 0; x < 40; x += 2) img.at(x, 299) = img.at(x + 1, 298) = 255;
  img.at(0, 1) = img.at(10, 0) = 255;
  for (Connectivity c : {Connectivity::Four, Connectivity::Eight}) check_all(img.view(), c);
  // A U whose raster-first piece (the arm at (100, 0)) is not its block-first piece (the arm
  // from (0, 1)), joined below the first stripe, with a pixel at (50, 0) between them.
  Image<u8> u = Image<u8>::zeros(120, 160, 1);
  for (Index y = 0; y <= 150; ++y) u.at(100, y) = 255;
  for (Index y = 1; y <= 150; ++y) u.at(0, y) = 255;
  for (Index x = 0; x <= 100; ++x) u.at(x, 150) = 255;
  u.at(50, 0) = 255;
  for (Connectivity c : {Connectivity::Four, Connectivity::Eight}) check_all(u.view(), c);
}

TEST(ConnectedComponents, ThresholdedPhotographs) {
  for (const char* name : {"coins.png", "camera.png", "horse.png", "hubble_deep_field.jpg"}) {
    SCOPED_TRACE(name);
    const Image<u8> bin = regions::skimage_otsu(name);
    for (Connectivity c : {Connectivity::Four, Connectivity::Eight}) check_all(bin.view(), c);
  }
}

TEST(ConnectedComponents, SubViewsAndAllForeground) {
  const Image<u8> big = regions::random_binary(150, 140, 0.55, 3);
  const auto src = big.view().sub({7, 5, 131, 129});
  Image<s32> labels_big(160, 150, 1);
  const auto labels = labels_big.view().sub({3, 9, 131, 129});
  std::vector<ComponentStats> stats;
  const Index n = imgproc::connected_components<s32>(src, labels, Connectivity::Eight, &stats);
  expect_matches<s32>(opencv_components(src, Connectivity::Eight), ImageView<const s32>(labels), n,
                      stats);
  // All foreground: the background label has no pixels (OpenCV's row: -1, INT_MAX, 0, 0, 0).
  Image<u8> full(9, 7, 1);
  for (Index y = 0; y < 7; ++y)
    for (Index x = 0; x < 9; ++x) full.at(x, y) = 1;
  check_all(full.view(), Connectivity::Eight);
}

TEST(ConnectedComponents, U16LabelsAndTheirLimit) {
  const Image<u8> src = regions::random_binary(120, 90, 0.4, 11);
  Image<u16> labels(120, 90, 1);
  std::vector<ComponentStats> stats;
  const Index n =
      imgproc::connected_components<u16>(src.view(), labels.view(), Connectivity::Four, &stats);
  cv::Mat cl;
  ASSERT_EQ(n, cv::connectedComponents(as_mat(src.view()), cl, 4, CV_16U));
  for (Index y = 0; y < 90; ++y)
    for (Index x = 0; x < 120; ++x) ASSERT_EQ(labels.at(x, y), cl.at<u16>(int(y), int(x)));
  // A 4-connected checkerboard of 400 × 400 has 80 000 components: too many for u16.
  Image<u8> board(400, 400, 1);
  for (Index y = 0; y < 400; ++y)
    for (Index x = 0; x < 400; ++x) board.at(x, y) = (x + y) % 2 ? 255 : 0;
  Image<u16> l16 = Image<u16>::zeros(400, 400, 1);
  try {
    (void)imgproc::connected_components<u16>(board.view(), l16.view(), Connectivity::Four);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::LimitExceeded);
    EXPECT_NE(std::string(e.what()).find("connected_components"), std::string::npos);
  }
  EXPECT_EQ(l16.at(1, 0), 0) << "labels written before the error";
  EXPECT_THROW((void)imgproc::detail::connected_components_reference<u16>(board.view(), l16.view(),
                                                                          Connectivity::Four),
               Error);
  // 8-connected, the same board is one component.
  EXPECT_EQ(imgproc::connected_components(board.view(), Connectivity::Eight).count, 2);
}

TEST(ConnectedComponents, BadArguments) {
  Image<u8> rgb(8, 8, 3), grey(8, 8, 1);
  Image<s32> labels(8, 8, 1), small(4, 8, 1);
  EXPECT_THROW((void)imgproc::connected_components(ImageView<const u8>{}), Error);
  EXPECT_THROW((void)imgproc::connected_components(rgb.view()), Error);
  EXPECT_THROW((void)imgproc::connected_components<s32>(grey.view(), small.view()), Error);
  EXPECT_THROW(
      (void)imgproc::connected_components<s32>(grey.view(), labels.view(), Connectivity(6)), Error);
}

TEST(ConnectedComponents, NonzeroBitsEqualTheReferenceOnEveryTarget) {
  std::mt19937 rng(2);
  std::vector<u8> row(333);
  for (u8& v : row) v = rng() % 3 == 0 ? u8(rng() % 256) : 0;
  for_each_target([&] {
    for (Index n : {Index(0), Index(1), Index(63), Index(64), Index(65), Index(200), Index(333)}) {
      std::vector<std::uint64_t> a(6, ~0ull), b(6, ~0ull);
      imgproc::detail::nonzero_bits(row.data(), n, a.data());
      imgproc::detail::nonzero_bits_reference(row.data(), n, b.data());
      EXPECT_EQ(a, b) << "n = " << n;
    }
  });
}

}  // namespace
}  // namespace vc::test::connected_components_test
