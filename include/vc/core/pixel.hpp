#pragma once
// Pixel element types and the depth tag used where a type is only known at run time
// (file I/O, the CLI). Kernels are templates over the element type, never switch on Depth.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>

namespace vc {

using u8 = std::uint8_t;
using u16 = std::uint16_t;
using s16 = std::int16_t;
// 32-bit signed: label images (connected components, distance-transform labels), the
// element type OpenCV calls CV_32S. Not a file depth: AnyImage holds u8, u16, s16 and f32.
using s32 = std::int32_t;
using f32 = float;

// Signed sizes and coordinates: border handling and flipped views need negative values.
using Index = std::ptrdiff_t;

enum class Depth { U8, U16, S16, F32, S32 };

template <class T>
concept PixelType = std::is_same_v<std::remove_const_t<T>, u8> ||
                    std::is_same_v<std::remove_const_t<T>, u16> ||
                    std::is_same_v<std::remove_const_t<T>, s16> ||
                    std::is_same_v<std::remove_const_t<T>, s32> ||
                    std::is_same_v<std::remove_const_t<T>, f32>;

template <PixelType T>
constexpr Depth depth_of() {
  using U = std::remove_const_t<T>;
  if constexpr (std::is_same_v<U, u8>) return Depth::U8;
  else if constexpr (std::is_same_v<U, u16>) return Depth::U16;
  else if constexpr (std::is_same_v<U, s16>) return Depth::S16;
  else if constexpr (std::is_same_v<U, s32>) return Depth::S32;
  else return Depth::F32;
}

constexpr std::size_t depth_bytes(Depth d) {
  return d == Depth::U8 ? 1 : d == Depth::F32 || d == Depth::S32 ? 4 : 2;
}
constexpr int depth_bits(Depth d) { return int(depth_bytes(d)) * 8; }
std::string_view to_string(Depth d);

// The full-scale value of an integer type (255, 65535, 32767, 2^31 - 1) and 1 for f32.
template <PixelType T>
constexpr double full_scale() {
  using U = std::remove_const_t<T>;
  if constexpr (std::is_same_v<U, f32>) return 1.0;
  else return double(std::numeric_limits<U>::max());
}

}  // namespace vc

#include <limits>
