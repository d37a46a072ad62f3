// libFuzzer target for the mesh readers: any bytes must either decode or throw vc::Error.
// Built once per format (VC_FUZZ_MESH = 0 OBJ, 1 PLY, 2 STL, 3 OFF, 4 MTL); see CMakeLists.txt.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vc/core/error.hpp"
#include "vc/io/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  try {
#if VC_FUZZ_MESH == 0
    (void)vc::io::decode_obj(std::string_view(reinterpret_cast<const char*>(data), size),
                             "fuzz.obj", "");
#elif VC_FUZZ_MESH == 1
    (void)vc::io::decode_ply(bytes, "fuzz.ply");
#elif VC_FUZZ_MESH == 2
    (void)vc::io::decode_stl(bytes, "fuzz.stl");
#elif VC_FUZZ_MESH == 3
    (void)vc::io::decode_off(std::string_view(reinterpret_cast<const char*>(data), size),
                             "fuzz.off");
#else
    std::vector<std::string> warnings;
    (void)vc::io::decode_mtl(std::string_view(reinterpret_cast<const char*>(data), size),
                             "fuzz.mtl", &warnings);
#endif
  } catch (const vc::Error&) {
  }
  return 0;
}
