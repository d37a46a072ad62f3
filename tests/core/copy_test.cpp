// vc::copy: every element of the source lands at the same place in the destination, for views
// that are one contiguous block (copied whole, in chunks), strided sub-views, flipped views
// (negative stride) and other element types, at 1 and 2 threads; shapes must match.
#include <gtest/gtest.h>

#include <cstdint>

#include "vc/core/convert.hpp"
#include "vc/core/error.hpp"
#include "vc/core/parallel.hpp"

using namespace vc;

namespace {

template <class T>
Image<T> pattern(Index w, Index h, int c) {
  Image<T> img(w, h, c);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w * c; ++x) img.row(y)[x] = T((x * 7 + y * 13) % 251);
  return img;
}

template <class T, class VA, class VB>
void expect_same(const VA& a, const VB& b) {
  ASSERT_EQ(a.width(), b.width());
  ASSERT_EQ(a.height(), b.height());
  for (Index y = 0; y < a.height(); ++y)
    for (Index x = 0; x < a.row_elements(); ++x)
      ASSERT_EQ(a.row(y)[x], b.row(y)[x]) << "at element " << x << " of row " << y;
}

TEST(Copy, ContiguousStridedAndFlippedViews) {
  for (int threads : {1, 2}) {
    set_threads(threads);
    // 2048 × 1100 bytes: one block of rows, larger than one 1 MiB chunk, not a multiple of it.
    const Image<u8> big = pattern<u8>(2048, 1100, 1);
    ASSERT_EQ(big.cview().stride_bytes(), 2048);
    Image<u8> out(2048, 1100, 1);
    copy<u8>(big.cview(), out.view());
    expect_same<u8>(big.cview(), out.cview());
    // A sub-view: rows are not contiguous.
    const auto sub = big.cview().sub(Rect{3, 5, 1001, 777});
    Image<u8> out_sub(1001, 777, 1);
    copy<u8>(sub, out_sub.view());
    expect_same<u8>(sub, out_sub.cview());
    // Flipped source: negative stride.
    const Image<u16> rgb = pattern<u16>(333, 97, 3);
    Image<u16> flipped(333, 97, 3);
    copy<u16>(rgb.cview().flipped_vertically(), flipped.view());
    expect_same<u16>(rgb.cview().flipped_vertically(), flipped.cview());
    // Floats, one row.
    const Image<f32> row = pattern<f32>(4099, 1, 1);
    Image<f32> out_row(4099, 1, 1);
    copy<f32>(row.cview(), out_row.view());
    expect_same<f32>(row.cview(), out_row.cview());
  }
  set_threads(0);
}

TEST(Copy, MismatchedShapesAreRefused) {
  const Image<u8> a(10, 10, 1);
  Image<u8> b(10, 9, 1), c(10, 10, 3);
  EXPECT_THROW(copy<u8>(a.cview(), b.view()), Error);
  EXPECT_THROW(copy<u8>(a.cview(), c.view()), Error);
}

}  // namespace
