// LZW as GIF codes it, minimum code size 8 (study_codecs.hpp): Welch's dictionary of strings,
// each new one a known string plus one byte; variable-width codes packed LSB first.
#include <vector>

#include "vc/core/error.hpp"
#include "vc/io/compression/study_codecs.hpp"

namespace vc::io::compression {
namespace {

constexpr int kClear = 256, kEnd = 257, kFirst = 258, kMaxCodes = 4096, kMaxWidth = 12;

[[noreturn]] void bad(std::string_view why) {
  throw Error(ErrorCode::BadFormat, "lzw_decode", "stream", why);
}

class BitWriter {
 public:
  void put(int code, int width) {
    acc_ |= std::uint32_t(code) << filled_;
    filled_ += width;
    while (filled_ >= 8) {
      out.push_back(std::uint8_t(acc_));
      acc_ >>= 8;
      filled_ -= 8;
    }
  }
  void flush() {
    if (filled_ > 0) out.push_back(std::uint8_t(acc_));
    acc_ = 0, filled_ = 0;
  }
  std::vector<std::uint8_t> out;

 private:
  std::uint32_t acc_ = 0;
  int filled_ = 0;
};

}  // namespace

std::vector<std::uint8_t> lzw_encode(std::span<const std::uint8_t> data) {
  // next[code * 256 + byte]: the code of string(code) + byte, 0 when not in the dictionary.
  std::vector<std::uint16_t> next(std::size_t(kMaxCodes) * 256, 0);
  BitWriter w;
  int width = 9, next_code = kFirst;
  w.put(kClear, width);
  if (!data.empty()) {
    int prefix = data[0];
    for (std::size_t i = 1; i < data.size(); ++i) {
      const std::uint8_t c = data[i];
      std::uint16_t& entry = next[std::size_t(prefix) * 256 + c];
      if (entry != 0) {
        prefix = entry;
        continue;
      }
      w.put(prefix, width);
      entry = std::uint16_t(next_code++);
      // The decoder defines each code one code later, so the width grows one code later too.
      if (next_code - 1 == (1 << width) && width < kMaxWidth) ++width;
      if (next_code == kMaxCodes) {
        w.put(kClear, width);
        std::fill(next.begin(), next.end(), 0);
        width = 9, next_code = kFirst;
      }
      prefix = c;
    }
    w.put(prefix, width);
    // The decoder adds a code on reading this one, and may then widen before the end code.
    if (next_code < kMaxCodes && next_code == (1 << width) && width < kMaxWidth) ++width;
  }
  w.put(kEnd, width);
  w.flush();
  return std::move(w.out);
}

std::vector<std::uint8_t> lzw_decode(std::span<const std::uint8_t> s, std::size_t max_bytes) {
  // Each code's string: its prefix code, its last byte, its first byte and its length.
  std::vector<int> prefix(kMaxCodes, -1);
  std::vector<std::uint8_t> last(kMaxCodes), first(kMaxCodes);
  std::vector<std::size_t> length(kMaxCodes, 1);
  for (int c = 0; c < 256; ++c) last[std::size_t(c)] = first[std::size_t(c)] = std::uint8_t(c);
  std::vector<std::uint8_t> out;
  int width = 9, next_code = kFirst, previous = -1;
  std::uint64_t acc = 0;
  int filled = 0;
  std::size_t pos = 0;
  for (;;) {
    while (filled < width) {
      if (pos == s.size()) bad("is truncated: no end code");
      acc |= std::uint64_t(s[pos++]) << filled;
      filled += 8;
    }
    const int code = int(acc & ((1u << width) - 1));
    acc >>= width;
    filled -= width;
    if (code == kEnd) break;
    if (code == kClear) {
      width = 9, next_code = kFirst, previous = -1;
      continue;
    }
    if (previous < 0 && code >= 256) bad("starts a table with a code that is not a byte");
    if (code > next_code || (code == next_code && (previous < 0 || next_code == kMaxCodes)))
      bad("has a code not yet defined");
    // The string of the new code: previous + the first byte of this one (this one's own
    // first byte when it is the code being defined: the KwKwK case).
    if (previous >= 0 && next_code < kMaxCodes) {
      const int fresh = next_code++;
      prefix[std::size_t(fresh)] = previous;
      first[std::size_t(fresh)] = first[std::size_t(previous)];
      last[std::size_t(fresh)] =
          code == fresh ? first[std::size_t(previous)] : first[std::size_t(code)];
      length[std::size_t(fresh)] = length[std::size_t(previous)] + 1;
      if (next_code == (1 << width) && width < kMaxWidth) ++width;
    }
    const std::size_t n = length[std::size_t(code)];
    if (out.size() + n > max_bytes)
      throw Error(ErrorCode::LimitExceeded, "lzw_decode", "stream", "output exceeds the limit");
    out.resize(out.size() + n);
    std::size_t at = out.size();
    for (int c = code; c >= 0; c = prefix[std::size_t(c)]) out[--at] = last[std::size_t(c)];
    previous = code;
  }
  return out;
}

}  // namespace vc::io::compression
