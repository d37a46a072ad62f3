// nonzero_bits (see nonzero_bits.hpp): a vector of bytes compared with zero, its mask bits
// stored straight into the words (x86 is little-endian: byte k of a word holds bits 8k..8k+7).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "regions/nonzero_bits_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <cstring>

#include "regions/nonzero_bits.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void NonzeroBits(const u8* HWY_RESTRICT row, Index n, std::uint64_t* HWY_RESTRICT bits) {
  const hn::ScalableTag<std::uint8_t> d;
  const Index L = Index(hn::Lanes(d));
  const Index words = (n + 63) / 64;
  std::memset(bits, 0, std::size_t(words) * 8);
  Index x = 0;
  if (L >= 8 && 64 % L == 0) {
    auto* out = reinterpret_cast<std::uint8_t*>(bits);
    const auto zero = hn::Zero(d);
    for (; x + L <= n; x += L)
      hn::StoreMaskBits(d, hn::Ne(hn::LoadU(d, row + x), zero), out + x / 8);
  }
  for (; x < n; ++x)
    if (row[x]) bits[x / 64] |= std::uint64_t(1) << (x % 64);
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(NonzeroBits);
void nonzero_bits(const u8* row, Index n, std::uint64_t* bits) {
  HWY_DYNAMIC_DISPATCH(NonzeroBits)(row, n, bits);
}
void nonzero_bits_reference(const u8* row, Index n, std::uint64_t* bits) {
  for (Index k = 0; k < (n + 63) / 64; ++k) bits[k] = 0;
  for (Index x = 0; x < n; ++x)
    if (row[x]) bits[x / 64] |= std::uint64_t(1) << (x % 64);
}
}  // namespace vc::imgproc::detail
#endif
