// libFuzzer target for camera files (JSON): any bytes must either parse or throw vc::Error,
// and what parses must format and parse back to the same camera.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "vc/calib/camera_file.hpp"
#include "vc/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto c = vc::calib::parse_camera(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
    const auto back = vc::calib::parse_camera(vc::calib::format_camera(c), "fuzz.json");
    if (!(back.camera == c.camera) || !(back.distortion == c.distortion)) std::abort();
  } catch (const vc::Error&) {
  }
  return 0;
}
