#pragma once
// One zlib stream (RFC 1950) compressed in parallel, as pigz does: the data is cut into
// segments, each compressed on its own as raw deflate (RFC 1951) that ends on a byte
// boundary (a sync flush; the last segment ends with the final block), optionally primed
// with the 32 KiB of data before it as its dictionary, so that matches still reach back
// across a cut. The segments' deflate data, one after the other, is one valid deflate
// stream; the zlib header goes before it and the Adler-32 of all the data (the segments'
// checksums combined) after it. The cuts depend only on the caller, never on the thread
// count, so the bytes are the same at any thread count. Private to vc::io.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace vc::io::detail {

struct DeflateSettings {
  int level = 6;           // zlib level 0..9
  int strategy = 0;        // Z_DEFAULT_STRATEGY, Z_RLE, ...
  bool dictionary = true;  // prime each segment with the 32 KiB before it
};

struct DeflatedSegment {
  std::vector<std::uint8_t> bytes;  // raw deflate data
  std::uint32_t adler = 1;          // Adler-32 of the segment's data
  std::size_t size = 0;             // bytes of data it holds
};

// Makes segment i's data in `buffer`: the data before it that the dictionary may take (any
// amount, of which the last 32 KiB are used), then the segment; returns where the segment
// starts in the buffer. Called concurrently for different i.
using SegmentSource = std::function<std::size_t(std::size_t i, std::vector<std::uint8_t>& buffer)>;

// Compresses segments 0..count-1 (count >= 1) in parallel (vc::parallel_for).
std::vector<DeflatedSegment> deflate_segments(std::size_t count, const DeflateSettings& settings,
                                              const SegmentSource& source);

// The two zlib header bytes for `level` (32 KiB window, FLEVEL from the level).
std::array<std::uint8_t, 2> zlib_header(int level);
// The Adler-32 of all the segments' data, in order.
std::uint32_t combined_adler(const std::vector<DeflatedSegment>& segments);

}  // namespace vc::io::detail
