// Summed-area tables: one pass, each row's running sum added to the row above.
#include "vc/imgproc/integral.hpp"

namespace vc::imgproc {

namespace {
template <class A, PixelType T, bool kSquare>
SumTable<A> sum_table(ImageView<const T> src, const char* op) {
  check_arg(src.width() >= 0 && src.height() >= 0, op, "src", "bad size");
  // The table is a little larger than the source: check the size like an image allocation.
  checked_image_bytes(op, "table", src.width() + 1, src.height() + 1, src.channels(), sizeof(A));
  SumTable<A> s;
  const int ch = src.channels();
  s.width = src.width() + 1;
  s.height = src.height() + 1;
  s.channels = ch;
  s.data.assign(std::size_t(s.width * s.height * ch), A(0));
  for (Index y = 0; y < src.height(); ++y) {
    const T* r = src.row(y);
    A* above = s.data.data() + y * s.width * ch;
    A* out = above + s.width * ch;
    A run[4] = {0, 0, 0, 0};
    for (Index x = 0; x < src.width(); ++x)
      for (int c = 0; c < ch; ++c) {
        const A v = A(r[x * ch + c]);
        run[c] += kSquare ? v * v : v;
        out[(x + 1) * ch + c] = above[(x + 1) * ch + c] + run[c];
      }
  }
  return s;
}
}  // namespace

template <class A, PixelType T>
SumTable<A> integral(ImageView<const T> src) {
  return sum_table<A, T, false>(src, "integral");
}
template <PixelType T>
SumTable<double> integral_squared(ImageView<const T> src) {
  return sum_table<double, T, true>(src, "integral_squared");
}

#define VC_INTEGRAL(T)                                                           \
  template SumTable<std::int32_t> integral<std::int32_t, T>(ImageView<const T>); \
  template SumTable<std::int64_t> integral<std::int64_t, T>(ImageView<const T>); \
  template SumTable<double> integral<double, T>(ImageView<const T>);             \
  template SumTable<double> integral_squared<T>(ImageView<const T>);
VC_INTEGRAL(u8)
VC_INTEGRAL(u16)
VC_INTEGRAL(s16)
VC_INTEGRAL(f32)

}  // namespace vc::imgproc
