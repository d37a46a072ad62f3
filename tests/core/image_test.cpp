#include <gtest/gtest.h>

#include "vc/core/any_image.hpp"
#include "vc/core/border.hpp"
#include "vc/core/convert.hpp"
#include "vc/core/image.hpp"

using namespace vc;

TEST(Image, RowsArePaddedAndAligned) {
  Image<u8> img(13, 7, 3);
  EXPECT_EQ(img.width(), 13);
  EXPECT_EQ(img.height(), 7);
  EXPECT_EQ(img.channels(), 3);
  EXPECT_EQ(img.stride_bytes(), 64);
  for (Index y = 0; y < img.height(); ++y)
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(img.row(y)) % 64, 0u);
  Image<f32> f(17, 2, 4);  // 17*4*4 = 272 bytes -> 320
  EXPECT_EQ(f.stride_bytes(), 320);
}

TEST(Image, ZerosCloneAndMove) {
  auto a = Image<u16>::zeros(5, 4, 2);
  a.at(3, 2, 1) = 700;
  Image<u16> b = a.clone();
  EXPECT_EQ(b.at(3, 2, 1), 700);
  EXPECT_EQ(b.at(0, 0, 0), 0);
  Image<u16> c = std::move(a);
  EXPECT_EQ(c.at(3, 2, 1), 700);
  EXPECT_TRUE(a.empty());
}

TEST(Image, SubViewAndFlip) {
  Image<u8> img(4, 3, 1);
  for (Index y = 0; y < 3; ++y)
    for (Index x = 0; x < 4; ++x) img.at(x, y) = u8(10 * y + x);
  auto v = img.view().sub({1, 1, 2, 2});
  EXPECT_EQ(v.at(0, 0), 11);
  EXPECT_EQ(v.at(1, 1), 22);
  auto f = img.cview().flipped_vertically();
  EXPECT_EQ(f.at(2, 0), 22);
  EXPECT_EQ(f.at(2, 2), 2);
  EXPECT_THROW(img.view().sub({3, 0, 2, 1}), Error);
}

TEST(Image, AbsurdSizesAreRefused) {
  EXPECT_THROW(Image<u8>(-1, 3, 1), Error);
  EXPECT_THROW(Image<u8>(3, 3, 5), Error);
  try {
    Image<f32>(Index(1) << 40, Index(1) << 40, 4);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::LimitExceeded);
  }
}

TEST(Border, MapsAsOpenCVDocuments) {
  // n = 8, "abcdefgh": index -1..-3 and 8..10
  EXPECT_EQ(border_index(-1, 8, Border::Replicate), 0);
  EXPECT_EQ(border_index(9, 8, Border::Replicate), 7);
  EXPECT_EQ(border_index(-1, 8, Border::Reflect), 0);
  EXPECT_EQ(border_index(-3, 8, Border::Reflect), 2);
  EXPECT_EQ(border_index(8, 8, Border::Reflect), 7);
  EXPECT_EQ(border_index(-1, 8, Border::Reflect101), 1);
  EXPECT_EQ(border_index(8, 8, Border::Reflect101), 6);
  EXPECT_EQ(border_index(-1, 8, Border::Wrap), 7);
  EXPECT_EQ(border_index(10, 8, Border::Wrap), 2);
  EXPECT_EQ(border_index(-1, 8, Border::Constant), -1);
  EXPECT_EQ(border_index(-5, 1, Border::Reflect101), 0);
  // Far outside stays inside.
  for (Index i = -40; i < 40; ++i)
    for (auto m : {Border::Replicate, Border::Reflect, Border::Reflect101, Border::Wrap}) {
      const Index j = border_index(i, 3, m);
      EXPECT_GE(j, 0);
      EXPECT_LT(j, 3);
    }
}

TEST(AnyImage, HoldsDepthAndShape) {
  AnyImage a(Image<u16>(3, 2, 1));
  EXPECT_EQ(a.depth(), Depth::U16);
  EXPECT_EQ(a.width(), 3);
  EXPECT_EQ(a.channels(), 1);
  EXPECT_TRUE(a.holds<u16>());
}

TEST(Image, S32LabelImages) {
  static_assert(depth_of<s32>() == Depth::S32 && depth_bytes(Depth::S32) == 4);
  EXPECT_EQ(to_string(Depth::S32), "s32");
  Image<s32> labels = Image<s32>::zeros(70, 3, 1);
  EXPECT_EQ(labels.stride_bytes(), 320);  // 280 bytes padded to 64
  fill(labels.view().sub({5, 1, 10, 1}), 70000.0);
  EXPECT_EQ(labels.at(5, 1), 70000);
  EXPECT_EQ(labels.at(4, 1), 0);
  // Exact conversions between integer types at scale 1; saturated to the smaller type.
  const Image<u16> wide = convert_to<u16, s32>(labels.view());
  EXPECT_EQ(wide.at(5, 1), 65535);
  const Image<s32> back = convert_to<s32, u16>(wide.view());
  EXPECT_EQ(back.at(5, 1), 65535);
  Image<s32> copied(70, 3, 1);
  copy<s32>(labels.view(), copied.view());
  EXPECT_EQ(copied.at(14, 1), 70000);
}
