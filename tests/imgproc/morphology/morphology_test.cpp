// Morphology against OpenCV 4.6 (getStructuringElement, erode, dilate, morphologyEx) byte for
// byte on every pixel type, channel counts 1 and 3, rectangles (the separable path, direct and
// van Herk / Gil–Werman columns), lines, crosses, ellipses and random elements (the run path),
// even sizes and moved anchors, every border mode OpenCV has and iterations; the engine against
// the direct reference on every Highway target at 1, 2 and 7 threads (and Border::Wrap, which
// OpenCV refuses); non-flat erosion and dilation against scipy.ndimage.
#include <gtest/gtest.h>

#include <cfloat>
#include <opencv2/imgproc.hpp>
#include <random>

#include "../../support/cv_mat_util.hpp"
#include "../../support/hwy_targets.hpp"
#include "../regions/regions_test_util.hpp"
#include "imgproc/morphology/morph_rows.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/morphology.hpp"

namespace vc::test::morphology_test {
namespace {

using namespace imgproc;

template <class T>
Image<T> noise_image(Index w, Index h, int ch, unsigned seed) {
  std::mt19937 rng(seed);
  Image<T> img(w, h, ch);
  for (Index y = 0; y < h; ++y)
    for (Index i = 0; i < w * ch; ++i) {
      if constexpr (std::is_same_v<T, f32>)
        img.row(y)[i] = std::uniform_real_distribution<float>(-2.f, 2.f)(rng);
      else
        img.row(y)[i] = T(std::uniform_int_distribution<int>(std::numeric_limits<T>::min(),
                                                             std::numeric_limits<T>::max())(rng));
    }
  return img;
}

cv::Mat element_mat(const StructuringElement& se) {
  cv::Mat k(int(se.height), int(se.width), CV_8U);
  for (Index y = 0; y < se.height; ++y)
    for (Index x = 0; x < se.width; ++x) k.at<u8>(int(y), int(x)) = se.at(x, y) != 0;
  return k;
}

int cv_border(Border b) {
  switch (b) {
    case Border::Constant:
      return cv::BORDER_CONSTANT;
    case Border::Replicate:
      return cv::BORDER_REPLICATE;
    case Border::Reflect:
      return cv::BORDER_REFLECT;
    case Border::Reflect101:
      return cv::BORDER_REFLECT_101;
    case Border::Wrap:
      return cv::BORDER_WRAP;
  }
  return -1;
}

template <class T>
void expect_same(const Image<T>& ours, const cv::Mat& theirs, const std::string& what) {
  ASSERT_EQ(theirs.rows, int(ours.height())) << what;
  for (Index y = 0; y < ours.height(); ++y)
    ASSERT_EQ(
        std::memcmp(ours.row(y), theirs.ptr(int(y)), std::size_t(ours.row_elements()) * sizeof(T)),
        0)
        << what << ", first difference in row " << y;
}

template <class T>
void check_opencv(const Image<T>& src, MorphOp op, const StructuringElement& se, int iterations,
                  MorphBorder border, const std::string& what) {
  const Image<T> ours = morphology<T>(src.view(), op, se, iterations, border);
  const int cvop = op == MorphOp::Erode      ? cv::MORPH_ERODE
                   : op == MorphOp::Dilate   ? cv::MORPH_DILATE
                   : op == MorphOp::Open     ? cv::MORPH_OPEN
                   : op == MorphOp::Close    ? cv::MORPH_CLOSE
                   : op == MorphOp::Gradient ? cv::MORPH_GRADIENT
                   : op == MorphOp::TopHat   ? cv::MORPH_TOPHAT
                   : op == MorphOp::BlackHat ? cv::MORPH_BLACKHAT
                                             : cv::MORPH_HITMISS;
  cv::Mat kernel = element_mat(se);
  if (op == MorphOp::HitMiss) {
    kernel = cv::Mat(int(se.height), int(se.width), CV_32S);
    for (Index y = 0; y < se.height; ++y)
      for (Index x = 0; x < se.width; ++x) kernel.at<int>(int(y), int(x)) = se.at(x, y);
  }
  cv::Mat theirs;
  const cv::Scalar value =
      border.value ? cv::Scalar::all(*border.value) : cv::morphologyDefaultBorderValue();
  cv::morphologyEx(as_mat(src.view()), theirs, cvop, kernel,
                   cv::Point(int(se.anchor.x), int(se.anchor.y)), iterations,
                   cv_border(border.mode), value);
  expect_same(ours, theirs, what);
}

TEST(StructuringElement, ShapesMatchOpenCV) {
  for (Index w = 1; w <= 9; ++w)
    for (Index h = 1; h <= 9; ++h)
      for (MorphShape s : {MorphShape::Rect, MorphShape::Cross, MorphShape::Ellipse}) {
        const StructuringElement se = structuring_element(s, w, h);
        const cv::Mat k = cv::getStructuringElement(int(s), cv::Size(int(w), int(h)));
        EXPECT_EQ(cv::countNonZero(element_mat(se) != k), 0) << w << "x" << h << " " << int(s);
        EXPECT_EQ(se.anchor, (raster::Point{w / 2, h / 2}));
      }
  const StructuringElement c = structuring_element(MorphShape::Cross, 5, 4, {1, 3});
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(5, 4), cv::Point(1, 3));
  EXPECT_EQ(cv::countNonZero(element_mat(c) != k), 0);
  for (Index n : {31, 50})  // large ellipses, odd and even
    EXPECT_EQ(cv::countNonZero(
                  element_mat(structuring_element(MorphShape::Ellipse, n, n - 7)) !=
                  cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(int(n), int(n - 7)))),
              0);
  // scikit-image's disk and diamond: the definitions.
  EXPECT_EQ(to_string(disk(2)), "anchor 2 2\n..1..\n.111.\n11111\n.111.\n..1..\n");
  EXPECT_EQ(to_string(diamond(1)), "anchor 1 1\n.1.\n111\n.1.\n");
  EXPECT_EQ(disk(3).count_nonzero(), 29);
}

TEST(StructuringElement, TextMasksAndErrors) {
  const StructuringElement a = parse_structuring_element("anchor 0 1\n// a corner\n1 1\n1 0\n");
  EXPECT_EQ(a.width, 2);
  EXPECT_EQ(a.anchor, (raster::Point{0, 1}));
  EXPECT_EQ(a.at(1, 1), 0);
  const StructuringElement h = parse_structuring_element(".#.\n#o#\n.#.\n");
  EXPECT_EQ(h.at(1, 1), -1);
  EXPECT_EQ(h.at(1, 0), 1);
  EXPECT_EQ(parse_structuring_element(to_string(h)).values, h.values);
  EXPECT_EQ(parse_structuring_element("0, 1, -1\r\n1 1 1").at(2, 0), -1);
  for (const char* bad : {"", "\n\n", "1 2 1", "11\n1", "anchor 5 5\n11", "11\nanchor 0 0", "a",
                          "anchor x y\n1", "1 1\n-1"})
    EXPECT_THROW((void)parse_structuring_element(bad), Error) << bad;
  Image<u8> m = Image<u8>::zeros(3, 2, 1);
  m.at(2, 1) = 9;
  const StructuringElement fm = structuring_element_from_mask(m.view());
  EXPECT_EQ(fm.count_nonzero(), 1);
  EXPECT_EQ(fm.anchor, (raster::Point{1, 1}));
  EXPECT_THROW((void)structuring_element(MorphShape::Rect, 0, 3), Error);
  EXPECT_THROW((void)structuring_element(MorphShape::Rect, 3, 3, {3, 0}), Error);
  EXPECT_THROW((void)structuring_element(MorphShape::Rect, kMaxElementSize + 1, 1), Error);
  EXPECT_THROW((void)disk(-1), Error);
}

template <class T>
void erode_dilate_cases(int ch) {
  const Image<T> src = noise_image<T>(67, 45, ch, unsigned(ch * 31 + sizeof(T)));
  struct Case {
    StructuringElement se;
    const char* name;
  };
  const std::vector<Case> elements = {
      {structuring_element(MorphShape::Rect, 3, 3), "rect 3x3"},
      {structuring_element(MorphShape::Rect, 4, 6, {0, 5}), "rect 4x6 anchor (0,5)"},
      {structuring_element(MorphShape::Rect, 9, 1), "line 9x1"},
      {structuring_element(MorphShape::Rect, 1, 11), "line 1x11 (van Herk columns)"},
      {structuring_element(MorphShape::Rect, 21, 21), "rect 21x21"},
      {structuring_element(MorphShape::Cross, 5, 5, {1, 3}), "cross 5x5 anchor (1,3)"},
      {structuring_element(MorphShape::Ellipse, 7, 7), "ellipse 7x7"},
      {structuring_element(MorphShape::Ellipse, 6, 4), "ellipse 6x4"},
      {parse_structuring_element("anchor 3 0\n1..1\n.11.\n1.1."), "scattered 4x3"},
  };
  const std::vector<MorphBorder> borders = {{},
                                            {Border::Constant, 0.0},
                                            {Border::Constant, 100.0},
                                            {Border::Replicate, {}},
                                            {Border::Reflect, {}},
                                            {Border::Reflect101, {}}};
  for (const Case& c : elements)
    for (const MorphBorder& b : borders)
      for (MorphOp op : {MorphOp::Erode, MorphOp::Dilate})
        check_opencv<T>(src, op, c.se, 1, b,
                        std::string(c.name) + " " + std::string(to_string(op)) + " border " +
                            std::string(to_string(b.mode)) + (b.value ? " value" : "") +
                            " channels " + std::to_string(ch));
  // Iterations: the grown rectangle (with a reflecting border, where it differs from
  // iterating) and repeated passes of other elements.
  for (int it : {2, 3})
    for (const MorphBorder& b : {MorphBorder{}, MorphBorder{Border::Reflect101, {}}}) {
      check_opencv<T>(src, MorphOp::Erode, elements[0].se, it, b, "rect iterated");
      check_opencv<T>(src, MorphOp::Dilate, elements[1].se, it, b, "rect 4x6 iterated");
      check_opencv<T>(src, MorphOp::Erode, elements[6].se, it, b, "ellipse iterated");
    }
}

TEST(Morphology, ErodeDilateMatchOpenCV) {
  for (int ch : {1, 3}) {
    erode_dilate_cases<u8>(ch);
    erode_dilate_cases<u16>(ch);
    erode_dilate_cases<s16>(ch);
    erode_dilate_cases<f32>(ch);
  }
}

TEST(Morphology, OperationsMatchOpenCV) {
  const Image<u8> photo = regions::skimage_grey("coins.png");
  const Image<u8> bin = regions::skimage_otsu("coins.png");
  const StructuringElement e5 = structuring_element(MorphShape::Ellipse, 5, 5);
  const StructuringElement r3 = structuring_element(MorphShape::Rect, 3, 3);
  for (MorphOp op :
       {MorphOp::Open, MorphOp::Close, MorphOp::Gradient, MorphOp::TopHat, MorphOp::BlackHat})
    for (const StructuringElement* se : {&e5, &r3}) {
      check_opencv<u8>(photo, op, *se, 1, {}, std::string(to_string(op)) + " photo");
      check_opencv<u8>(bin, op, *se, 2, {Border::Replicate, {}},
                       std::string(to_string(op)) + " binary, 2 iterations");
    }
  const Image<f32> f = noise_image<f32>(40, 30, 1, 5);
  check_opencv<f32>(f, MorphOp::Gradient, e5, 1, {}, "gradient f32");
  check_opencv<f32>(f, MorphOp::TopHat, r3, 1, {}, "tophat f32");
  // Hit-or-miss: isolated pixels, the end of a horizontal line, and halves without cells.
  for (const char* k : {"ooo\no1o\nooo", "..o\n11o\n..o", "1.\n..", "o.\n.."})
    check_opencv<u8>(bin, MorphOp::HitMiss, parse_structuring_element(k), 1, {}, k);
  check_opencv<u8>(regions::random_binary(50, 40, 0.5, 3), MorphOp::HitMiss,
                   parse_structuring_element(".1.\n1o1\n.1."), 1, {}, "hitmiss noise");
  // The course's boundary: I − erode(I).
  const Image<u8> b = morphology<u8>(bin.view(), MorphOp::Boundary, r3);
  const Image<u8> e = morphology<u8>(bin.view(), MorphOp::Erode, r3);
  for (Index y = 0; y < b.height(); ++y)
    for (Index x = 0; x < b.width(); ++x) ASSERT_EQ(b.at(x, y), bin.at(x, y) - e.at(x, y));
}

// The engine against the direct reference: every Highway target, 1, 2 and 7 threads, all
// five borders (Wrap included), sizes that hit both column paths, a sub-view source.
TEST(Morphology, EngineEqualsReferenceOnEveryTarget) {
  const Image<u8> big = noise_image<u8>(90, 300, 1, 17);
  const auto src = big.view().sub({3, 2, 83, 290});
  const std::vector<StructuringElement> elements = {
      structuring_element(MorphShape::Rect, 3, 3), structuring_element(MorphShape::Rect, 5, 9),
      structuring_element(MorphShape::Rect, 17, 2), structuring_element(MorphShape::Ellipse, 9, 13),
      structuring_element(MorphShape::Cross, 3, 7, {2, 1})};
  const std::vector<Border> modes = {Border::Constant, Border::Replicate, Border::Reflect,
                                     Border::Reflect101, Border::Wrap};
  auto border_of = [](Border mode) {
    return MorphBorder{mode, mode == Border::Constant ? std::optional<double>(7) : std::nullopt};
  };
  std::vector<Image<u8>> refs;  // the reference once per case, in the loops' order
  for (const StructuringElement& se : elements)
    for (Border mode : modes)
      for (bool dil : {false, true}) {
        refs.emplace_back(src.width(), src.height(), 1);
        imgproc::detail::morph_reference<u8>(src, refs.back().view(), se, dil, border_of(mode));
      }
  for_each_target([&] {
    for (int t : {1, 2, 7}) {
      set_threads(t);
      std::size_t k = 0;
      for (const StructuringElement& se : elements)
        for (Border mode : modes)
          for (bool dil : {false, true}) {
            Image<u8> ours(src.width(), src.height(), 1);
            if (dil)
              dilate<u8>(src, ours.view(), se, 1, border_of(mode));
            else
              erode<u8>(src, ours.view(), se, 1, border_of(mode));
            const Image<u8>& ref = refs[k++];
            for (Index y = 0; y < ours.height(); ++y)
              ASSERT_EQ(std::memcmp(ours.row(y), ref.row(y), std::size_t(ours.width())), 0)
                  << se.width << "x" << se.height << " " << to_string(mode) << " row " << y;
          }
    }
  });
  set_threads(0);
  // The row kernels against their scalar loops, each type, odd lengths.
  for_each_target([&] {
    std::mt19937 rng(4);
    std::vector<f32> a(131), b(131), o1(131), o2(131);
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = float(rng() % 100), b[i] = float(rng() % 100);
    for (bool mx : {false, true}) {
      imgproc::detail::row_extreme2<f32>(mx, a.data(), b.data(), o1.data(), 131);
      imgproc::detail::row_extreme2_reference<f32>(mx, a.data(), b.data(), o2.data(), 131);
      EXPECT_EQ(o1, o2);
    }
  });
}

TEST(Morphology, NonFlatMatchesScipy) {
  const Image<f32> src = noise_image<f32>(23, 17, 1, 9);
  // A 3 × 4 footprint with a hole and heights, anchor at (1, 2) = size / 2 (scipy's origin 0).
  const StructuringElement fp = parse_structuring_element("1 1 0\n1 1 1\n0 1 1\n1 1 1");
  const std::vector<float> heights = {0.5f, 0.25f, 0, 0, 1, 0.125f, 0, -0.5f, 2, 0.75f, 0, 0.5f};
  std::string in = regions::image_text(src);
  const std::string script = R"(
import sys, numpy as np
from scipy import ndimage
v = open(sys.argv[1]).read().split()
w, h = int(v[0]), int(v[1])
a = np.array(v[2:2 + w * h], dtype=np.float32).reshape(h, w)
fp = np.array([[1,1,0],[1,1,1],[0,1,1],[1,1,1]], dtype=bool)
s = np.array([[0.5,0.25,0],[0,1,0.125],[0,-0.5,2],[0.75,0,0.5]], dtype=np.float32)
for out in (ndimage.grey_erosion(a, footprint=fp, structure=s, mode='reflect'),
            ndimage.grey_dilation(a, footprint=fp, structure=s, mode='reflect'),
            ndimage.grey_erosion(a, footprint=fp, structure=s, mode='constant', cval=0.5)):
    print(' '.join(repr(float(x)) for x in out.ravel()))
)";
  const std::vector<double> want = regions::numbers(regions::run_python(script, in));
  ASSERT_EQ(want.size(), std::size_t(3 * 23 * 17));
  const Image<f32> e = grey_erode<f32>(src.view(), fp, heights);
  const Image<f32> d = grey_dilate<f32>(src.view(), fp, heights);
  const Image<f32> c = grey_erode<f32>(src.view(), fp, heights, Border::Constant, 0.5);
  for (Index y = 0; y < 17; ++y)
    for (Index x = 0; x < 23; ++x) {
      const std::size_t i = std::size_t(y * 23 + x);
      ASSERT_EQ(e.at(x, y), f32(want[i])) << "erosion at " << x << "," << y;
      ASSERT_EQ(d.at(x, y), f32(want[i + 391])) << "dilation at " << x << "," << y;
      ASSERT_EQ(c.at(x, y), f32(want[i + 782])) << "constant erosion at " << x << "," << y;
    }
}

TEST(Morphology, BadArguments) {
  Image<u8> a(10, 8, 1), b(10, 8, 1), rgb(10, 8, 3);
  const StructuringElement r3 = structuring_element(MorphShape::Rect, 3, 3);
  StructuringElement zero = r3;
  for (auto& v : zero.values) v = 0;
  EXPECT_THROW(erode<u8>(a.view(), b.view(), zero), Error);
  EXPECT_THROW(erode<u8>(a.view(), a.view(), r3), Error);  // in place
  EXPECT_THROW(erode<u8>(a.view(), ImageView<u8>(a.view()).sub({1, 0, 9, 8}), r3), Error);
  EXPECT_THROW(erode<u8>(a.view(), b.view(), r3, -1), Error);
  EXPECT_THROW(erode<u8>(a.view(), b.view(), r3, 1 << 20), Error);
  EXPECT_THROW(erode<u8>(a.view(), b.view(), structuring_element(MorphShape::Rect, 4001, 3), 400),
               Error);  // the grown rectangle
  EXPECT_THROW((void)morphology<u8>(rgb.view(), MorphOp::HitMiss, r3), Error);
  Image<u16> w(4, 4, 1);
  EXPECT_THROW((void)morphology<u16>(w.view(), MorphOp::HitMiss, r3), Error);
  EXPECT_THROW((void)morphology<u8>(ImageView<const u8>{}, MorphOp::Erode, r3), Error);
  EXPECT_THROW(erode<u8>(a.view(), b.view(), r3, 1, {Border::Constant, NAN}), Error);
  const std::vector<float> two(2);
  EXPECT_THROW((void)grey_erode<u8>(a.view(), r3, two), Error);
  // 0 iterations and a 1 × 1 element copy.
  Image<u8> n = noise_image<u8>(10, 8, 1, 1);
  erode<u8>(n.view(), b.view(), r3, 0);
  EXPECT_EQ(std::memcmp(n.row(3), b.row(3), 10), 0);
}

}  // namespace
}  // namespace vc::test::morphology_test
