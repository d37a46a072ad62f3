// Colour conversions against cv::cvtColor (its RGB codes: the same numbers as its BGR codes
// with the channels swapped), the parallel path against the scalar reference, round trips.
#include "vc/imgproc/colour.hpp"

#include <opencv2/imgproc.hpp>

#include "imgproc1_util.hpp"
#include "vc/core/error.hpp"
#include "vc/imgproc/channels.hpp"
#include "vc/imgproc/composite.hpp"

using namespace vc;
using namespace vc::imgproc;
using vc::test1::as_mat;
using vc::test1::random_image;

namespace {
struct Pair {
  ColourSpace space;
  int to_code, from_code;
};
constexpr Pair kPairs[] = {
    {ColourSpace::Grey, cv::COLOR_RGB2GRAY, cv::COLOR_GRAY2RGB},
    {ColourSpace::Hsv, cv::COLOR_RGB2HSV, cv::COLOR_HSV2RGB},
    {ColourSpace::Hls, cv::COLOR_RGB2HLS, cv::COLOR_HLS2RGB},
    {ColourSpace::YCrCb, cv::COLOR_RGB2YCrCb, cv::COLOR_YCrCb2RGB},
    {ColourSpace::Xyz, cv::COLOR_RGB2XYZ, cv::COLOR_XYZ2RGB},
    {ColourSpace::Lab, cv::COLOR_RGB2Lab, cv::COLOR_Lab2RGB},
};

// Every 8-bit RGB triple with a stride, plus random ones: 64^3 covers all hue sectors.
Image<u8> colour_cube() {
  Image<u8> img(512, 512 + 64, 3);
  for (int i = 0; i < 512 * 512; ++i) {
    const int r = (i >> 12) & 63, g = (i >> 6) & 63, b = i & 63;
    u8* p = &img.at(i % 512, i / 512);
    p[0] = u8(r * 4 + (r >> 4)), p[1] = u8(g * 4 + (g >> 4)), p[2] = u8(b * 4 + (b >> 4));
  }
  auto noise = random_image<u8>(512, 64, 3, 41);
  for (Index y = 0; y < 64; ++y) std::copy_n(noise.row(y), 512 * 3, img.row(512 + y));
  return img;
}
}  // namespace

TEST(Colour, U8ForwardEqualsCvtColor) {
  auto src = colour_cube();
  for (auto p : kPairs) {
    auto ours = convert_colour<u8>(src.cview(), ColourSpace::Rgb, p.space);
    cv::Mat theirs;
    cv::cvtColor(as_mat(src), theirs, p.to_code);
    auto d = vc::test1::diff(as_mat(ours), theirs);
    const double n = double(src.width() * src.height());
    if (p.space == ColourSpace::Lab) {
      // OpenCV 4.6 computes u8 RGB->Lab by interpolating a 33^3 table of fixed-point Lab
      // values; ours is the exact CIE formula, rounded. OpenCV's table error reaches 2 levels
      // on a few colours (Lab is checked against published CIE values below).
      EXPECT_LE(d.max, 2) << "lab";
      EXPECT_LT(d.count, 0.15 * n * 3) << "lab";  // about 9 % of the values differ by one
    } else if (p.space == ColourSpace::Hls) {
      // Hues that land exactly on x.5 in float: OpenCV's vector code computes h with another
      // operation order, so its float result falls on the other side of the half (checked
      // over all 2^24 colours: 5455 of them differ by one in H, none in L or S).
      EXPECT_LE(d.max, 1) << "hls";
      EXPECT_LT(d.count, 1e-3 * n) << "hls";
    } else {
      EXPECT_EQ(d.max, 0) << to_string(p.space) << " differing " << d.count;
    }
  }
}

TEST(Colour, U8InverseEqualsCvtColor) {
  auto src = random_image<u8>(512, 300, 3, 42);
  for (auto p : kPairs) {
    if (p.space == ColourSpace::Grey) continue;
    auto ours = convert_colour<u8>(src.cview(), p.space, ColourSpace::Rgb);
    cv::Mat theirs;
    cv::cvtColor(as_mat(src), theirs, p.from_code);
    auto d = vc::test1::diff(as_mat(ours), theirs);
    if (p.space == ColourSpace::Lab) {
      // OpenCV's u8 Lab->RGB uses tabled inverse gamma and cube; ours the exact formula.
      EXPECT_LE(d.max, 2) << "lab";
    } else if (p.space == ColourSpace::Hsv) {
      // OpenCV's u8 HSV->RGB has a vector body and a scalar tail that round differently
      // (HSV (0, 1, 1) gives RGB (1, 0, 0) inside a long row and (1, 1, 1) as a lone pixel),
      // so no single formula equals both; ours is the float formula rounded to nearest.
      EXPECT_LE(d.max, 1) << "hsv";
    } else {
      EXPECT_EQ(d.max, 0) << to_string(p.space) << " differing " << d.count;
    }
  }
  auto g = random_image<u8>(100, 50, 1, 43);
  cv::Mat tg;
  cv::cvtColor(as_mat(g), tg, cv::COLOR_GRAY2RGB);
  EXPECT_EQ(cv::norm(as_mat(grey_to_rgb<u8>(g.cview())), tg, cv::NORM_INF), 0);
}

TEST(Colour, F32EqualsCvtColorWithin1e4) {
  auto src = random_image<f32>(400, 200, 3, 44);
  for (auto p : kPairs) {
    auto ours = convert_colour<f32>(src.cview(), ColourSpace::Rgb, p.space);
    cv::Mat theirs;
    cv::cvtColor(as_mat(src), theirs, p.to_code);
    auto d = vc::test1::diff(as_mat(ours), theirs);
    // Relative to the channel's range: H is 0..360 and L 0..100, where float rounding of
    // intermediates is about 1e-5 of the value.
    // H is 0..360, where float rounding of intermediates is about 1e-6 of the value. OpenCV
    // 4.6 computes f32 RGB->Lab from the same interpolated fixed-point table as u8 (e.g. red
    // gives a = 80.09375, a multiple of 1/32, where the CIE value is 80.0925); its error
    // against the formula reaches 0.61, so Lab is compared at 0.65 here and held to
    // published CIE values in LabMatchesPublishedValues.
    const double tol = p.space == ColourSpace::Hsv || p.space == ColourSpace::Hls ? 360e-6
                       : p.space == ColourSpace::Lab                              ? 0.65
                                                                                  : 1e-4;
    EXPECT_LE(d.max, tol) << to_string(p.space);
    if (p.space == ColourSpace::Grey) continue;
    // And back, from OpenCV's own output.
    Image<f32> back_src = vc::test1::from_mat<f32>(theirs);
    auto back = convert_colour<f32>(back_src.cview(), p.space, ColourSpace::Rgb);
    cv::Mat tback;
    cv::cvtColor(theirs, tback, p.from_code);
    EXPECT_LE(vc::test1::diff(as_mat(back), tback).max, 1e-4) << to_string(p.space) << " inverse";
  }
}

TEST(Colour, LabMatchesPublishedValues) {
  // sRGB primaries and white in CIE L*a*b* (D65), as tabulated by B. Lindbloom; the white
  // point here is OpenCV's (0.950456, 1, 1.088754), which moves a and b by < 0.01.
  const float rgb[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  const double lab[4][3] = {{53.2408, 80.0925, 67.2032},
                            {87.7347, -86.1827, 83.1793},
                            {32.2970, 79.1875, -107.8602},
                            {100, 0, 0}};
  Image<f32> img(4, 1, 3);
  for (int i = 0; i < 4; ++i) std::copy_n(rgb[i], 3, &img.at(i, 0));
  auto out = convert_colour<f32>(img.cview(), ColourSpace::Rgb, ColourSpace::Lab);
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(out.at(i, 0, k), lab[i][k], 0.01) << i << "," << k;
  auto back = convert_colour<f32>(out.cview(), ColourSpace::Lab, ColourSpace::Rgb);
  for (int i = 0; i < 4; ++i)
    // The CIE constants 0.008856, 7.787 and 903.3 are rounded and not exactly each other's
    // inverse at the knee, so the round trip is exact only to about 1e-5.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(back.at(i, 0, k), rgb[i][k], 1e-4);
}

TEST(Colour, U16GreyYCrCbXyzEqualCvtColor) {
  auto src = random_image<u16>(300, 100, 3, 45);
  const std::pair<ColourSpace, int> codes[] = {{ColourSpace::Grey, cv::COLOR_RGB2GRAY},
                                               {ColourSpace::YCrCb, cv::COLOR_RGB2YCrCb},
                                               {ColourSpace::Xyz, cv::COLOR_RGB2XYZ}};
  for (auto [space, code] : codes) {
    auto ours = convert_colour<u16>(src.cview(), ColourSpace::Rgb, space);
    cv::Mat theirs;
    cv::cvtColor(as_mat(src), theirs, code);
    EXPECT_EQ(vc::test1::diff(as_mat(ours), theirs).max, 0) << to_string(space);
  }
  EXPECT_THROW(convert_colour<u16>(src.cview(), ColourSpace::Rgb, ColourSpace::Hsv), Error);
}

TEST(Colour, RgbaInputIgnoresAlphaAndParallelMatchesReference) {
  auto src = random_image<u8>(333, 120, 4, 46);
  for (auto p : kPairs) {
    auto fast = convert_colour<u8>(src.cview(), ColourSpace::Rgb, p.space);
    Image<u8> ref(333, 120, p.space == ColourSpace::Grey ? 1 : 3);
    convert_colour_reference<u8>(src.cview(), ref.view(), ColourSpace::Rgb, p.space);
    EXPECT_EQ(cv::norm(as_mat(fast), as_mat(ref), cv::NORM_INF), 0) << to_string(p.space);
  }
  cv::Mat theirs;
  cv::cvtColor(as_mat(src), theirs, cv::COLOR_RGBA2GRAY);
  EXPECT_EQ(cv::norm(as_mat(rgb_to_grey<u8>(src.cview())), theirs, cv::NORM_INF), 0);
}

TEST(Colour, BadInputThrows) {
  auto g = random_image<u8>(8, 8, 1, 1);
  auto c = random_image<u8>(8, 8, 3, 1);
  EXPECT_THROW(convert_colour<u8>(g.cview(), ColourSpace::Rgb, ColourSpace::Hsv), Error);
  EXPECT_THROW(convert_colour<u8>(c.cview(), ColourSpace::Hsv, ColourSpace::Lab), Error);
  EXPECT_THROW(convert_colour<u8>(ImageView<const u8>(), ColourSpace::Rgb, ColourSpace::Grey),
               Error);
  EXPECT_FALSE(parse_colour_space("cmyk"));
}

TEST(Channels, SplitMergeExtractAndCompose) {
  auto a = random_image<u8>(50, 30, 3, 47);
  auto planes = split_channels<u8>(a.cview());
  ASSERT_EQ(planes.size(), 3u);
  std::vector<cv::Mat> cvp;
  cv::split(as_mat(a), cvp);
  for (int c = 0; c < 3; ++c)
    EXPECT_EQ(cv::norm(as_mat(planes[std::size_t(c)]), cvp[std::size_t(c)], cv::NORM_INF), 0);
  std::vector<ImageView<const u8>> views;
  for (auto& p : planes) views.push_back(p.cview());
  auto m = merge_channels<u8>(std::span<const ImageView<const u8>>(views));
  EXPECT_EQ(cv::norm(as_mat(m), as_mat(a), cv::NORM_INF), 0);
  auto g = extract_channel<u8>(a.cview(), 1);
  EXPECT_EQ(g.at(7, 9), a.at(7, 9, 1));
  EXPECT_THROW(extract_channel<u8>(a.cview(), 3), Error);

  Image<u8> fg(2, 1, 4), bg(2, 1, 3);
  const u8 f[8] = {255, 0, 0, 255, 0, 0, 255, 64};
  std::copy_n(f, 8, fg.row(0));
  std::fill_n(bg.row(0), 6, u8(100));
  Image<u8> o(2, 1, 3);
  composite<u8>(fg.cview(), bg.cview(), o.view(), CompositeOp::Over);
  EXPECT_EQ(o.at(0, 0, 0), 255);  // opaque red
  EXPECT_EQ(o.at(0, 0, 1), 0);
  // a = 64/255: blue 255 a + 100 (1 - a) = 138.9 -> 139; others 100 (1 - a) = 74.9 -> 75.
  EXPECT_EQ(o.at(1, 0, 2), 139);
  EXPECT_EQ(o.at(1, 0, 0), 75);
}
