#include "vc/core/limits.hpp"

#include <string>

#include "vc/core/error.hpp"

namespace vc {

std::size_t checked_image_bytes(std::string_view op, std::string_view subject, Index width,
                                Index height, int channels, std::size_t elem_bytes,
                                std::size_t limit_bytes) {
  if (width < 0 || height < 0)
    throw Error(ErrorCode::InvalidArgument, op, subject,
                "negative image size " + std::to_string(width) + "x" + std::to_string(height));
  if (channels < 1 || channels > 4)
    throw Error(ErrorCode::InvalidArgument, op, subject,
                "channel count " + std::to_string(channels) + " is not in 1..4");
  const auto w = static_cast<unsigned long long>(width);
  const auto h = static_cast<unsigned long long>(height);
  unsigned long long row = 0, total = 0;
  if (__builtin_mul_overflow(w, static_cast<unsigned long long>(channels) * elem_bytes, &row) ||
      __builtin_add_overflow(row, 63ull, &row) ||
      __builtin_mul_overflow(row / 64 * 64, h, &total) || total > limit_bytes ||
      total > static_cast<unsigned long long>(std::numeric_limits<Index>::max()))
    throw Error(ErrorCode::LimitExceeded, op, subject,
                "image of " + std::to_string(width) + "x" + std::to_string(height) + "x" +
                    std::to_string(channels) + " elements of " + std::to_string(elem_bytes) +
                    " bytes exceeds the limit of " + std::to_string(limit_bytes) + " bytes");
  return static_cast<std::size_t>(total);
}

}  // namespace vc
