// resize against cv::resize in every interpolation, sizes up and down, u8/u16/f32.
#include "vc/imgproc/resize.hpp"

#include <opencv2/imgproc.hpp>

#include "imgproc1_util.hpp"
#include "vc/core/error.hpp"
#include "vc/core/parallel.hpp"

using namespace vc;
using namespace vc::imgproc;
using vc::test1::as_mat;
using vc::test1::cv_interp;
using vc::test1::random_image;

namespace {
constexpr Interpolation kAll[] = {Interpolation::Nearest, Interpolation::Linear,
                                  Interpolation::Cubic, Interpolation::Lanczos4,
                                  Interpolation::Area};
const Size2 kSizes[] = {{320, 240}, {160, 120}, {107, 80}, {64, 240}, {401, 333},
                        {700, 515}, {640, 480}, {33, 17},  {106, 79}, {80, 60}};

template <class T>
void check_all(unsigned seed, double tol) {
  for (int ch : {1, 3, 4}) {
    auto src = random_image<T>(320, 240, ch, seed + unsigned(ch));
    for (auto interp : kAll)
      for (auto s : kSizes) {
        auto ours = resize<T>(src.cview(), s, interp);
        cv::Mat theirs;
        cv::resize(as_mat(src), theirs, cv::Size(int(s.width), int(s.height)), 0, 0,
                   cv_interp(interp));
        auto d = vc::test1::diff(as_mat(ours), theirs);
        EXPECT_LE(d.max, tol) << to_string(interp) << " " << s.width << "x" << s.height << " ch "
                              << ch << " differing " << d.count;
      }
  }
}
}  // namespace

TEST(Resize, U8EqualsOpenCvInEveryInterpolation) {
  check_all<u8>(51, 0);
}
TEST(Resize, U16EqualsOpenCvInEveryInterpolation) {
  check_all<u16>(52, 0);
}
TEST(Resize, F32EqualsOpenCvWithin1e4) {
  check_all<f32>(53, 1e-4);
}

TEST(Resize, SameResultAtAnyThreadCount) {
  auto src = random_image<u8>(999, 777, 3, 54);
  for (auto interp : kAll) {
    set_threads(1);
    auto a = resize<u8>(src.cview(), {1234, 567}, interp);
    set_threads(2);
    auto b = resize<u8>(src.cview(), {1234, 567}, interp);
    set_threads(0);
    EXPECT_EQ(cv::norm(as_mat(a), as_mat(b), cv::NORM_INF), 0) << to_string(interp);
  }
}

TEST(Resize, BadArgumentsThrow) {
  auto src = random_image<u8>(10, 10, 1, 1);
  EXPECT_THROW(resize<u8>(src.cview(), {0, 10}), Error);
  EXPECT_THROW(resize<u8>(src.cview(), {10, 100000}), Error);
  EXPECT_THROW(resize<u8>(ImageView<const u8>(), {10, 10}), Error);
  EXPECT_FALSE(parse_interpolation("sinc"));
}
