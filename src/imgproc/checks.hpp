#pragma once
// Named validation helpers shared by the imgproc entry points (libvips' vips_check_*): each
// throws vc::Error (InvalidArgument) naming the operation and the argument.
#include <cmath>
#include <string>
#include <string_view>

#include "vc/core/error.hpp"
#include "vc/core/image.hpp"

namespace vc::imgproc::detail {

template <class V>
void check_not_empty(std::string_view op, const V& v, std::string_view arg = "src") {
  check_arg(!v.empty(), op, arg, "image is empty");
}

template <class V>
void check_channels(std::string_view op, const V& v, int lo, int hi, std::string_view arg = "src") {
  if (v.channels() < lo || v.channels() > hi) {
    std::string why = "has " + std::to_string(v.channels()) + " channels, needs ";
    why += lo == hi ? std::to_string(lo) : std::to_string(lo) + ".." + std::to_string(hi);
    throw_invalid(op, arg, why);
  }
}

inline void check_finite(std::string_view op, std::string_view arg, double v) {
  check_arg(std::isfinite(v), op, arg, "must be a finite number");
}

// dst must have the size of src and `channels` channels.
template <class S, class D>
void check_dst(std::string_view op, const S& src, const D& dst, int channels) {
  check_arg(dst.width() == src.width() && dst.height() == src.height() &&
                dst.channels() == channels && !dst.empty(),
            op, "dst",
            "must have the size of the source and " + std::to_string(channels) + " channel(s)");
}

}  // namespace vc::imgproc::detail
