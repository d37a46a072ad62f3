// The study codecs: round trips on the cases each method is about, the PCX and canonical
// Huffman rules checked on small examples, LZW held to giflib both ways (our codes decoded by
// giflib as a GIF's image data, giflib's codes decoded by ours), and bad streams.
#include "vc/io/compression/study_codecs.hpp"

#include <gif_lib.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <string>

#include "vc/core/error.hpp"

namespace vc::io::compression {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes text(std::string_view s) {
  return {s.begin(), s.end()};
}

std::vector<Bytes> samples() {
  std::mt19937 rng(3);
  Bytes random(70000), runs, smooth(40000), all(256);
  for (auto& b : random) b = std::uint8_t(rng());
  for (int i = 0; i < 300; ++i)
    runs.insert(runs.end(), rng() % 200 + 1, std::uint8_t(rng() % 4 * 70));
  for (std::size_t i = 0; i < smooth.size(); ++i)
    smooth[i] = std::uint8_t(128 + 60 * std::sin(double(i) / 300) + rng() % 3);
  std::iota(all.begin(), all.end(), 0);
  return {{},
          {7},
          {0xC5},
          text("ABRACADABRA"),
          text("TOBEORNOTTOBEORTOBEORNOT#"),
          Bytes(100000, 'a'),
          random,
          runs,
          smooth,
          all};
}

TEST(StudyCodecs, EveryMethodRoundTripsEverySample) {
  for (Method m : {Method::Rle, Method::Huffman, Method::Lzw})
    for (const Bytes& s : samples()) {
      const Bytes coded = encode(m, s);
      EXPECT_EQ(decode(m, coded), s) << method_name(m) << " of " << s.size() << " bytes";
    }
}

TEST(StudyCodecs, RleIsPcxsPairsWithTheRawFallback) {
  // 100 × 5: runs of 63 and 37; a lone 0xC5 needs a pair; a lone 7 is itself.
  Bytes in(100, 5);
  in.push_back(0xC5);
  in.push_back(7);
  const Bytes want = {1, 0xC0 | 63, 5, 0xC0 | 37, 5, 0xC1, 0xC5, 7};
  EXPECT_EQ(rle_encode(in), want);
  // Random bytes: half are 0xC0 or more and would double; the raw copy is one byte longer.
  const Bytes random = samples()[6];
  const Bytes coded = rle_encode(random);
  EXPECT_EQ(coded.size(), random.size() + 1);
  EXPECT_EQ(coded[0], 0);
}

TEST(StudyCodecs, HuffmanLengthsAreHuffmansAndAtMost15Bits) {
  // ABRACADABRA: A 5, B 2, R 2, C 1, D 1 → A one bit, the others three; 23 bits in all.
  const std::vector<int> len = huffman_code_lengths(text("ABRACADABRA"));
  EXPECT_EQ(len['A'], 1);
  for (char c : std::string("BRCD")) EXPECT_EQ(len[std::size_t(c)], 3) << c;
  EXPECT_EQ(huffman_encode(text("ABRACADABRA")).size(), 136u + 3u);  // 23 bits → 3 bytes
  // Fibonacci frequencies make a tree 29 deep: the lengths are limited to 15 and stay a
  // prefix code that round-trips.
  Bytes fib;
  std::uint64_t a = 1, b = 1;
  for (int s = 0; s < 30; ++s) {
    fib.insert(fib.end(), std::size_t(a), std::uint8_t(s));
    const std::uint64_t c = a + b;
    a = b, b = c;
    if (fib.size() > 3000000) break;
  }
  const std::vector<int> fl = huffman_code_lengths(fib);
  double kraft = 0;
  for (int l : fl)
    if (l) {
      EXPECT_LE(l, 15);
      kraft += std::ldexp(1.0, -l);
    }
  EXPECT_LE(kraft, 1.0);
  EXPECT_EQ(huffman_decode(huffman_encode(fib)), fib);
  // Within one bit of the entropy on a skewed source.
  const Bytes smooth = samples()[8];
  std::vector<double> p(256, 0);
  for (std::uint8_t v : smooth) p[v] += 1.0 / double(smooth.size());
  double h = 0;
  for (double q : p)
    if (q > 0) h -= q * std::log2(q);
  const double bits = double(huffman_encode(smooth).size() - 136) * 8 / double(smooth.size());
  EXPECT_GE(bits, h - 1e-9);
  EXPECT_LT(bits, h + 1);
}

// A one-frame GIF of w × h pixels whose image data is `codes` (LZW, minimum code size 8) and
// whose palette is grey, so that pixel values are the coded bytes.
Bytes gif_with(const Bytes& codes, int w, int h) {
  Bytes g = text("GIF89a");
  const auto u16le = [&](int v) {
    g.push_back(std::uint8_t(v)), g.push_back(std::uint8_t(v >> 8));
  };
  u16le(w), u16le(h);
  g.insert(g.end(), {0xF7, 0, 0});  // global palette of 256 entries
  for (int i = 0; i < 256; ++i) g.insert(g.end(), 3, std::uint8_t(i));
  g.push_back(0x2C);
  u16le(0), u16le(0), u16le(w), u16le(h);
  g.push_back(0);
  g.push_back(8);  // LZW minimum code size
  for (std::size_t i = 0; i < codes.size(); i += 255) {
    const std::size_t n = std::min<std::size_t>(255, codes.size() - i);
    g.push_back(std::uint8_t(n));
    g.insert(g.end(), codes.begin() + std::ptrdiff_t(i), codes.begin() + std::ptrdiff_t(i + n));
  }
  g.insert(g.end(), {0, 0x3B});
  return g;
}

std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("vc_study_" + name)).string();
}

TEST(StudyCodecs, LzwCodesAreGifImageDataGiflibDecodes) {
  const int w = 317, h = 211;
  std::mt19937 rng(5);
  Bytes px(std::size_t(w * h));
  // Noise (the table fills and clears) over stripes (long strings, the KwKwK case).
  for (std::size_t i = 0; i < px.size(); ++i)
    px[i] = (i / 997) % 3 == 0 ? std::uint8_t(rng()) : std::uint8_t(i / 5000 * 20);
  const std::string path = temp_file("ours.gif");
  const Bytes g = gif_with(lzw_encode(px), w, h);
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(g.data()), std::streamsize(g.size()));
  int err = 0;
  GifFileType* f = DGifOpenFileName(path.c_str(), &err);
  ASSERT_TRUE(f) << GifErrorString(err);
  ASSERT_EQ(DGifSlurp(f), GIF_OK) << GifErrorString(f->Error);
  ASSERT_EQ(f->ImageCount, 1);
  const Bytes got(f->SavedImages[0].RasterBits, f->SavedImages[0].RasterBits + w * h);
  DGifCloseFile(f, &err);
  std::filesystem::remove(path);
  EXPECT_EQ(got, px);
}

TEST(StudyCodecs, LzwDecodesGiflibsCodes) {
  const int w = 263, h = 149;
  std::mt19937 rng(6);
  Bytes px(std::size_t(w * h));
  for (std::size_t i = 0; i < px.size(); ++i)
    px[i] = i % 7 == 0 ? std::uint8_t(rng()) : std::uint8_t(i / 3000 * 9);
  const std::string path = temp_file("giflib.gif");
  int err = 0;
  GifFileType* f = EGifOpenFileName(path.c_str(), false, &err);
  ASSERT_TRUE(f);
  std::vector<GifColorType> grey(256);
  for (int i = 0; i < 256; ++i)
    grey[std::size_t(i)] = {GifByteType(i), GifByteType(i), GifByteType(i)};
  ColorMapObject* map = GifMakeMapObject(256, grey.data());
  ASSERT_EQ(EGifPutScreenDesc(f, w, h, 8, 0, map), GIF_OK);
  ASSERT_EQ(EGifPutImageDesc(f, 0, 0, w, h, false, nullptr), GIF_OK);
  for (int y = 0; y < h; ++y) ASSERT_EQ(EGifPutLine(f, px.data() + y * w, w), GIF_OK);
  ASSERT_EQ(EGifCloseFile(f, &err), GIF_OK);
  GifFreeMapObject(map);
  // The image data: after the header, screen, palette and image descriptor, the minimum code
  // size and the sub-blocks.
  std::ifstream in(path, std::ios::binary);
  const Bytes file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(path);
  std::size_t pos = 13 + 3 * 256;
  while (file.at(pos) == 0x21) {  // extensions
    pos += 2;
    while (file.at(pos)) pos += file[pos] + 1u;
    ++pos;
  }
  ASSERT_EQ(file.at(pos), 0x2C);
  pos += 10;
  ASSERT_EQ(file.at(pos++), 8);
  Bytes codes;
  while (file.at(pos)) {
    codes.insert(codes.end(), file.begin() + std::ptrdiff_t(pos + 1),
                 file.begin() + std::ptrdiff_t(pos + 1 + file[pos]));
    pos += file[pos] + 1u;
  }
  EXPECT_EQ(lzw_decode(codes), px);
}

TEST(StudyCodecs, BadStreamsAreErrorsNamingTheCodec) {
  const auto fails = [](Method m, const Bytes& s, std::size_t max, const char* what) {
    try {
      decode(m, s, max);
      ADD_FAILURE() << method_name(m) << ": no error for " << what;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(method_name(m)) + "_decode"),
                std::string::npos)
          << e.what();
    }
  };
  fails(Method::Rle, {}, 100, "empty");
  fails(Method::Rle, {7, 1}, 100, "bad mode");
  fails(Method::Rle, {1, 0xC5}, 100, "count without byte");
  fails(Method::Rle, {1, 0xC0, 3}, 100, "zero run");
  fails(Method::Rle, {1, 0xFF, 1, 0xFF, 1}, 100, "beyond the limit");
  const Bytes h = huffman_encode(text("ABRACADABRA"));
  fails(Method::Huffman, Bytes(h.begin(), h.begin() + 100), 100, "short header");
  fails(Method::Huffman, Bytes(h.begin(), h.end() - 1), 100, "truncated codes");
  Bytes big = h;
  big[7] = 1;  // 2^56 bytes
  fails(Method::Huffman, big, 1000, "a stated length beyond the limit");
  Bytes not_prefix = h;
  for (int i = 8; i < 136; ++i) not_prefix[std::size_t(i)] = 0x11;  // 256 codes of one bit
  fails(Method::Huffman, not_prefix, 100, "lengths that are no prefix code");
  const Bytes l = lzw_encode(text("TOBEORNOTTOBEORTOBEORNOT"));
  fails(Method::Lzw, Bytes(l.begin(), l.end() - 2), 100, "no end code");
  fails(Method::Lzw, {0xFF, 0xFF, 0xFF}, 100, "an undefined first code");
  fails(Method::Lzw, lzw_encode(Bytes(5000, 'a')), 1000, "beyond the limit");
}

}  // namespace
}  // namespace vc::io::compression
