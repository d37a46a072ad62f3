// Xiaolin Wu's anti-aliased line against its definition: per column, two vertically adjacent
// pixels whose weights sum to the covered length and whose weighted mean row is the exact line.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "vc/core/error.hpp"
#include "vc/raster/line.hpp"

using namespace vc;
using namespace vc::raster;

namespace {

// The samples grouped by long-axis coordinate: long -> [(short, coverage)].
std::map<Index, std::vector<std::pair<Index, double>>> columns(const std::vector<AaSample>& s,
                                                               bool steep) {
  std::map<Index, std::vector<std::pair<Index, double>>> m;
  for (const AaSample& a : s) {
    auto& col = steep ? m[a.y] : m[a.x];
    col.push_back({steep ? a.x : a.y, a.coverage});
  }
  return m;
}

}  // namespace

TEST(WuLine, HorizontalLineOnPixelCentres) {
  const auto s = wu_line({2, 5}, {10, 5});
  const auto cols = columns(s, false);
  ASSERT_EQ(cols.size(), 9u);
  for (const auto& [x, px] : cols) {
    ASSERT_EQ(px.size(), 1u);  // exactly on row 5: the second pixel has weight 0
    EXPECT_EQ(px[0].first, 5);
    // End pixels: the segment covers half of them (from the centre outwards).
    EXPECT_DOUBLE_EQ(px[0].second, (x == 2 || x == 10) ? 0.5 : 1.0);
  }
}

TEST(WuLine, ColumnsSplitTheLineBetweenTwoRowsAtTheRightPlace) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-50, 50);
  for (int i = 0; i < 2000; ++i) {
    const PointF a{d(rng), d(rng)}, b{d(rng), d(rng)};
    const bool steep = std::abs(b.y - a.y) > std::abs(b.x - a.x);
    // In the long-axis frame: u along, v across.
    const double ua = steep ? a.y : a.x, va = steep ? a.x : a.y;
    const double ub = steep ? b.y : b.x, vb = steep ? b.x : b.y;
    const double slope = (vb - va) / (ub - ua);
    const auto cols = columns(wu_line(a, b), steep);
    const Index u_first = Index(std::floor(std::min(ua, ub) + 0.5));
    const Index u_last = Index(std::floor(std::max(ua, ub) + 0.5));
    ASSERT_EQ(cols.begin()->first, u_first);
    ASSERT_EQ(cols.rbegin()->first, u_last);
    double total = 0;
    for (const auto& [u, px] : cols) {
      ASSERT_LE(px.size(), 2u);
      double w = 0, wv = 0;
      for (const auto& [v, c] : px) w += c, wv += c * double(v);
      if (px.size() == 2) {
        ASSERT_EQ(std::abs(px[0].first - px[1].first), 1);
      }
      total += w;
      if (u != u_first && u != u_last) {
        EXPECT_NEAR(w, 1.0, 1e-12);
      }
      // The weighted mean of the two rows is the exact line at the column's centre.
      EXPECT_NEAR(wv / w, va + slope * (double(u) - ua), 1e-9);
    }
    // The weights add up to the extent of the segment along the long axis.
    EXPECT_NEAR(total, std::abs(ub - ua), 1e-9);
  }
}

TEST(WuLine, DoesNotDependOnDirection) {
  const auto f = wu_line({1.25, 3.5}, {20.75, 11.0});
  const auto b = wu_line({20.75, 11.0}, {1.25, 3.5});
  ASSERT_EQ(f.size(), b.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_EQ(f[i].x, b[i].x);
    EXPECT_EQ(f[i].y, b[i].y);
    EXPECT_EQ(f[i].coverage, b[i].coverage);
  }
}

TEST(WuLine, RefusesNonFiniteAndHugeInput) {
  EXPECT_THROW(wu_line({0, 0}, {NAN, 1}), Error);
  EXPECT_THROW(wu_line({0, 0}, {INFINITY, 1}), Error);
  EXPECT_THROW(wu_line({-1e8, 0}, {1e8, 1}), Error);
  EXPECT_TRUE(wu_line({3, 3}, {3, 3}).empty());
}
