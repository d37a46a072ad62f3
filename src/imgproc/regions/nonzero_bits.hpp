#pragma once
// The foreground mask of a row as bits: bit (x % 64) of bits[x / 64] is set when row[x] != 0,
// for x in [0, n); the bits past n in the last word are zero. SIMD (nonzero_bits_hwy.cpp,
// compare and mask extraction a vector at a time) and the scalar reference.
#include <cstdint>

#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

void nonzero_bits(const u8* row, Index n, std::uint64_t* bits);
void nonzero_bits_reference(const u8* row, Index n, std::uint64_t* bits);

}  // namespace vc::imgproc::detail
