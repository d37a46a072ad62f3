// libFuzzer target for the study codecs' streams (viscomp compress --decode): any bytes must
// decode or throw vc::Error within the output limit, and what decodes must code and decode
// back to the same bytes by its method.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "vc/core/error.hpp"
#include "vc/io/compression/study_stream.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace cz = vc::io::compression;
  try {
    const cz::StudyStream s = cz::read_study_stream({data, size}, std::size_t(1) << 24);
    if (cz::decode(s.method, cz::encode(s.method, s.bytes)) != s.bytes) std::abort();
  } catch (const vc::Error&) {
  }
  return 0;
}
