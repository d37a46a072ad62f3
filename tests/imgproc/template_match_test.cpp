// match_template against cv::matchTemplate (all six methods, u8 and f32, 1 and 3 channels),
// direct against FFT, SAD against its definition, best_matches' suppression.
#include "vc/imgproc/template_match.hpp"

#include <opencv2/imgproc.hpp>

#include "../support/hwy_targets.hpp"
#include "filter_test_util.hpp"
#include "vc/core/convert.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/integral.hpp"

namespace vc::imgproc {
namespace {

using vc::test::as_mat;
using vc::test::random_image;

// OpenCV's six methods (all but Sad).
constexpr MatchMethod kOpenCvMethods[] = {MatchMethod::SqDiff, MatchMethod::SqDiffNormed,
                                          MatchMethod::CCorr,  MatchMethod::CCorrNormed,
                                          MatchMethod::CCoeff, MatchMethod::CCoeffNormed};

// The tolerance for scores held to ref: rel of the largest |score| for the plain methods, rel
// absolute for the normalised ones (scores in [-1, 1]).
double score_tolerance(const Image<f32>& ref, MatchMethod m, double rel) {
  if (m == MatchMethod::SqDiffNormed || m == MatchMethod::CCorrNormed ||
      m == MatchMethod::CCoeffNormed)
    return rel;
  double maxabs = 0;
  for (Index y = 0; y < ref.height(); ++y)
    for (Index x = 0; x < ref.width(); ++x)
      maxabs = std::max(maxabs, std::abs(double(ref.at(x, y))));
  return rel * maxabs;
}

// The largest |a − b| over the scores (same size).
double worst_difference(const Image<f32>& a, const Image<f32>& b) {
  double worst = 0;
  for (Index y = 0; y < a.height(); ++y)
    for (Index x = 0; x < a.width(); ++x)
      worst = std::max(worst, std::abs(double(a.at(x, y)) - double(b.at(x, y))));
  return worst;
}

int cv_method(MatchMethod m) {
  switch (m) {
    case MatchMethod::SqDiff:
      return cv::TM_SQDIFF;
    case MatchMethod::SqDiffNormed:
      return cv::TM_SQDIFF_NORMED;
    case MatchMethod::CCorr:
      return cv::TM_CCORR;
    case MatchMethod::CCorrNormed:
      return cv::TM_CCORR_NORMED;
    case MatchMethod::CCoeff:
      return cv::TM_CCOEFF;
    case MatchMethod::CCoeffNormed:
      return cv::TM_CCOEFF_NORMED;
    default:
      return -1;
  }
}

// OpenCV computes Σ T·I by a float DFT, so its scores carry float rounding relative to the
// size of Σ T·I (not of the score: SqDiff = ΣI² - 2ΣTI + ΣT² cancels). The tolerance is 1e-4
// of the largest |score| for the plain methods and 1e-4 absolute for the normalised ones
// (scores in [-1, 1]).
template <PixelType T>
void expect_matches_opencv(const Image<T>& img, const Image<T>& tpl, MatchPath path) {
  for (MatchMethod m : {MatchMethod::SqDiff, MatchMethod::SqDiffNormed, MatchMethod::CCorr,
                        MatchMethod::CCorrNormed, MatchMethod::CCoeff, MatchMethod::CCoeffNormed}) {
    Image<f32> ours = match_template<T>(img.view(), tpl.view(), m, path);
    cv::Mat theirs;
    cv::matchTemplate(as_mat(img), as_mat(tpl), theirs, cv_method(m));
    ASSERT_EQ(theirs.cols, ours.width());
    ASSERT_EQ(theirs.rows, ours.height());
    double maxabs = 0;
    cv::minMaxLoc(cv::abs(theirs), nullptr, &maxabs);
    const bool normed = m == MatchMethod::SqDiffNormed || m == MatchMethod::CCorrNormed ||
                        m == MatchMethod::CCoeffNormed;
    const double tol = normed ? 1e-4 : 1e-4 * maxabs;
    double worst = 0;
    for (int y = 0; y < theirs.rows; ++y)
      for (int x = 0; x < theirs.cols; ++x)
        worst = std::max(worst, std::abs(double(ours.at(x, y)) - theirs.at<float>(y, x)));
    EXPECT_LE(worst, tol) << "method " << int(m) << " channels " << img.channels();
    // And the best location agrees.
    const MinMaxLoc a = min_max_loc(ours.view());
    cv::Point mn, mx;
    cv::minMaxLoc(theirs, nullptr, nullptr, &mn, &mx);
    const Match best = lower_is_better(m) ? a.min : a.max;
    const cv::Point cvbest = lower_is_better(m) ? mn : mx;
    EXPECT_EQ(best.x, cvbest.x);
    EXPECT_EQ(best.y, cvbest.y);
  }
}

// A template cut from the image at (x, y), so there is one clear best match.
template <PixelType T>
Image<T> cut(ImageView<const T> img, Index x, Index y, Index w, Index h) {
  Image<T> t(w, h, img.channels());
  for (Index j = 0; j < h; ++j)
    for (Index i = 0; i < w * img.channels(); ++i)
      t.row(j)[i] = img.row(y + j)[x * img.channels() + i];
  return t;
}
template <PixelType T>
Image<T> cut(const Image<T>& img, Index x, Index y, Index w, Index h) {
  return cut(img.view(), x, y, w, h);
}

TEST(MatchTemplate, U8AllMethodsDirect) {
  for (int ch : {1, 3}) {
    Image<u8> img = random_image<u8>(90, 70, ch, 21u + unsigned(ch));
    expect_matches_opencv(img, cut(img, 31, 17, 12, 9), MatchPath::Direct);
  }
}

TEST(MatchTemplate, U8AllMethodsFft) {
  Image<u8> img = random_image<u8>(120, 100, 1, 23);
  expect_matches_opencv(img, cut(img, 40, 30, 50, 40), MatchPath::Fft);
}

TEST(MatchTemplate, F32AllMethods) {
  Image<f32> img = random_image<f32>(80, 60, 1, 24, 0, 1);
  expect_matches_opencv(img, cut(img, 5, 9, 10, 11), MatchPath::Direct);
}

TEST(MatchTemplate, DirectEqualsFft) {
  Image<u8> img = random_image<u8>(100, 80, 3, 25);
  Image<u8> tpl = cut(img, 20, 20, 21, 19);
  Image<f32> a = match_template<u8>(img.view(), tpl.view(), MatchMethod::CCorr, MatchPath::Direct);
  Image<f32> b = match_template<u8>(img.view(), tpl.view(), MatchMethod::CCorr, MatchPath::Fft);
  // Direct is exact (integers); the double FFT is within ~1e-10 relative, then both round to f32.
  for (Index y = 0; y < a.height(); ++y)
    for (Index x = 0; x < a.width(); ++x)
      EXPECT_NEAR(a.at(x, y), b.at(x, y), 1e-6 * std::abs(a.at(x, y)) + 1e-3);
}

// The u8 direct cross-correlation multiplies template columns in 16-bit pairs (the last one
// alone when the width is odd): exact integers, so equal to the definition, odd and even widths.
TEST(MatchTemplate, CCorrU8PairsDefinition) {
  Image<u8> img = random_image<u8>(61, 23, 1, 29);
  for (Index tw : {1, 2, 5, 8, 13}) {
    Image<u8> tpl = cut(img, 7, 3, tw, 4);
    Image<f32> s =
        match_template<u8>(img.view(), tpl.view(), MatchMethod::CCorr, MatchPath::Direct);
    for (Index y = 0; y < s.height(); ++y)
      for (Index x = 0; x < s.width(); ++x) {
        std::int64_t sum = 0;
        for (Index j = 0; j < 4; ++j)
          for (Index i = 0; i < tw; ++i) sum += int(img.at(x + i, y + j)) * int(tpl.at(i, j));
        ASSERT_EQ(s.at(x, y), float(sum)) << tw << " " << x << " " << y;
      }
  }
}

// The u8 grey direct path works in bands of output rows (column and window sums slid down each
// band): the same scores at 1 and 2 threads, and every method as OpenCV on a tall image (many
// bands).
TEST(MatchTemplate, U8GreyBandsAndThreads) {
  Image<u8> img = random_image<u8>(45, 300, 1, 31);
  Image<u8> tpl = cut(img, 10, 100, 7, 6);
  for (MatchMethod m : {MatchMethod::SqDiff, MatchMethod::SqDiffNormed, MatchMethod::CCorr,
                        MatchMethod::CCorrNormed, MatchMethod::CCoeff, MatchMethod::CCoeffNormed}) {
    set_threads(1);
    Image<f32> a = match_template<u8>(img.view(), tpl.view(), m);
    set_threads(2);
    Image<f32> b = match_template<u8>(img.view(), tpl.view(), m);
    EXPECT_TRUE(vc::test::same_pixels<f32>(a.view(), b.view())) << int(m);
  }
  set_threads(0);
  expect_matches_opencv(img, tpl, MatchPath::Direct);
}

// The banded u8 direct path (any channel count) against the general path (planes, image-sized
// accumulator, integral tables): the same exact integers in the same order, so the same scores
// bit for bit; 1-4 channels, odd widths, a sub-view with an inner stride, 1 and 2 threads.
TEST(MatchTemplate, U8BandedEqualsReference) {
  for (int ch : {1, 2, 3, 4}) {
    Image<u8> big = random_image<u8>(53, 97, ch, 40u + unsigned(ch));
    ImageView<const u8> img = big.view().sub({3, 2, 47, 90});
    const Image<u8> tpl = cut(img, 5, 20, 9, 7);
    for (MatchMethod m : kOpenCvMethods) {
      const Image<f32> ref = match_template_reference<u8>(img, tpl.view(), m, MatchPath::Direct);
      for (int t : {1, 2}) {
        set_threads(t);
        const Image<f32> fast = match_template<u8>(img, tpl.view(), m, MatchPath::Direct);
        EXPECT_TRUE(vc::test::same_pixels<f32>(ref.view(), fast.view()))
            << "ch " << ch << " method " << int(m) << " t " << t;
      }
    }
  }
  set_threads(0);
}

// The banded f32 direct path against the general path: Σ T·I is the same floats (same row
// kernel); the window sums of I and I² are slid in double rather than differenced from
// integral tables, which differ by double rounding (~1e-12 of the sums). So the scores agree
// to within a few f32 ulps: 1e-6 of the largest |score| (plain) or 1e-6 absolute (normed,
// scores in [-1, 1]), 100 times tighter than the OpenCV tolerance. 1-3 channels, odd widths,
// a sub-view, 1 and 2 threads (bands are fixed: equal bytes at both).
TEST(MatchTemplate, F32BandedMatchesReference) {
  for (int ch : {1, 2, 3}) {
    // Widths 45, 95, 145: every vector loop of the row kernel (4, 1 vectors, scalar tail).
    const Index sw = 45 + 50 * (ch - 1);
    Image<f32> big = random_image<f32>(sw + 6, 83, ch, 50u + unsigned(ch), 0.0, 1.0);
    ImageView<const f32> img = big.view().sub({2, 3, sw, 77});
    const Image<f32> tpl = cut(img, 11, 30, 8, 9);
    for (MatchMethod m : kOpenCvMethods) {
      const Image<f32> ref = match_template_reference<f32>(img, tpl.view(), m, MatchPath::Direct);
      const double tol = score_tolerance(ref, m, 1e-6);
      set_threads(1);
      const Image<f32> one = match_template<f32>(img, tpl.view(), m, MatchPath::Direct);
      set_threads(2);
      const Image<f32> two = match_template<f32>(img, tpl.view(), m, MatchPath::Direct);
      EXPECT_TRUE(vc::test::same_pixels<f32>(one.view(), two.view())) << int(m);
      EXPECT_LE(worst_difference(one, ref), tol) << "ch " << ch << " method " << int(m);
    }
  }
  set_threads(0);
}

// The f32 row kernels (four, one vector of positions, scalar tail) sum in the reference's
// order, a float at a time: out = out + t·I (or |I - t|) over j then i, no fused multiply-add.
// So CCorr and SAD on f32 equal that sum written out here, bit for bit, at widths reaching
// every loop of the kernel.
TEST(MatchTemplate, F32RowKernelsEqualOrderedSum) {
  for (Index w : {20, 61, 150}) {
    Image<f32> img = random_image<f32>(w, 19, 1, 60u + unsigned(w), 0.0, 1.0);
    Image<f32> tpl = cut(img, 3, 5, 7, 6);
    for (MatchMethod m : {MatchMethod::CCorr, MatchMethod::Sad}) {
      const Image<f32> s = match_template<f32>(img.view(), tpl.view(), m, MatchPath::Direct);
      for (Index y = 0; y < s.height(); ++y)
        for (Index x = 0; x < s.width(); ++x) {
          float sum = 0;
          for (Index j = 0; j < 6; ++j)
            for (Index i = 0; i < 7; ++i) {
              const float a = img.at(x + i, y + j), t = tpl.at(i, j);
              sum = sum + (m == MatchMethod::Sad ? std::abs(a - t) : t * a);
            }
          ASSERT_EQ(s.at(x, y), sum) << w << " " << x << " " << y << " " << int(m);
        }
    }
  }
}

// The FFT path per band of output rows (one tile row each, read straight from the image)
// against the general path (planes, an image-sized accumulator, integral tables): the same
// tiles give the same Σ T·I, so u8 scores are equal bit for bit (exact window sums); f32
// window sums are slid in double, within 1e-6 as F32BandedMatchesReference says. Several
// bands and tiles across, 1-3 channels, a sub-view, every method, 1 and 2 threads.
TEST(MatchTemplate, FftBandedEqualsReference) {
  for (int ch : {1, 3}) {
    Image<u8> big = random_image<u8>(211, 181, ch, 90u + unsigned(ch));
    ImageView<const u8> img = big.view().sub({3, 2, 203, 175});
    const Image<u8> tpl = cut(img, 40, 30, 33, 31);  // tile 128: bands of 98 rows
    Image<f32> bigf(211, 181, ch);
    convert<u8, f32>(big.view(), bigf.view(), 1.f / 255);
    ImageView<const f32> imgf = bigf.view().sub({3, 2, 203, 175});
    const Image<f32> tplf = cut(imgf, 40, 30, 33, 31);
    for (MatchMethod m : kOpenCvMethods) {
      const Image<f32> ref = match_template_reference<u8>(img, tpl.view(), m, MatchPath::Fft);
      const Image<f32> reff = match_template_reference<f32>(imgf, tplf.view(), m, MatchPath::Fft);
      const double tol = score_tolerance(reff, m, 1e-6);
      for (int t : {1, 2}) {
        set_threads(t);
        const Image<f32> fast = match_template<u8>(img, tpl.view(), m, MatchPath::Fft);
        EXPECT_TRUE(vc::test::same_pixels<f32>(ref.view(), fast.view()))
            << "ch " << ch << " method " << int(m) << " t " << t;
        const Image<f32> fastf = match_template<f32>(imgf, tplf.view(), m, MatchPath::Fft);
        EXPECT_LE(worst_difference(fastf, reff), tol) << "f32 ch " << ch << " method " << int(m);
      }
    }
  }
  set_threads(0);
}

// The FFT path (real 2D FFT in double) against the direct path (exact integers for u8):
// every method, 1-4 channels, odd image and template sizes, a sub-view with an inner stride,
// three tiles across and three bands down, every Highway target and 1 and 2 threads. The FFT's
// Σ T·I is within ~1e-12 relative of the exact sum, far below the f32 rounding of a score:
// 1e-6 of the largest |score| (plain) or 1e-6 absolute (normed, scores in [-1, 1]). Its
// kernels give equal bits on every target and its tiles are fixed, so the FFT scores are
// also equal bit for bit across targets and thread counts.
TEST(MatchTemplate, FftEqualsDirectEverywhere) {
  for (int ch : {1, 2, 3, 4}) {
    Image<u8> big = random_image<u8>(309, 301, ch, 100u + unsigned(ch));
    ImageView<const u8> img = big.view().sub({5, 3, 301, 297});  // tile 128: 3 × 3 tiles
    const Image<u8> tpl = cut(img, 60, 100, 35, 29);
    for (MatchMethod m : kOpenCvMethods) {
      const Image<f32> direct = match_template<u8>(img, tpl.view(), m, MatchPath::Direct);
      const double tol = score_tolerance(direct, m, 1e-6);
      const Image<f32> first = match_template<u8>(img, tpl.view(), m, MatchPath::Fft);
      vc::test::for_each_target([&] {
        for (int t : {1, 2}) {
          set_threads(t);
          const Image<f32> fft = match_template<u8>(img, tpl.view(), m, MatchPath::Fft);
          EXPECT_TRUE(vc::test::same_pixels<f32>(first.view(), fft.view()))
              << "ch " << ch << " method " << int(m) << " t " << t;
          EXPECT_LE(worst_difference(fft, direct), tol)
              << "ch " << ch << " method " << int(m) << " t " << t;
        }
      });
    }
  }
  set_threads(0);
}

// SAD per band of output rows (u8: 16-bit lanes, column chunks of at most 128; f32: the f32
// row kernel) against the general path (planes, image-sized accumulator): the same sums in
// the same order, so the same scores bit for bit, u8 and f32, 1-4 channels, odd widths, a
// sub-view with an inner stride, a template wider than one 128-column chunk, every Highway
// target, 1 and 2 threads.
TEST(MatchTemplate, SadBandedEqualsReference) {
  vc::test::for_each_target([] {
    for (int ch : {1, 2, 3, 4}) {
      Image<u8> big = random_image<u8>(181, 61, ch, 70u + unsigned(ch));
      ImageView<const u8> img = big.view().sub({3, 2, 173, 55});
      Image<f32> bigf = random_image<f32>(101, 47, ch, 80u + unsigned(ch), 0.0, 1.0);
      ImageView<const f32> imgf = bigf.view().sub({2, 1, 97, 43});
      for (auto [tw, th] : {std::pair{9, 7}, {133, 4}}) {
        const Image<u8> tpl = cut(img, 5, 20, tw, th);
        const Image<f32> r8 = match_template_reference<u8>(img, tpl.view(), MatchMethod::Sad);
        const Image<f32> tplf = cut(imgf, 3, 9, std::min<Index>(tw, 40), th);
        const Image<f32> rf = match_template_reference<f32>(imgf, tplf.view(), MatchMethod::Sad);
        for (int t : {1, 2}) {
          set_threads(t);
          const Image<f32> f8 = match_template<u8>(img, tpl.view(), MatchMethod::Sad);
          EXPECT_TRUE(vc::test::same_pixels<f32>(r8.view(), f8.view()))
              << "u8 ch " << ch << " tw " << tw << " t " << t;
          const Image<f32> ff = match_template<f32>(imgf, tplf.view(), MatchMethod::Sad);
          EXPECT_TRUE(vc::test::same_pixels<f32>(rf.view(), ff.view()))
              << "f32 ch " << ch << " tw " << tw << " t " << t;
        }
      }
    }
  });
  set_threads(0);
}

// SAD is Σ |I − T| over the window and the channels, exactly (integers): on every Highway
// target, at widths reaching the SIMD loop and its tail, and with a template wider than one
// 128-column chunk of the 16-bit kernel; the template's own place scores 0.
TEST(MatchTemplate, SadDefinition) {
  vc::test::for_each_target([] {
    for (int ch : {1, 3})
      for (auto [tw, th] : {std::pair{5, 6}, {140, 3}}) {
        Image<u8> img = random_image<u8>(230, 20, ch, 26);
        Image<u8> tpl = cut(img, 3, 4, tw, th);
        Image<f32> s = match_template<u8>(img.view(), tpl.view(), MatchMethod::Sad);
        for (Index y = 0; y < s.height(); ++y)
          for (Index x = 0; x < s.width(); ++x) {
            int sum = 0;
            for (Index j = 0; j < th; ++j)
              for (Index i = 0; i < tw; ++i)
                for (int c = 0; c < ch; ++c)
                  sum += std::abs(int(img.at(x + i, y + j, c)) - int(tpl.at(i, j, c)));
            ASSERT_EQ(s.at(x, y), float(sum)) << x << " " << y << " ch " << ch << " tw " << tw;
          }
        EXPECT_EQ(min_max_loc(s.view()).min.score, 0.f);
        EXPECT_EQ(min_max_loc(s.view()).min.x, 3);
        EXPECT_EQ(min_max_loc(s.view()).min.y, 4);
      }
  });
}

TEST(MatchTemplate, BestMatchesSuppressesNeighbours) {
  Image<f32> s = Image<f32>::zeros(20, 10);
  s.at(5, 5) = 10;
  s.at(6, 5) = 9;  // inside the suppression box of (5, 5)
  s.at(15, 2) = 8;
  const auto m = best_matches(s.view(), MatchMethod::CCorr, 3, 4, 4);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].x, 5);
  EXPECT_EQ(m[1].x, 15);
  EXPECT_EQ(m[1].score, 8);
  EXPECT_LT(m[2].score, 8);
}

TEST(MatchTemplate, BadArguments) {
  Image<u8> img(10, 10, 1), big(11, 3, 1), rgb(3, 3, 3);
  EXPECT_THROW(match_template<u8>(img.view(), big.view(), MatchMethod::SqDiff), vc::Error);
  EXPECT_THROW(match_template<u8>(img.view(), rgb.view(), MatchMethod::SqDiff), vc::Error);
  EXPECT_THROW(match_template<u8>(img.view(), ImageView<const u8>(), MatchMethod::SqDiff),
               vc::Error);
  EXPECT_FALSE(parse_match_method("nope").has_value());
  // A template wider than the FFT's largest tile (4096) on the FFT path: an error naming it,
  // before anything tile-sized is allocated.
  Image<u8> wide = Image<u8>::zeros(4200, 2), tpl_wide = Image<u8>::zeros(4097, 1);
  try {
    (void)match_template<u8>(wide.view(), tpl_wide.view(), MatchMethod::CCorr, MatchPath::Fft);
    ADD_FAILURE() << "no error";
  } catch (const vc::Error& e) {
    EXPECT_NE(std::string(e.what()).find("match_template"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("FFT"), std::string::npos) << e.what();
  }
}

TEST(Integral, EqualsOpenCV) {
  Image<u8> img = random_image<u8>(37, 23, 3, 27);
  const SumTable<std::int32_t> s = integral<std::int32_t, u8>(img.view());
  const SumTable<double> sq = integral_squared<u8>(img.view());
  cv::Mat cs, csq;
  cv::integral(as_mat(img), cs, csq, CV_32S, CV_64F);
  ASSERT_EQ(cs.cols, s.width);
  ASSERT_EQ(cs.rows, s.height);
  for (int y = 0; y < cs.rows; ++y)
    for (int x = 0; x < cs.cols; ++x)
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(s.at(x, y, c), cs.at<cv::Vec3i>(y, x)[c]);
        EXPECT_EQ(sq.at(x, y, c), csq.at<cv::Vec3d>(y, x)[c]);
      }
  Image<f32> f = random_image<f32>(20, 10, 1, 28, -1, 1);
  const SumTable<double> sf = integral<double, f32>(f.view());
  cv::integral(as_mat(f), cs, CV_64F);
  for (int y = 0; y < cs.rows; ++y)
    for (int x = 0; x < cs.cols; ++x) EXPECT_NEAR(sf.at(x, y), cs.at<double>(y, x), 1e-9);
}

}  // namespace
}  // namespace vc::imgproc
