// Parallel zlib (zlib_parallel.hpp) on zlib's raw deflate with sync flushes.
#include "zlib_parallel.hpp"

#include <zlib.h>

#include <algorithm>
#include <new>
#include <stdexcept>

#include "vc/core/error.hpp"
#include "vc/core/parallel.hpp"

namespace vc::io::detail {
namespace {

constexpr std::size_t kWindow = 32768;

// A raw deflate stream per thread, kept between segments and calls (zlib allocates about
// 256 KiB for one): reset for the next segment, made again when the settings change.
class Deflater {
 public:
  ~Deflater() {
    if (ready_) deflateEnd(&z_);
  }
  z_stream& get(int level, int strategy) {
    if (ready_ && level == level_ && strategy == strategy_) {
      deflateReset(&z_);
      return z_;
    }
    if (ready_) deflateEnd(&z_);
    ready_ = false;
    z_ = z_stream{};
    const int e = deflateInit2(&z_, level, Z_DEFLATED, -15, 8, strategy);
    if (e == Z_MEM_ERROR) throw std::bad_alloc();
    if (e != Z_OK)
      throw Error(ErrorCode::InvalidArgument, "deflate", "settings", "zlib refused them");
    ready_ = true, level_ = level, strategy_ = strategy;
    return z_;
  }

 private:
  z_stream z_{};
  bool ready_ = false;
  int level_ = 0, strategy_ = 0;
};

void compress(const std::vector<std::uint8_t>& buf, std::size_t start, bool last,
              const DeflateSettings& s, DeflatedSegment& out) {
  thread_local Deflater deflater;
  z_stream& z = deflater.get(s.level, s.strategy);
  if (s.dictionary && start > 0) {
    const std::size_t dict = std::min(start, kWindow);
    deflateSetDictionary(&z, buf.data() + start - dict, uInt(dict));
  }
  const std::size_t n = buf.size() - start;
  out.size = n;
  out.adler = std::uint32_t(adler32_z(1, buf.data() + start, n));
  // deflateBound covers the data and the final block; a sync flush adds at most 10 bytes.
  out.bytes.resize(deflateBound(&z, uLong(n)) + 16);
  z.next_in = const_cast<Bytef*>(buf.data() + start);
  z.next_out = out.bytes.data();
  // avail_in and avail_out are 32-bit: both are refilled at most 1 GiB at a time.
  constexpr std::size_t kPiece = std::size_t(1) << 30;
  std::size_t in_left = n, out_left = out.bytes.size();
  while (true) {
    if (z.avail_in == 0 && in_left > 0) {
      const std::size_t piece = std::min(in_left, kPiece);
      z.avail_in = uInt(piece), in_left -= piece;
    }
    if (z.avail_out == 0 && out_left > 0) {
      const std::size_t piece = std::min(out_left, kPiece);
      z.avail_out = uInt(piece), out_left -= piece;
    }
    const bool all_in = in_left == 0;
    const int e = deflate(&z, !all_in ? Z_NO_FLUSH : last ? Z_FINISH : Z_SYNC_FLUSH);
    if (e == Z_STREAM_END) break;
    if (e != Z_OK)  // Z_BUF_ERROR: no room left, which deflateBound rules out
      throw Error(ErrorCode::Io, "deflate", "output", "zlib could not finish a segment");
    // A sync flush is complete when it returns with input consumed and output room to spare.
    if (all_in && !last && z.avail_in == 0 && z.avail_out > 0) break;
  }
  out.bytes.resize(z.total_out);
}

}  // namespace

std::vector<DeflatedSegment> deflate_segments(std::size_t count, const DeflateSettings& settings,
                                              const SegmentSource& source) {
  std::vector<DeflatedSegment> out(count);
  parallel_for(0, Index(count), 1, [&](Index b, Index e) {
    thread_local std::vector<std::uint8_t> buf;
    for (Index i = b; i < e; ++i) {
      buf.clear();
      const std::size_t start = source(std::size_t(i), buf);
      compress(buf, start, std::size_t(i) + 1 == count, settings, out[std::size_t(i)]);
    }
  });
  return out;
}

std::array<std::uint8_t, 2> zlib_header(int level) {
  const int flevel = level < 2 ? 0 : level < 6 ? 1 : level == 6 ? 2 : 3;
  const unsigned cmf = 0x78, flg = unsigned(flevel) << 6;
  return {std::uint8_t(cmf), std::uint8_t(flg + (31 - (cmf * 256 + flg) % 31) % 31)};
}

std::uint32_t combined_adler(const std::vector<DeflatedSegment>& segments) {
  uLong a = 1;
  for (const auto& s : segments) a = adler32_combine64(a, s.adler, z_off64_t(s.size));
  return std::uint32_t(a);
}

}  // namespace vc::io::detail
