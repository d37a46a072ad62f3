// The OpenCV-style drawing functions against OpenCV 4.6 itself, byte for byte: lines of every
// type and thickness (anti-aliased ones too, on u8), circles, ellipses and arcs, rectangles,
// polylines, fills, markers and arrows, with shift, clipping and every element type.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "support/cv_mat_util.hpp"
#include "vc/core/error.hpp"
#include "vc/raster/drawing.hpp"

using namespace vc;
using namespace vc::raster;
using vc::test::as_mat;

namespace drawing_oracle {

int cv_type(LineType t) {
  return t == LineType::Four ? cv::LINE_4 : t == LineType::Eight ? cv::LINE_8 : cv::LINE_AA;
}
cv::Point cvp(Point p) {
  return {int(p.x), int(p.y)};
}
std::vector<cv::Point> cvp(const std::vector<Point>& v) {
  std::vector<cv::Point> out;
  for (const Point& p : v) out.push_back(cvp(p));
  return out;
}
cv::Scalar cvs(const Colour& c) {
  return {c[0], c[1], c[2], c[3]};
}

// A canvas with a fixed pattern, so that drawing over existing pixels is compared too.
template <PixelType T>
Image<T> background(Index w, Index h, int ch) {
  Image<T> img(w, h, ch);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x)
      for (int c = 0; c < ch; ++c) img.at(x, y, c) = T((x * 7 + y * 3 + c * 50) % 97);
  return img;
}

// Largest absolute difference between our image and OpenCV's.
template <PixelType T>
double max_diff(const Image<T>& ours, const cv::Mat& theirs) {
  cv::Mat d;
  cv::absdiff(as_mat(ours), theirs, d);
  double m = 0;
  cv::minMaxLoc(d.reshape(1), nullptr, &m);
  return m;
}

// Draws with `ours` on our image and `theirs` on a copy as cv::Mat; returns the largest
// difference.
template <PixelType T, class Ours, class Theirs>
double compare(Index w, Index h, int ch, Ours ours, Theirs theirs) {
  Image<T> a = background<T>(w, h, ch);
  cv::Mat b = as_mat(a).clone();
  ours(a.view());
  theirs(b);
  return max_diff(a, b);
}

}  // namespace drawing_oracle

using namespace drawing_oracle;

TEST(DrawingOracle, LinesOfEveryTypeThicknessAndShift) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<Index> coord(-40, 110);
  const Colour col{200, 90, 30, 255};
  for (int i = 0; i < 600; ++i) {
    const LineType type = LineType(i % 3);
    const int thickness = 1 + (i / 3) % 5;
    const int shift = (i / 15) % 4;
    const Point a{coord(rng) << shift, coord(rng) << shift};
    const Point b{coord(rng) << shift | (i & 3), coord(rng) << shift | ((i >> 2) & 3)};
    const double d = compare<u8>(
        71, 53, 3,
        [&](ImageView<u8> v) {
          line(v, a, b, col, {thickness, type, shift});
        },
        [&](cv::Mat& m) {
          cv::line(m, cvp(a), cvp(b), cvs(col), thickness, cv_type(type), shift);
        });
    ASSERT_EQ(d, 0) << "line " << a.x << "," << a.y << " " << b.x << "," << b.y
                    << " t=" << thickness << " type=" << int(type) << " shift=" << shift;
  }
}

TEST(DrawingOracle, CirclesAndEllipses) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<Index> coord(-20, 90), radius(0, 45);
  std::uniform_int_distribution<int> angle(-400, 400);
  const Colour col{10, 250, 120, 0};
  for (int i = 0; i < 500; ++i) {
    const LineType type = LineType(i % 3);
    const int thickness = std::array{1, 2, 5, kFilled, 1, 3}[std::size_t((i / 3) % 6)];
    const int shift = (i / 18) % 3;
    const Point c{coord(rng) << shift | (i & 1), coord(rng) << shift};
    const Index r = radius(rng) << shift;
    double d = compare<u8>(
        67, 59, 1,
        [&](ImageView<u8> v) {
          circle(v, c, r, col, {thickness, type, shift});
        },
        [&](cv::Mat& m) {
          cv::circle(m, cvp(c), int(r), cvs(col), thickness, cv_type(type), shift);
        });
    ASSERT_EQ(d, 0) << "circle " << c.x << "," << c.y << " r=" << r << " t=" << thickness
                    << " type=" << int(type) << " shift=" << shift;
    const Size2 axes{radius(rng) << shift, radius(rng) << shift};
    const double rot = angle(rng) * 0.9, a0 = angle(rng), a1 = angle(rng);
    d = compare<u8>(
        67, 59, 3,
        [&](ImageView<u8> v) {
          ellipse(v, c, axes, rot, a0, a1, col, {thickness, type, shift});
        },
        [&](cv::Mat& m) {
          cv::ellipse(m, cvp(c), cv::Size(int(axes.width), int(axes.height)), rot, a0, a1, cvs(col),
                      thickness, cv_type(type), shift);
        });
    ASSERT_EQ(d, 0) << "ellipse " << c.x << "," << c.y << " axes=" << axes.width << "x"
                    << axes.height << " rot=" << rot << " arc=" << a0 << ".." << a1
                    << " t=" << thickness << " type=" << int(type) << " shift=" << shift;
  }
}

TEST(DrawingOracle, EllipsePolygonsAreOpenCVsToTheBit) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-100, 100);
  std::uniform_int_distribution<int> angle(-800, 800), delta(1, 180);
  for (int i = 0; i < 400; ++i) {
    const PointF c{u(rng), u(rng)}, ax{std::abs(u(rng)), std::abs(u(rng))};
    const int rot = angle(rng), a0 = angle(rng), a1 = angle(rng), step = delta(rng);
    std::vector<cv::Point2d> theirs;
    cv::ellipse2Poly(cv::Point2d(c.x, c.y), cv::Size2d(ax.x, ax.y), rot, a0, a1, step, theirs);
    const auto ours = ellipse_poly(c, ax, rot, a0, a1, step);
    ASSERT_EQ(ours.size(), theirs.size());
    for (std::size_t k = 0; k < ours.size(); ++k) {
      ASSERT_EQ(ours[k].x, theirs[k].x) << rot << " " << a0 << " " << a1 << " " << step;
      ASSERT_EQ(ours[k].y, theirs[k].y);
    }
    std::vector<cv::Point> theirs_i;
    const Point ci{Index(c.x), Index(c.y)};
    const Size2 ai{Index(ax.x), Index(ax.y)};
    cv::ellipse2Poly(cvp(ci), cv::Size(int(ai.width), int(ai.height)), rot, a0, a1, step, theirs_i);
    ASSERT_EQ(cvp(ellipse_poly(ci, ai, rot, a0, a1, step)), theirs_i);
  }
}

TEST(DrawingOracle, RectanglesPolylinesAndFills) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<Index> coord(-30, 100);
  std::uniform_int_distribution<int> count(1, 9);
  const Colour col{255, 0, 128, 60};
  for (int i = 0; i < 400; ++i) {
    const LineType type = LineType(i % 3);
    const int shift = (i / 3) % 3;
    const int thickness = std::array{1, 2, 4, kFilled}[std::size_t((i / 9) % 4)];
    const Point a{coord(rng) << shift, coord(rng) << shift}, b{coord(rng) << shift, coord(rng)};
    ASSERT_EQ(compare<u8>(
                  61, 47, 3,
                  [&](ImageView<u8> v) {
                    rectangle(v, a, b, col, {thickness, type, shift});
                  },
                  [&](cv::Mat& m) {
                    cv::rectangle(m, cvp(a), cvp(b), cvs(col), thickness, cv_type(type), shift);
                  }),
              0)
        << "rectangle " << i;
    std::vector<std::vector<Point>> contours(std::size_t(1 + i % 2));
    for (auto& c : contours) {
      const int n = count(rng);
      for (int k = 0; k < n; ++k) c.push_back({coord(rng) << shift | k, coord(rng) << shift});
    }
    std::vector<std::vector<cv::Point>> cv_contours;
    for (const auto& c : contours) cv_contours.push_back(cvp(c));
    const bool closed = i % 5 != 0;
    ASSERT_EQ(compare<u8>(
                  61, 47, 1,
                  [&](ImageView<u8> v) {
                    polylines(v, contours, closed, col, {std::max(thickness, 0), type, shift});
                  },
                  [&](cv::Mat& m) {
                    cv::polylines(m, cv_contours, closed, cvs(col), std::max(thickness, 0),
                                  cv_type(type), shift);
                  }),
              0)
        << "polylines " << i;
    const Point offset{(i % 7) - 3, (i % 5) - 2};
    ASSERT_EQ(compare<u8>(
                  61, 47, 3,
                  [&](ImageView<u8> v) {
                    fill_poly(v, contours, col, FillRule::EvenOdd, type, shift, offset);
                  },
                  [&](cv::Mat& m) {
                    cv::fillPoly(m, cv_contours, cvs(col), cv_type(type), shift, cvp(offset));
                  }),
              0)
        << "fill_poly " << i;
    ASSERT_EQ(
        compare<u8>(
            61, 47, 1, [&](ImageView<u8> v) { fill_convex_poly(v, contours[0], col, type, shift); },
            [&](cv::Mat& m) {
              cv::fillConvexPoly(m, cv_contours[0], cvs(col), cv_type(type), shift);
            }),
        0)
        << "fill_convex_poly " << i;
  }
}

TEST(DrawingOracle, MarkersAndArrows) {
  const Colour col{40, 80, 160, 0};
  for (int m = 0; m < 7; ++m)
    for (int t = 1; t <= 3; ++t)
      for (const LineType type : {LineType::Eight, LineType::AntiAliased}) {
        ASSERT_EQ(compare<u8>(
                      48, 40, 3,
                      [&](ImageView<u8> v) {
                        draw_marker(v, {20, 17}, col, Marker(m), 9 + 4 * t, t, type);
                        arrowed_line(v, {3, 35}, {44, 2 + 3 * m}, col, {t, type, 0}, 0.25);
                      },
                      [&](cv::Mat& mat) {
                        cv::drawMarker(mat, {20, 17}, cvs(col), m, 9 + 4 * t, t, cv_type(type));
                        cv::arrowedLine(mat, {3, 35}, {44, 2 + 3 * m}, cvs(col), t, cv_type(type),
                                        0, 0.25);
                      }),
                  0)
            << "marker " << m << " t=" << t;
      }
}

template <class T>
class DrawingOracleTyped : public ::testing::Test {};
using DrawingTypes = ::testing::Types<u8, u16, s16, f32>;
TYPED_TEST_SUITE(DrawingOracleTyped, DrawingTypes);

TYPED_TEST(DrawingOracleTyped, EveryDepthAndChannelCount) {
  using T = TypeParam;
  std::mt19937 rng(17);
  std::uniform_int_distribution<Index> coord(-10, 60);
  const Colour col{1000.25, -20, 77, 3};
  for (int ch = 1; ch <= 4; ++ch)
    for (int i = 0; i < 30; ++i) {
      const Point a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
      const int t = 1 + i % 4;
      const std::vector<std::vector<Point>> poly{{a, b, {coord(rng), coord(rng)}}};
      ASSERT_EQ(compare<T>(
                    50, 41, ch,
                    [&](ImageView<T> v) {
                      line(v, a, b, col, {t, LineType::Eight, 0});
                      circle(v, b, 3 * t, col, {t - 2, LineType::Four, 0});
                      fill_poly(v, poly, col);
                    },
                    [&](cv::Mat& m) {
                      cv::line(m, cvp(a), cvp(b), cvs(col), t, cv::LINE_8);
                      cv::circle(m, cvp(b), 3 * t, cvs(col), t - 2, cv::LINE_4);
                      std::vector<std::vector<cv::Point>> p{cvp(poly[0])};
                      cv::fillPoly(m, p, cvs(col));
                    }),
                0)
          << "channels " << ch << " case " << i;
    }
}

TEST(DrawingOracle, FarCoordinatesAreClippedWithoutOverflow) {
  // Thin whole-pixel lines at +-2^29 are still OpenCV's (its integer clip is exact there).
  const Index big = kMaxCoord;
  for (const auto& [a, b] : {std::pair{Point{-big, -big / 3}, Point{big, big / 3 + 7}},
                             {Point{-big, 20}, Point{big, 21}},
                             {Point{30, -big}, Point{31, big}}}) {
    ASSERT_EQ(compare<u8>(
                  64, 48, 1, [&](ImageView<u8> v) { line(v, a, b, {255}); },
                  [&](cv::Mat& m) { cv::line(m, cvp(a), cvp(b), 255); }),
              0);
  }
  // Everything else: no overflow, no hang, something sensible inside.
  auto img = Image<u8>::zeros(64, 48, 1);
  line(img.view(), {-big, -big}, {big, big}, {255}, {9, LineType::AntiAliased, 0});
  line(img.view(), {-big, 24 << 16}, {big, 24 << 16}, {255}, {3, LineType::Eight, 16});
  circle(img.view(), {32, big}, big - 10, {255}, {kFilled});
  circle(img.view(), {32, -big + 40}, big, {255}, {2});
  ellipse(img.view(), {0, 0}, {big, big}, 30, 0, 300, {255}, {kFilled});
  const std::vector<std::vector<Point>> huge{{{-big, -big}, {big, -big}, {0, big}}};
  fill_poly(img.view(), huge, {255});
  fill_convex_poly(img.view(), huge[0], {255});
  EXPECT_EQ(img.at(32, 24), 255);
}

TEST(DrawingOracle, BadArguments) {
  auto img = Image<u8>::zeros(8, 8, 1);
  EXPECT_THROW(line(img.view(), {0, 0}, {1, 1}, {1}, {0}), Error);
  EXPECT_THROW(line(img.view(), {0, 0}, {1, 1}, {1}, {1, LineType::Eight, 17}), Error);
  EXPECT_THROW(line(img.view(), {0, 0}, {kMaxCoord + 1, 1}, {1}), Error);
  EXPECT_THROW(circle(img.view(), {0, 0}, -1, {1}), Error);
  EXPECT_THROW(circle(img.view(), {0, 0}, 1, {1}, {40000}), Error);
  EXPECT_THROW(ellipse(img.view(), {0, 0}, {-1, 2}, 0, 0, 360, {1}), Error);
  EXPECT_THROW(ellipse(img.view(), {0, 0}, {1, 2}, std::nan(""), 0, 360, {1}), Error);
  EXPECT_THROW(ellipse_poly(PointF{0, 0}, PointF{1, 1}, 0, 0, 360, 0), Error);
  EXPECT_THROW(draw_marker(img.view(), {0, 0}, {1}, Marker::Star, -3), Error);
  EXPECT_THROW(arrowed_line(img.view(), {0, 0}, {3, 3}, {1}, {}, INFINITY), Error);
}

TYPED_TEST(DrawingOracleTyped, AntiAliasingOnEveryDepthFollowsTheU8Weights) {
  // OpenCV draws LINE_AA only on u8 (other depths get LINE_8); here every depth blends by the
  // same weights: u16 and s16 with the same integer arithmetic (equal to u8 for u8 values),
  // f32 exactly. The u8 blend rounds each of its two steps per sample (error below 1/2 each),
  // and up to two samples overlap on a pixel here (the quadrilateral's edge and a cap), so f32
  // is within 2 levels.
  using T = TypeParam;
  auto ours = Image<T>::zeros(40, 30, 2);
  auto ref = Image<u8>::zeros(40, 30, 2);
  const Stroke aa{3, LineType::AntiAliased, 2};
  line(ours.view(), {5, 7}, {150, 101}, {200, 100}, aa);
  line(ref.view(), {5, 7}, {150, 101}, {200, 100}, aa);
  circle(ours.view(), {20, 15}, 9, {250, 30}, {1, LineType::AntiAliased, 0});
  circle(ref.view(), {20, 15}, 9, {250, 30}, {1, LineType::AntiAliased, 0});
  int blended = 0;
  for (Index y = 0; y < 30; ++y)
    for (Index x = 0; x < 40; ++x)
      for (int c = 0; c < 2; ++c) {
        const double d = std::abs(double(ours.at(x, y, c)) - double(ref.at(x, y, c)));
        ASSERT_LE(d, (std::is_same_v<T, f32> ? 2.0 : 0.0));
        blended += ref.at(x, y, c) != 0 && ref.at(x, y, c) != 200 && ref.at(x, y, c) != 250;
      }
  EXPECT_GT(blended, 50);
}
