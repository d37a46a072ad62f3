// libFuzzer target for GLUT events files (VC_GLUT_EVENTS, docs/glut.md): any bytes must
// either parse or throw vc::Error naming the line.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "vc/app/events_file.hpp"
#include "vc/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)vc::app::parse_events(std::string_view(reinterpret_cast<const char*>(data), size),
                                "fuzz.events");
  } catch (const vc::Error&) {
  }
  return 0;
}
