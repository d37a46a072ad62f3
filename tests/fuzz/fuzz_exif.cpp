// libFuzzer entry point for EXIF blocks: parse_exif on the bytes as they are (with or without
// the "Exif\0\0" header), which runs libexif's parser and our reading of the camera, exposure
// and GPS tags. vc::Error is the expected answer to a block without a TIFF header; anything
// else (a crash, an ASan report, another exception, a hang) is a finding.

#include <cstdint>
#include <cstdlib>
#include <span>

#include "vc/io/exif.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  try {
    const vc::io::Exif e = vc::io::parse_exif(bytes, "fuzz");
    if (e.orientation < 1 || e.orientation > 8) std::abort();
  } catch (const vc::Error&) {
  }
  return 0;
}
