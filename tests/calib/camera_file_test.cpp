// Camera files: round trip, and every malformed file a vc::Error naming the key.
#include "vc/calib/camera_file.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "vc/core/error.hpp"

using namespace vc;
using namespace vc::calib;

TEST(CameraFile, RoundTripsEveryBit) {
  CameraFile c;
  c.camera = {612.4000000000001, 608.9, 322.7, 236.1, 0.001};
  c.distortion = Distortion{-0.28, 0.11, 0.0012, -0.0007, -0.021 + 1e-17};
  c.image_size = {640, 480};
  c.rms = 0.1234567890123;
  c.views = {{"a \"quoted\".png", true, 0.2}, {"b.png", false, std::nullopt}};
  const CameraFile back = parse_camera(format_camera(c), "t.json");
  EXPECT_EQ(back.camera, c.camera);
  EXPECT_EQ(back.distortion, c.distortion);
  EXPECT_EQ(back.image_size, c.image_size);
  EXPECT_EQ(back.rms, c.rms);
  ASSERT_EQ(back.views.size(), 2u);
  EXPECT_EQ(back.views[0].file, "a \"quoted\".png");
  EXPECT_TRUE(back.views[0].found);
  EXPECT_EQ(back.views[0].rms, 0.2);
  EXPECT_FALSE(back.views[1].found);
  EXPECT_FALSE(back.views[1].rms);
}

TEST(CameraFile, BadFilesNameTheProblem) {
  const std::string k = R"("camera_matrix": [500, 0, 320, 0, 500, 240, 0, 0, 1])";
  const std::string d = R"("distortion": [-0.1, 0.01, 0, 0, 0])";
  const std::string s = R"("image_size": [640, 480])";
  EXPECT_NO_THROW(parse_camera("{" + k + "," + d + "," + s + "}", "ok.json"));
  const std::pair<std::string, std::string> bad[] = {
      {"{", "not valid JSON"},
      {"[]", "expected an object"},
      {"{" + d + "," + s + "}", "camera_matrix"},
      {"{" + k + "," + s + "}", "distortion"},
      {"{" + k + "," + d + "}", "image_size"},
      {"{" + k + "," + d + "," + s + R"(, "extra": 1})", "unknown key"},
      {R"({"camera_matrix": [500, 0, 320, 0, 500, 240, 0, 0], )" + d + "," + s + "}", "9 numbers"},
      {R"({"camera_matrix": [500, 0, 320, 0, -5, 240, 0, 0, 1], )" + d + "," + s + "}",
       "camera_matrix"},
      {R"({"camera_matrix": [500, 0, 320, 1, 500, 240, 0, 0, 1], )" + d + "," + s + "}",
       "camera_matrix"},
      {"{" + k + R"(, "distortion": [1, 2, 3], )" + s + "}", "distortion"},
      {"{" + k + R"(, "distortion": [1, "x", 3, 4], )" + s + "}", "distortion[1]"},
      {"{" + k + "," + d + R"(, "image_size": [640.5, 480]})", "image_size"},
      {"{" + k + "," + d + R"(, "image_size": [0, 480]})", "image_size"},
      {"{" + k + "," + d + "," + s + R"(, "rms": -1})", "rms"},
      {"{" + k + "," + d + "," + s + R"(, "views": [{"file": 3}]})", "views[0].file"},
      {R"({"camera_matrix": [1e999, 0, 320, 0, 500, 240, 0, 0, 1], )" + d + "," + s + "}", "JSON"},
  };
  for (const auto& [text, word] : bad) {
    try {
      parse_camera(text, "bad.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::BadFormat) << text;
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    }
  }
}
