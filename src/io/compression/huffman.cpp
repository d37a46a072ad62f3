// Canonical Huffman coding of bytes (study_codecs.hpp): Huffman's tree for the code lengths,
// JPEG's Annex K.3 adjustment to at most 15 bits, DEFLATE's canonical code assignment.
#include <algorithm>
#include <array>
#include <numeric>
#include <queue>

#include "vc/core/error.hpp"
#include "vc/io/compression/study_codecs.hpp"

namespace vc::io::compression {
namespace {

constexpr int kMaxLength = 15;
constexpr std::size_t kHeader = 8 + 128;

[[noreturn]] void bad(std::string_view why) {
  throw Error(ErrorCode::BadFormat, "huffman_decode", "stream", why);
}

// Canonical codes from lengths: codes of each length are consecutive, in byte order, and
// each length's first code follows the previous length's last, shifted left.
std::array<std::uint32_t, 256> canonical_codes(const std::vector<int>& len) {
  std::array<int, kMaxLength + 1> count{};
  for (int l : len) count[std::size_t(l)] += l > 0;
  std::array<std::uint32_t, kMaxLength + 2> next{};
  std::uint32_t code = 0;
  for (int l = 1; l <= kMaxLength; ++l) {
    code = (code + std::uint32_t(count[std::size_t(l - 1)] * (l > 1))) << 1;
    next[std::size_t(l)] = code;
  }
  std::array<std::uint32_t, 256> codes{};
  for (int s = 0; s < 256; ++s)
    if (len[std::size_t(s)] > 0) codes[std::size_t(s)] = next[std::size_t(len[std::size_t(s)])]++;
  return codes;
}

}  // namespace

std::vector<int> huffman_code_lengths(std::span<const std::uint8_t> data) {
  std::array<std::uint64_t, 256> freq{};
  for (std::uint8_t b : data) ++freq[b];
  std::vector<int> len(256, 0);
  std::vector<int> present;
  for (int s = 0; s < 256; ++s)
    if (freq[std::size_t(s)]) present.push_back(s);
  if (present.empty()) return len;
  if (present.size() == 1) {
    len[std::size_t(present[0])] = 1;  // one symbol still needs one bit per byte
    return len;
  }
  // Huffman's tree: repeatedly join the two least frequent nodes (ties: the older node first,
  // so the result does not depend on the heap's order).
  struct Node {
    std::uint64_t freq;
    int id;
  };
  const auto later = [](const Node& a, const Node& b) {
    return a.freq != b.freq ? a.freq > b.freq : a.id > b.id;
  };
  std::priority_queue<Node, std::vector<Node>, decltype(later)> heap(later);
  std::vector<int> parent(512, -1);
  for (int s : present) heap.push({freq[std::size_t(s)], s});
  int next_id = 256;
  while (heap.size() > 1) {
    const Node a = heap.top();
    heap.pop();
    const Node b = heap.top();
    heap.pop();
    parent[std::size_t(a.id)] = parent[std::size_t(b.id)] = next_id;
    heap.push({a.freq + b.freq, next_id++});
  }
  std::array<int, 64> bits{};  // bits[l]: how many codes of length l
  for (int s : present) {
    int depth = 0;
    for (int n = s; parent[std::size_t(n)] >= 0; n = parent[std::size_t(n)]) ++depth;
    len[std::size_t(s)] = depth;
    ++bits[std::size_t(depth)];
  }
  // JPEG Annex K.3 (Adjust_BITS): move pairs of the longest codes up until none exceeds 15.
  for (int i = 63; i > kMaxLength; --i)
    while (bits[std::size_t(i)] > 0) {
      int j = i - 2;
      while (bits[std::size_t(j)] == 0) --j;
      bits[std::size_t(i)] -= 2;
      bits[std::size_t(i - 1)] += 1;
      bits[std::size_t(j + 1)] += 2;
      bits[std::size_t(j)] -= 1;
    }
  // Hand the lengths out again, shortest to the most frequent (ties: lower byte first).
  std::sort(present.begin(), present.end(), [&](int a, int b) {
    return freq[std::size_t(a)] != freq[std::size_t(b)]
               ? freq[std::size_t(a)] > freq[std::size_t(b)]
               : a < b;
  });
  std::size_t k = 0;
  for (int l = 1; l <= kMaxLength; ++l)
    for (int c = 0; c < bits[std::size_t(l)]; ++c) len[std::size_t(present[k++])] = l;
  return len;
}

std::vector<std::uint8_t> huffman_encode(std::span<const std::uint8_t> data) {
  const std::vector<int> len = huffman_code_lengths(data);
  const auto codes = canonical_codes(len);
  std::vector<std::uint8_t> out(kHeader, 0);
  for (int i = 0; i < 8; ++i)
    out[std::size_t(i)] = std::uint8_t(std::uint64_t(data.size()) >> (8 * i));
  for (int s = 0; s < 256; s += 2)
    out[std::size_t(8 + s / 2)] = std::uint8_t(len[std::size_t(s)] << 4 | len[std::size_t(s + 1)]);
  std::uint64_t acc = 0;
  int filled = 0;
  for (std::uint8_t b : data) {
    acc = acc << len[b] | codes[b];
    filled += len[b];
    while (filled >= 8) {
      filled -= 8;
      out.push_back(std::uint8_t(acc >> filled));
    }
  }
  if (filled > 0) out.push_back(std::uint8_t(acc << (8 - filled)));
  return out;
}

std::vector<std::uint8_t> huffman_decode(std::span<const std::uint8_t> s, std::size_t max_bytes) {
  if (s.size() < kHeader) bad("is shorter than its 136-byte header");
  std::uint64_t n = 0;
  for (int i = 0; i < 8; ++i) n |= std::uint64_t(s[std::size_t(i)]) << (8 * i);
  if (n > max_bytes)
    throw Error(ErrorCode::LimitExceeded, "huffman_decode", "stream",
                "its length exceeds the limit");
  std::vector<int> len(256);
  for (int i = 0; i < 128; ++i) {
    len[std::size_t(2 * i)] = s[std::size_t(8 + i)] >> 4;
    len[std::size_t(2 * i + 1)] = s[std::size_t(8 + i)] & 15;
  }
  // The lengths must be a prefix code: Kraft's sum of 2^-l at most 1.
  std::uint64_t kraft = 0;
  std::array<int, kMaxLength + 1> count{};
  for (int l : len)
    if (l > 0) kraft += std::uint64_t(1) << (kMaxLength - l), ++count[std::size_t(l)];
  if (kraft > (std::uint64_t(1) << kMaxLength)) bad("code lengths are not a prefix code");
  if (n > 0 && kraft == 0) bad("has data but no codes");
  // Decoding a canonical code: for each length, its first code and where its bytes start in
  // the byte-ordered list.
  std::vector<std::uint8_t> sorted;
  for (int l = 1; l <= kMaxLength; ++l)
    for (int b = 0; b < 256; ++b)
      if (len[std::size_t(b)] == l) sorted.push_back(std::uint8_t(b));
  std::array<std::uint32_t, kMaxLength + 1> first{}, start{};
  std::uint32_t code = 0, index = 0;
  for (int l = 1; l <= kMaxLength; ++l) {
    first[std::size_t(l)] = code;
    start[std::size_t(l)] = index;
    code = (code + std::uint32_t(count[std::size_t(l)])) << 1;
    index += std::uint32_t(count[std::size_t(l)]);
  }
  std::vector<std::uint8_t> out;
  out.reserve(std::size_t(n));
  std::size_t pos = kHeader;
  int bit = 7;
  while (out.size() < n) {
    std::uint32_t c = 0;
    int l = 1;
    for (;; ++l) {
      if (pos >= s.size()) bad("is truncated: the codes end before the stated length");
      c = c << 1 | ((s[pos] >> bit) & 1u);
      if (--bit < 0) bit = 7, ++pos;
      const std::uint32_t offset = c - first[std::size_t(l)];
      if (c >= first[std::size_t(l)] && offset < std::uint32_t(count[std::size_t(l)])) {
        out.push_back(sorted[start[std::size_t(l)] + offset]);
        break;
      }
      if (l == kMaxLength) bad("has a bit sequence that is no code");
    }
  }
  return out;
}

}  // namespace vc::io::compression
