// libFuzzer target for structuring-element text (viscomp morph --shape FILE): any bytes must
// either parse into an element within the size limit or throw vc::Error.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "vc/core/error.hpp"
#include "vc/imgproc/structuring_element.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const vc::imgproc::StructuringElement se = vc::imgproc::parse_structuring_element(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.txt");
    if (se.width < 1 || se.height < 1 || se.width > vc::imgproc::kMaxElementSize ||
        se.height > vc::imgproc::kMaxElementSize ||
        se.values.size() != std::size_t(se.width * se.height) || se.anchor.x < 0 ||
        se.anchor.y < 0 || se.anchor.x >= se.width || se.anchor.y >= se.height)
      std::abort();
    (void)vc::imgproc::to_string(se);
  } catch (const vc::Error&) {
  }
  return 0;
}
