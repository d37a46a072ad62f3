// Camera files as JSON (camera_file.hpp).
#include "vc/calib/camera_file.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <span>

#include "vc/core/error.hpp"
#include "vc/io/image_io.hpp"

namespace vc::calib {

namespace {

using Json = nlohmann::json;
constexpr std::size_t kMaxCameraBytes = std::size_t(16) << 20;

class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}
  [[noreturn]] void fail(const std::string& path, const std::string& reason) const {
    throw Error(ErrorCode::BadFormat, "read_camera", file_,
                path.empty() ? reason : path + ": " + reason);
  }
  void expect_object(const Json& j, const std::string& path,
                     std::initializer_list<const char*> keys) const {
    if (!j.is_object()) fail(path, "expected an object");
    const std::set<std::string_view> known(keys.begin(), keys.end());
    for (const auto& [k, v] : j.items())
      if (!known.count(k)) fail(path.empty() ? k : path + "." + k, "unknown key");
  }
  double number(const Json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "must be finite");
    return v;
  }
  std::vector<double> numbers(const Json& j, const std::string& path) const {
    if (!j.is_array()) fail(path, "expected an array of numbers");
    if (j.size() > 64) fail(path, "too many numbers");
    std::vector<double> v;
    for (std::size_t i = 0; i < j.size(); ++i)
      v.push_back(number(j[i], path + "[" + std::to_string(i) + "]"));
    return v;
  }

 private:
  std::string file_;
};

}  // namespace

CameraFile parse_camera(std::string_view text, const std::string& name) {
  const Reader r(name);
  Json j;
  try {
    j = Json::parse(text.begin(), text.end());
  } catch (const Json::exception& e) {
    std::string what = e.what();
    if (const auto k = what.find("] "); k != std::string::npos) what = what.substr(k + 2);
    r.fail("", "not valid JSON: " + what);
  }
  r.expect_object(j, "", {"camera_matrix", "distortion", "image_size", "rms", "views"});
  for (const char* key : {"camera_matrix", "distortion", "image_size"})
    if (!j.contains(key)) r.fail("", std::string("missing key \"") + key + "\"");
  CameraFile f;
  const auto km = r.numbers(j["camera_matrix"], "camera_matrix");
  if (km.size() != 9) r.fail("camera_matrix", "expected 9 numbers, row by row");
  math::Mat3d k;
  for (int i = 0; i < 9; ++i) k(i / 3, i % 3) = km[std::size_t(i)];
  try {
    f.camera = Intrinsics::from_matrix(k, "read_camera");
  } catch (const Error&) {
    r.fail("camera_matrix", "must be [fx s cx; 0 fy cy; 0 0 1] with fx, fy > 0");
  }
  const auto d = r.numbers(j["distortion"], "distortion");
  if (d.size() != 0 && d.size() != 4 && d.size() != 5 && d.size() != 8 && d.size() != 12)
    r.fail("distortion", "expected 0, 4, 5, 8 or 12 coefficients (k1 k2 p1 p2 k3 ...)");
  f.distortion = Distortion(d, "read_camera");
  const auto s = r.numbers(j["image_size"], "image_size");
  if (s.size() != 2 || s[0] < 1 || s[1] < 1 || s[0] > 1e6 || s[1] > 1e6 ||
      s[0] != std::floor(s[0]) || s[1] != std::floor(s[1]))
    r.fail("image_size", "expected [width, height], whole numbers 1..1000000");
  f.image_size = {Index(s[0]), Index(s[1])};
  if (j.contains("rms")) {
    f.rms = r.number(j["rms"], "rms");
    if (*f.rms < 0) r.fail("rms", "must be >= 0");
  }
  if (j.contains("views")) {
    const Json& views = j["views"];
    if (!views.is_array()) r.fail("views", "expected an array");
    for (std::size_t i = 0; i < views.size(); ++i) {
      const std::string p = "views[" + std::to_string(i) + "]";
      const Json& v = views[i];
      r.expect_object(v, p, {"file", "found", "rms"});
      CameraView cv;
      if (v.contains("file")) {
        if (!v["file"].is_string()) r.fail(p + ".file", "expected a string");
        cv.file = v["file"].get<std::string>();
      }
      if (v.contains("found")) {
        if (!v["found"].is_boolean()) r.fail(p + ".found", "expected true or false");
        cv.found = v["found"].get<bool>();
      }
      if (v.contains("rms")) cv.rms = r.number(v["rms"], p + ".rms");
      f.views.push_back(cv);
    }
  }
  return f;
}

CameraFile read_camera(const std::string& path) {
  const std::vector<std::byte> bytes = io::read_file(path, kMaxCameraBytes);
  return parse_camera(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                      path);
}

std::string format_camera(const CameraFile& c) {
  // One key per line, the matrix row by row; %.17g keeps every bit of a double.
  auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  const math::Mat3d k = c.camera.matrix();
  std::string s = "{\n  \"camera_matrix\": [";
  for (int i = 0; i < 9; ++i) {
    s += num(k(i / 3, i % 3));
    if (i < 8) s += i % 3 == 2 ? ",\n                    " : ", ";
  }
  s += "],\n  \"distortion\": [";
  for (int i = 0; i < c.distortion.count(); ++i) s += (i ? ", " : "") + num(c.distortion[i]);
  s += "],\n  \"image_size\": [" + std::to_string(c.image_size.width) + ", " +
       std::to_string(c.image_size.height) + "]";
  if (c.rms) s += ",\n  \"rms\": " + num(*c.rms);
  if (!c.views.empty()) {
    s += ",\n  \"views\": [";
    for (std::size_t i = 0; i < c.views.size(); ++i) {
      const auto& v = c.views[i];
      s += (i ? ",\n            " : "") + std::string("{\"file\": ") + Json(v.file).dump() +
           ", \"found\": " + (v.found ? "true" : "false");
      if (v.rms) s += ", \"rms\": " + num(*v.rms);
      s += "}";
    }
    s += "]";
  }
  s += "\n}\n";
  return s;
}

void write_camera(const std::string& path, const CameraFile& c) {
  const std::string s = format_camera(c);
  io::write_file_atomic(path, std::as_bytes(std::span(s.data(), s.size())));
}

}  // namespace vc::calib
