// Histograms against cv::calcHist and their definitions; equalisation against
// cv::equalizeHist; CLAHE against cv::createCLAHE.
#include "vc/imgproc/histogram.hpp"

#include <opencv2/imgproc.hpp>
#include <random>
#include <tuple>

#include "imgproc1_util.hpp"
#include "vc/core/error.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"
#include "vc/imgproc/clahe.hpp"
#include "vc/imgproc/equalize.hpp"

using namespace vc;
using namespace vc::imgproc;
using vc::test1::as_mat;
using vc::test1::random_image;
using vc::test1::smooth_image;

namespace {
std::vector<float> cv_hist(const cv::Mat& m, int channel, int bins, float lo, float hi) {
  cv::Mat h;
  const int channels[] = {channel};
  const int sizes[] = {bins};
  const float range[] = {lo, hi};
  const float* ranges[] = {range};
  cv::calcHist(&m, 1, channels, cv::Mat(), h, 1, sizes, ranges, true, false);
  return std::vector<float>(h.begin<float>(), h.end<float>());
}
}  // namespace

TEST(Histogram, EqualsCalcHistForBinsAndRanges) {
  auto a = random_image<u8>(311, 97, 3, 21);
  struct Case {
    int bins;
    double lo, hi;
  } cases[] = {{256, 0, 256}, {16, 0, 256}, {7, 10, 200}, {100, 0, 256}, {3, 50.5, 77.25}};
  for (auto c : cases) {
    auto h = histogram<u8>(a.cview(), c.bins, c.lo, c.hi);
    for (int ch = 0; ch < 3; ++ch) {
      auto ref = cv_hist(as_mat(a), ch, c.bins, float(c.lo), float(c.hi));
      for (int i = 0; i < c.bins; ++i)
        ASSERT_EQ(double(h.counts[std::size_t(ch)][std::size_t(i)]), ref[std::size_t(i)])
            << "bins " << c.bins << " bin " << i;
    }
  }
}

TEST(Histogram, FloatAndU16EqualCalcHist) {
  auto f = random_image<f32>(200, 50, 1, 22);
  auto h = histogram<f32>(f.cview(), 32, 0.0, 1.0);
  auto ref = cv_hist(as_mat(f), 0, 32, 0.f, 1.f);
  for (int i = 0; i < 32; ++i) EXPECT_EQ(double(h.counts[0][std::size_t(i)]), ref[std::size_t(i)]);
  auto u = random_image<u16>(200, 50, 1, 23);
  auto hu = histogram<u16>(u.cview(), 64, 0, 65536);
  auto refu = cv_hist(as_mat(u), 0, 64, 0.f, 65536.f);
  for (int i = 0; i < 64; ++i)
    EXPECT_EQ(double(hu.counts[0][std::size_t(i)]), refu[std::size_t(i)]);
}

TEST(Histogram, ParallelEqualsReferenceAndCumulativeEndsAtPixelCount) {
  auto a = random_image<u8>(1500, 400, 1, 24);
  set_threads(2);
  auto h = histogram<u8>(a.cview(), 50);
  set_threads(0);
  auto r = histogram_reference<u8>(a.cview(), 50);
  EXPECT_EQ(h.counts, r.counts);
  auto c = cumulative(h);
  EXPECT_EQ(c.counts[0].back(), 1500u * 400u);
  for (std::size_t i = 1; i < 50; ++i)
    EXPECT_EQ(c.counts[0][i], c.counts[0][i - 1] + h.counts[0][i]);
}

TEST(Histogram, GreyPairCountsEqualReferenceOnLargeImages) {
  // One-channel u8 images of 2^18 pixels or more per chunk (each view here has more) are counted by
  // pairs of neighbouring pixels (a 65536-entry joint table, histogram.cpp) with repeated 8-byte
  // words only counted; held to the one-pixel-at-a-time reference on noise, smooth, flat,
  // two-valued and period-8 pictures, rows shorter and longer than a word, sub-views with odd
  // offsets, several binnings, at 1 and 2 threads.
  std::vector<Image<u8>> pictures;
  pictures.push_back(random_image<u8>(521, 530, 1, 31));
  pictures.push_back(smooth_image(611, 450, 1, 32, 3.0));
  Image<u8> flat(403, 700, 1), two(403, 700, 1), period(403, 700, 1), runs(403, 700, 1);
  std::mt19937 rng(33);
  for (Index y = 0; y < 700; ++y)
    for (Index x = 0; x < 403; ++x) {
      flat.at(x, y) = 77;
      two.at(x, y) = u8(100 + (rng() & 1));
      period.at(x, y) = u8((x % 8) * 31);
      // Long runs of one value broken at random places: repeats start and end mid-row.
      runs.at(x, y) = u8((x + 3 * y) / 50 * 40 + (rng() % 97 == 0 ? 1 : 0));
    }
  pictures.push_back(std::move(flat));
  pictures.push_back(std::move(two));
  pictures.push_back(std::move(period));
  pictures.push_back(std::move(runs));
  for (Index w : {1, 7, 8, 9, 15, 16, 17})
    pictures.push_back(random_image<u8>(w, 400000 / w, 1, 34));
  vc::test1::for_each_thread_count([&] {
    for (const auto& img : pictures) {
      const Index w = img.width(), h = img.height();
      std::vector<ImageView<const u8>> views = {img.cview()};
      if (w > 2) views.push_back(img.cview().sub({1, 3, w - 2, h - 4}));
      for (auto v : views)
        for (auto [bins, lo, hi] : {std::tuple{256, 0.0, 0.0}, {50, 0.0, 0.0}, {7, 10.0, 200.5}}) {
          const auto a = histogram<u8>(v, bins, lo, hi);
          const auto b = histogram_reference<u8>(v, bins, lo, hi);
          EXPECT_EQ(a.counts, b.counts) << v.width() << "x" << v.height() << " bins " << bins;
        }
    }
  });
}

TEST(Histogram, BadArgumentsThrow) {
  auto a = random_image<u8>(8, 8, 1, 1);
  EXPECT_THROW(histogram<u8>(a.cview(), 0), Error);
  EXPECT_THROW(histogram<u8>(a.cview(), 10, 5, 5), Error);
  EXPECT_THROW(histogram<u8>(a.cview(), 10, 0, std::nan("")), Error);
  EXPECT_THROW(histogram<u8>(ImageView<const u8>(), 10), Error);
}

TEST(Histogram, PlotHasBarsWhereCountsAre) {
  Image<u8> a(100, 10, 1);
  for (Index y = 0; y < 10; ++y)
    for (Index x = 0; x < 100; ++x) a.at(x, y) = x < 50 ? 10 : 240;
  auto h = histogram<u8>(a.cview(), 256);
  HistogramPlotOptions o;
  o.cumulative = false;
  auto p = plot_histogram(h, o);
  EXPECT_EQ(p.channels(), 3);
  EXPECT_EQ(p.width(), 512);
  // A grey picture's bars are (90, 90, 90): in the middle rows of the picture (clear of the
  // labels above and below) they stand only near values 10 and 240, about 4 % and 94 % of the
  // way across the plot, and both reach the same height.
  std::vector<Index> columns;
  for (Index x = 0; x < p.width(); ++x)
    for (Index y = p.height() / 4; y < p.height() * 3 / 4; ++y)
      if (p.at(x, y, 0) == 90 && p.at(x, y, 1) == 90 && p.at(x, y, 2) == 90) {
        columns.push_back(x);
        break;
      }
  ASSERT_GE(columns.size(), 2u);
  EXPECT_LT(columns.front(), p.width() / 5);
  EXPECT_GT(columns.back(), p.width() * 4 / 5);
  for (Index x : columns) EXPECT_TRUE(x < p.width() / 5 || x > p.width() * 4 / 5) << x;
  auto height_at = [&](Index x) {
    Index n = 0;
    for (Index y = 0; y < p.height(); ++y) n += p.at(x, y, 0) == 90;
    return n;
  };
  EXPECT_EQ(height_at(columns.front()), height_at(columns.back()));
}

TEST(Equalize, EqualsOpenCvEqualizeHist) {
  for (unsigned seed : {1u, 2u, 3u}) {
    auto a = smooth_image(333, 211, 1, seed, 3.0);
    auto ours = equalize_hist<u8>(a.cview());
    cv::Mat theirs;
    cv::equalizeHist(as_mat(a), theirs);
    EXPECT_EQ(cv::norm(as_mat(ours), theirs, cv::NORM_INF), 0) << "seed " << seed;
  }
  // A constant image stays as it is (equalizeHist fills it with its value).
  Image<u8> c = Image<u8>::zeros(10, 10, 1);
  for (Index y = 0; y < 10; ++y) std::fill_n(c.row(y), 10, u8(77));
  EXPECT_EQ(equalize_hist<u8>(c.cview()).at(5, 5), 77);
}

TEST(Clahe, EqualsOpenCvClahe) {
  struct Case {
    Index w, h;
    double clip;
    int tiles;
  } cases[] = {{256, 256, 40, 8},
               {300, 200, 2.0, 8},
               {257, 131, 4.0, 5},
               {320, 240, 1.0, 4},
               {128, 100, 3.0, 8}};
  for (auto c : cases) {
    auto a = smooth_image(c.w, c.h, 1, unsigned(c.w), 6.0);
    ClaheOptions o;
    o.clip_limit = c.clip;
    o.tiles_x = o.tiles_y = c.tiles;
    auto ours = clahe(a.cview(), o);
    auto cl = cv::createCLAHE(c.clip, cv::Size(c.tiles, c.tiles));
    cv::Mat theirs;
    cl->apply(as_mat(a), theirs);
    auto d = vc::test1::diff(as_mat(ours), theirs);
    EXPECT_EQ(d.max, 0) << c.w << "x" << c.h << " clip " << c.clip << " differing " << d.count;
  }
}

TEST(Clahe, BadArgumentsThrow) {
  auto a = random_image<u8>(16, 16, 1, 1);
  EXPECT_THROW(clahe(a.cview(), {0.0, 8, 8}), Error);
  EXPECT_THROW(clahe(a.cview(), {2.0, 0, 8}), Error);
  EXPECT_THROW(clahe(a.cview(), {2.0, 32, 8}), Error);
}
