#pragma once
// PNG row filters for the encoder (PNG spec. 2nd ed., section 9): each filtered byte is the
// raw byte minus a prediction from its left neighbour a (bpp bytes back), the byte above b
// and the byte above-left c (0 outside the image), modulo 256:
//   0 None  x        1 Sub  x - a        2 Up  x - b
//   3 Average  x - floor((a + b) / 2)    4 Paeth  x - paeth(a, b, c)
// Adaptive choice (libpng's heuristic, the spec's recommendation for true-colour images): per
// row the filter whose bytes, read as signed, have the least sum of absolute values; ties go
// to the lower filter type. Private to vc::io.
#include <cstddef>
#include <cstdint>

namespace vc::io::detail {

// One filter for every row (the values are the filter types), or the adaptive choice.
enum class PngFilterChoice { None = 0, Sub = 1, Up = 2, Average = 3, Paeth = 4, Adaptive = 5 };

// Filters one row: raw and prev (the row above, or all zeros for the first row) of n bytes,
// each with bpp (1..8) readable bytes before them that hold zeros; writes the filter type
// and then the n filtered bytes to out (n + 1 bytes).
void filter_png_row(const std::uint8_t* raw, const std::uint8_t* prev, std::size_t n, int bpp,
                    PngFilterChoice choice, std::uint8_t* out);

// The scalar reference of filter_png_row: the filters and the choice as defined above, one
// byte at a time. The fast path (png_filter_hwy.cpp) is tested against it bit for bit.
void filter_png_row_reference(const std::uint8_t* raw, const std::uint8_t* prev, std::size_t n,
                              int bpp, PngFilterChoice choice, std::uint8_t* out);

}  // namespace vc::io::detail
