// apply_lut: the table look-up kernel every integer point operation runs through, and the
// LUT text-file reader of `viscomp lut`.
#include "vc/imgproc/lut.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "checks.hpp"
#include "lut_kernels.hpp"
#include "point_rows.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc {
namespace {

template <class T>
constexpr std::size_t kEntries = std::size_t(1) << (8 * sizeof(T));

template <class T>
void check_lut_args(ImageView<const T> src, ImageView<T> dst, std::span<const T> table) {
  detail::check_not_empty("apply_lut", src);
  check_same_shape("apply_lut", src, dst);
  const std::size_t n = kEntries<T>;
  check_arg(
      table.size() == n || table.size() == n * std::size_t(src.channels()), "apply_lut", "table",
      "must have " + std::to_string(n) + " entries (or " + std::to_string(n) + " × channels)");
}

void lut_fast(ImageView<const u16> src, ImageView<u16> dst, std::span<const u16> table) {
  const Index n = src.row_elements();
  const int ch = src.channels();
  const u16* tab = table.data();
  if (table.size() == kEntries<u16>) {
    // One table for every channel: the shared row driver (one long row when contiguous). Its
    // large-destination flag turns on the source prefetch; the stores stay ordinary
    // (streaming them out of an L1 buffer measured 1.3–1.45× slower at 4096²: ordinary
    // stores leave part of the destination in the last-level cache between calls).
    detail::for_each_span_streamed<u16>(src, dst,
                                        [tab](const u16* s, u16* d, Index len, bool large) {
                                          detail::lut_u16_row(s, d, len, tab, large);
                                        });
    return;
  }
  parallel_rows(src.height(), n, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const u16* s = src.row(y);
      u16* d = dst.row(y);
      for (Index i = 0; i < n; i += ch)
        for (int c = 0; c < ch; ++c) d[i + c] = tab[std::size_t(s[i + c]) * ch + c];
    }
  });
}

// u8: the row kernels of lut_hwy.cpp (a vector look-up where the CPU has one).
void lut_fast(ImageView<const u8> src, ImageView<u8> dst, std::span<const u8> table) {
  const int ch = src.channels();
  if (table.size() == kEntries<u8> || ch == 1) {
    const u8* tab = table.data();
    detail::for_each_span_streamed<u8>(src, dst, [tab](const u8* s, u8* d, Index len, bool stream) {
      detail::lut_u8_row(s, d, len, tab, stream);
    });
    return;
  }
  // The interleaved tables (entry v * ch + c) made planar once, for the kernel.
  u8 planar[4 * kEntries<u8>];
  for (std::size_t v = 0; v < kEntries<u8>; ++v)
    for (int c = 0; c < ch; ++c) planar[std::size_t(c) * kEntries<u8> + v] = table[v * ch + c];
  const Index n = src.row_elements();
  parallel_rows(src.height(), n, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y)
      detail::lut_u8_channels_row(src.row(y), dst.row(y), n, planar, ch);
  });
}

}  // namespace

template <class T>
void apply_lut_reference(ImageView<const T> src, ImageView<T> dst, std::span<const T> table) {
  check_lut_args(src, dst, table);
  const bool per_channel = table.size() != kEntries<T>;
  for (Index y = 0; y < src.height(); ++y)
    for (Index x = 0; x < src.width(); ++x)
      for (int c = 0; c < src.channels(); ++c) {
        const std::size_t v = src.at(x, y, c);
        dst.at(x, y, c) = per_channel ? table[v * src.channels() + c] : table[v];
      }
}
template void apply_lut_reference<u8>(ImageView<const u8>, ImageView<u8>, std::span<const u8>);
template void apply_lut_reference<u16>(ImageView<const u16>, ImageView<u16>, std::span<const u16>);

void apply_lut(ImageView<const u8> src, ImageView<u8> dst, std::span<const u8> table) {
  check_lut_args(src, dst, table);
  lut_fast(src, dst, table);
}
Image<u8> apply_lut(ImageView<const u8> src, std::span<const u8> table) {
  Image<u8> out(src.width(), src.height(), src.channels());
  apply_lut(src, out.view(), table);
  return out;
}
void apply_lut(ImageView<const u16> src, ImageView<u16> dst, std::span<const u16> table) {
  check_lut_args(src, dst, table);
  lut_fast(src, dst, table);
}
Image<u16> apply_lut(ImageView<const u16> src, std::span<const u16> table) {
  Image<u16> out(src.width(), src.height(), src.channels());
  apply_lut(src, out.view(), table);
  return out;
}

std::vector<int> read_lut_file(const std::string& path, std::size_t entries, int max_value) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::Io, "lut", path, "cannot open the table file");
  std::vector<int> out;
  std::string tok;
  char ch;
  // Bounded: stop as soon as there are more numbers than the table can hold.
  while (in.get(ch)) {
    const bool sep = ch == ',' || ch == ' ' || ch == '\n' || ch == '\r' || ch == '\t';
    if (!sep) {
      if (tok.size() > 16) throw Error(ErrorCode::BadFormat, "lut", path, "a number is too long");
      tok += ch;
      continue;
    }
    if (tok.empty()) continue;
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(tok.c_str(), &end, 10);
    if (*end != '\0' || errno != 0)
      throw Error(ErrorCode::BadFormat, "lut", path, "'" + tok + "' is not an integer");
    if (v < 0 || v > max_value)
      throw Error(ErrorCode::BadFormat, "lut", path,
                  "value " + tok + " is outside 0.." + std::to_string(max_value));
    out.push_back(int(v));
    if (out.size() > entries) break;
    tok.clear();
  }
  if (!tok.empty() && out.size() <= entries) {
    char* end = nullptr;
    const long v = std::strtol(tok.c_str(), &end, 10);
    if (*end != '\0' || v < 0 || v > max_value)
      throw Error(ErrorCode::BadFormat, "lut", path, "'" + tok + "' is not a valid entry");
    out.push_back(int(v));
  }
  if (out.size() != entries)
    throw Error(ErrorCode::BadFormat, "lut", path,
                "has " + std::string(out.size() > entries ? "more than " : "") +
                    std::to_string(out.size()) + " entries, needs " + std::to_string(entries));
  return out;
}

}  // namespace vc::imgproc
