// put_text and text_size against cv::putText and cv::getTextSize, and the box drawn for
// characters a font lacks.
#include <gtest/gtest.h>

#include <map>
#include <opencv2/imgproc.hpp>

#include "support/cv_mat_util.hpp"
#include "vc/core/error.hpp"
#include "vc/raster/text.hpp"

using namespace vc;
using namespace vc::raster;
using vc::test::as_mat;

namespace text_oracle {

// The characters of each face whose OpenCV glyph is not in Debian's Hershey data (found by
// comparing every Debian glyph with cv::putText; docs/raster.md). Plain and ComplexSmall are
// Hershey sets Debian does not ship at all.
const std::map<int, std::string> kNotInDebian = {
    {cv::FONT_HERSHEY_SIMPLEX, "#'@[\\]_{}"},
    {cv::FONT_HERSHEY_DUPLEX, "#%&<>@\\_{}"},
    {cv::FONT_HERSHEY_COMPLEX, "#\\_{}"},
    {cv::FONT_HERSHEY_TRIPLEX, "#%<>@\\_{}"},
    {cv::FONT_HERSHEY_SCRIPT_SIMPLEX, "#'@[\\]_{}"},
    {cv::FONT_HERSHEY_SCRIPT_COMPLEX, "%\\_{}"},
    {cv::FONT_HERSHEY_COMPLEX | cv::FONT_ITALIC, "%\\_{}"},
    {cv::FONT_HERSHEY_TRIPLEX | cv::FONT_ITALIC, "\"#%'/<>@\\_i{}"},
};

FontChoice hershey(int cv_face) {
  FontChoice f;
  f.hershey = {HersheyFace(cv_face & 15), (cv_face & cv::FONT_ITALIC) != 0};
  return f;
}

}  // namespace text_oracle

using namespace text_oracle;

TEST(TextOracle, EveryCharacterOfEveryFaceAsCvPutText) {
  int compared = 0;
  for (const auto& [face, missing] : kNotInDebian) {
    for (int c = 33; c < 127; ++c) {
      const std::string s(1, char(c));
      // Scale, thickness and line type vary with the character.
      const double scale = 0.6 + (c % 7) * 0.45;
      const int thickness = 1 + c % 3;
      const LineType type = c % 4 == 0 ? LineType::AntiAliased : LineType::Eight;
      auto ours = Image<u8>::zeros(90, 80, 3);
      cv::Mat theirs = cv::Mat::zeros(80, 90, CV_8UC3);
      put_text(ours.view(), s, {20, 55}, hershey(face), scale, {30, 200, 255}, thickness, type);
      cv::putText(theirs, s, {20, 55}, face, scale, {30, 200, 255}, thickness,
                  type == LineType::AntiAliased ? cv::LINE_AA : cv::LINE_8);
      const cv::Mat diff = as_mat(ours) != theirs;
      const bool same = cv::countNonZero(diff.reshape(1)) == 0;
      ASSERT_EQ(same, missing.find(char(c)) == std::string::npos)
          << "face " << face << " '" << char(c) << "'";
      compared += same;
    }
  }
  EXPECT_GT(compared, 650);
}

TEST(TextOracle, StringsAndTextSize) {
  const std::string text = "Hough: 42 lines, rho=1.5 (theta 0.017)";
  for (int face : {cv::FONT_HERSHEY_SIMPLEX, cv::FONT_HERSHEY_DUPLEX, cv::FONT_HERSHEY_COMPLEX,
                   cv::FONT_HERSHEY_TRIPLEX, cv::FONT_HERSHEY_SCRIPT_SIMPLEX,
                   cv::FONT_HERSHEY_SCRIPT_COMPLEX}) {
    for (const bool flip : {false, true}) {
      auto ours = Image<u8>::zeros(300, 60, 1);
      cv::Mat theirs = cv::Mat::zeros(60, 300, CV_8U);
      put_text(ours.view(), text, {-7, flip ? 10 : 45}, hershey(face), 0.55, {255}, 1,
               LineType::AntiAliased, flip);
      cv::putText(theirs, text, {-7, flip ? 10 : 45}, face, 0.55, 255, 1, cv::LINE_AA, flip);
      ASSERT_EQ(cv::countNonZero(as_mat(ours) != theirs), 0) << face << " flip " << flip;
    }
    for (const double scale : {0.4, 1.0, 2.7})
      for (const int t : {1, 2, 5}) {
        int base = 0;
        const cv::Size z = cv::getTextSize(text, face, scale, t, &base);
        const TextSize s = text_size(text, hershey(face), scale, t);
        EXPECT_EQ(s.width, z.width);
        EXPECT_EQ(s.height, z.height);
        EXPECT_EQ(s.baseline, base);
      }
  }
}

TEST(Text, MissingCharactersAreBoxes) {
  // Anything but printable ASCII (here UTF-8 'é', a control character, an invalid byte) is a
  // box one digit wide; the text around it is unchanged.
  const FontChoice simplex = hershey(cv::FONT_HERSHEY_SIMPLEX);
  const std::string odd = std::string("a") + "\xc3\xa9" + "\x01" + "\xff" + "b";
  auto img = Image<u8>::zeros(200, 40, 1);
  put_text(img.view(), odd, {5, 30}, simplex, 1.0, {255});
  const TextSize s = text_size(odd, simplex, 1.0);
  EXPECT_EQ(s.width, text_size("a000b", simplex, 1.0).width);
  auto ref = Image<u8>::zeros(200, 40, 1);
  put_text(ref.view(), "a", {5, 30}, simplex, 1.0, {255});
  const Index box_x = 5 + text_size("a", simplex, 1.0).width - 1;
  // The first box: a closed outline between the cap line and the baseline.
  int ink = 0;
  for (Index y = 0; y < 40; ++y)
    for (Index x = box_x; x < box_x + 20; ++x) ink += img.at(x, y) != 0;
  EXPECT_GT(ink, 40);
  EXPECT_EQ(img.at(box_x + 10, 30), 255);  // bottom edge on the baseline
  EXPECT_EQ(img.at(box_x + 10, 24), 0);    // hollow
  for (const bool bitmap : {true, false}) {
    FontChoice f = bitmap ? *font_by_name("helvetica-12") : simplex;
    auto m = Image<u8>::zeros(60, 30, 3);
    put_text(m.view(), "\xe2\x82\xac\x80", {2, 20}, f, 1.0, {9, 9, 9});  // never a crash
  }
}

TEST(Text, BitmapFontsAtIntegerScales) {
  const FontChoice f = *font_by_name("9x15");
  const BitmapFont font(BitmapFontId::Fixed9x15);
  for (const int k : {1, 3}) {
    auto img = Image<u8>::zeros(120, 60, 1);
    put_text(img.view(), "Ab", {4, 40}, f, k, {255});
    const auto g = *font.glyph(U'A');
    // Every ink pixel of 'A' is a k x k block at its place.
    for (int r = 0; r < g.height; ++r)
      for (int x = 0; x < g.width; ++x) {
        const Index px = 4 + (x - g.x_origin) * k;
        const Index py = 40 - (g.height - 1 - r - g.y_origin) * k - (k - 1);
        for (int d = 0; d < k; ++d) ASSERT_EQ(img.at(px + d, py + d) != 0, g.pixel(x, r));
      }
    EXPECT_EQ(text_size("Ab", f, k).width, 18 * k);
    EXPECT_EQ(text_size("Ab", f, k).height, font.ascent() * k);
    // Bottom-left origin mirrors the text about the baseline row (a missing glyph's box too).
    auto up = Image<u8>::zeros(120, 81, 1), down = Image<u8>::zeros(120, 81, 1);
    put_text(up.view(), "Ag\x01", {4, 40}, f, k, {255});
    put_text(down.view(), "Ag\x01", {4, 40}, f, k, {255}, 1, LineType::Eight, true);
    for (Index y = 0; y <= 80; ++y)
      for (Index x = 0; x < 120; ++x) ASSERT_EQ(down.at(x, y), up.at(x, 80 - y)) << x << "," << y;
  }
}

TEST(Text, FontNamesAndBadArguments) {
  for (const auto name : font_names()) EXPECT_TRUE(font_by_name(name)) << name;
  EXPECT_FALSE(font_by_name("comic-sans"));
  auto img = Image<u8>::zeros(8, 8, 1);
  const FontChoice f;
  EXPECT_THROW(put_text(img.view(), "x", {0, 0}, f, 0.0, {1}), Error);
  EXPECT_THROW(put_text(img.view(), "x", {0, 0}, f, std::nan(""), {1}), Error);
  EXPECT_THROW(put_text(img.view(), "x", {0, 0}, f, 1.0, {1}, 0), Error);
  EXPECT_THROW(text_size("x", f, -1.0), Error);
  // Far away and very long text costs nothing visible and never overflows.
  put_text(img.view(), std::string(20000, 'W'), {-kMaxCoord, kMaxCoord}, f, 1000, {1}, 9);
  put_text(img.view(), std::string(20000, 'W'), {0, 4}, f, 1000, {1}, 1);
}
