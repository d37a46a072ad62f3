// PCX-style run-length coding with the raw fallback (study_codecs.hpp).
#include <algorithm>

#include "vc/core/error.hpp"
#include "vc/io/compression/study_codecs.hpp"

namespace vc::io::compression {
namespace {
constexpr std::uint8_t kRaw = 0, kRle = 1;
[[noreturn]] void bad(std::string_view why) {
  throw Error(ErrorCode::BadFormat, "rle_decode", "stream", why);
}
}  // namespace

std::vector<std::uint8_t> rle_encode(std::span<const std::uint8_t> data) {
  std::vector<std::uint8_t> out{kRle};
  for (std::size_t i = 0; i < data.size();) {
    std::size_t run = 1;
    while (run < 63 && i + run < data.size() && data[i + run] == data[i]) ++run;
    // A lone byte below 0xC0 is itself; a run, or a byte that looks like a count, is a pair.
    if (run > 1 || data[i] >= 0xC0) out.push_back(std::uint8_t(0xC0 | run));
    out.push_back(data[i]);
    i += run;
    if (out.size() > data.size() + 1) break;  // already worse than raw
  }
  if (out.size() > data.size() + 1) {
    out.assign(1, kRaw);
    out.insert(out.end(), data.begin(), data.end());
  }
  return out;
}

std::vector<std::uint8_t> rle_decode(std::span<const std::uint8_t> s, std::size_t max_bytes) {
  if (s.empty()) bad("is empty: no mode byte");
  std::vector<std::uint8_t> out;
  if (s[0] == kRaw) {
    if (s.size() - 1 > max_bytes)
      throw Error(ErrorCode::LimitExceeded, "rle_decode", "stream", "output exceeds the limit");
    return {s.begin() + 1, s.end()};
  }
  if (s[0] != kRle) bad("mode byte is neither 0 (raw) nor 1 (RLE)");
  for (std::size_t i = 1; i < s.size(); ++i) {
    std::size_t n = 1;
    if ((s[i] & 0xC0) == 0xC0) {
      n = s[i] & 0x3F;
      if (n == 0) bad("has a run of length 0");
      if (++i == s.size()) bad("is truncated: a run count without its byte");
    }
    if (out.size() + n > max_bytes)
      throw Error(ErrorCode::LimitExceeded, "rle_decode", "stream", "output exceeds the limit");
    out.insert(out.end(), n, s[i]);
  }
  return out;
}

}  // namespace vc::io::compression
