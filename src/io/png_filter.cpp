// PNG row filters (png_filter.hpp): the scalar reference.
#include "png_filter.hpp"

#include <cstdlib>

namespace vc::io::detail {
namespace {

std::uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return std::uint8_t(a);
  return std::uint8_t(pb <= pc ? b : c);
}

// Filter f's byte i of the row.
std::uint8_t filtered(int f, const std::uint8_t* raw, const std::uint8_t* prev, std::size_t i,
                      int bpp) {
  const int x = raw[i], a = raw[std::ptrdiff_t(i) - bpp], b = prev[i],
            c = prev[std::ptrdiff_t(i) - bpp];
  switch (f) {
    case 1:
      return std::uint8_t(x - a);
    case 2:
      return std::uint8_t(x - b);
    case 3:
      return std::uint8_t(x - (a + b) / 2);
    case 4:
      return std::uint8_t(x - paeth(a, b, c));
    default:
      return std::uint8_t(x);
  }
}

}  // namespace

void filter_png_row_reference(const std::uint8_t* raw, const std::uint8_t* prev, std::size_t n,
                              int bpp, PngFilterChoice choice, std::uint8_t* out) {
  int best = choice == PngFilterChoice::Adaptive ? 0 : int(choice);
  if (choice == PngFilterChoice::Adaptive) {
    long long best_sum = -1;
    for (int f = 0; f < 5; ++f) {
      long long sum = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const int v = filtered(f, raw, prev, i, bpp);
        sum += v < 128 ? v : 256 - v;  // |v| of the byte read as signed
      }
      if (best_sum < 0 || sum < best_sum) best_sum = sum, best = f;
    }
  }
  out[0] = std::uint8_t(best);
  for (std::size_t i = 0; i < n; ++i) out[i + 1] = filtered(best, raw, prev, i, bpp);
}

}  // namespace vc::io::detail
