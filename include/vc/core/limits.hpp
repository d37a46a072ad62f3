#pragma once
// Overflow-checked size arithmetic before every allocation, and the allocation limit
// that decoders check a file's claimed size against (default 1 GiB).

#include <cstddef>
#include <string_view>

#include "vc/core/pixel.hpp"

namespace vc {

inline constexpr std::size_t kDefaultImageLimitBytes = std::size_t(1) << 30;

// Bytes of a width × height × channels image of elem_bytes elements, rows padded to 64.
// Throws InvalidArgument for negative sizes or bad channel counts, LimitExceeded when the
// product overflows or exceeds limit_bytes. `op` and `subject` name the caller for the message.
std::size_t checked_image_bytes(std::string_view op, std::string_view subject, Index width,
                                Index height, int channels, std::size_t elem_bytes,
                                std::size_t limit_bytes = std::size_t(-1));

// The padded row pitch in bytes: width × channels × elem_bytes rounded up to 64.
constexpr Index padded_stride(Index width, int channels, std::size_t elem_bytes) {
  const Index row = width * channels * Index(elem_bytes);
  return (row + 63) / 64 * 64;
}

}  // namespace vc
