// libFuzzer target for scene files (JSON): any bytes must either parse or throw vc::Error.
// Mesh paths resolve against a folder that does not exist, so only the JSON reader and the
// built-in shapes are exercised, never the file system.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "vc/core/error.hpp"
#include "vc/scene/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)vc::scene::parse_scene(std::string_view(reinterpret_cast<const char*>(data), size),
                                 "fuzz.json", "/nonexistent-fuzz-dir");
  } catch (const vc::Error&) {
  }
  return 0;
}
