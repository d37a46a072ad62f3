// The study JPEG encoder (jpeg_study.hpp): each stage of T.81's baseline process in the order
// the course draws it.
#include "vc/io/compression/jpeg_study.hpp"

#include <algorithm>
#include <cmath>

#include "vc/core/error.hpp"

namespace vc::io::compression {
namespace {

// Annex K, tables K.1 and K.2 (row-major).
constexpr std::array<int, 64> kLuminance = {
    16, 11, 10, 16, 24,  40,  51,  61,  12, 12, 14, 19, 26,  58,  60,  55,
    14, 13, 16, 24, 40,  57,  69,  56,  14, 17, 22, 29, 51,  87,  80,  62,
    18, 22, 37, 56, 68,  109, 103, 77,  24, 35, 55, 64, 81,  104, 113, 92,
    49, 64, 78, 87, 103, 121, 120, 101, 72, 92, 95, 98, 112, 100, 103, 99};
constexpr std::array<int, 64> kChrominance = {
    17, 18, 24, 47, 99, 99, 99, 99, 18, 21, 26, 66, 99, 99, 99, 99, 24, 26, 56, 99, 99, 99,
    99, 99, 47, 66, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99,
    99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99};

// Annex K.3: the Huffman tables as counts of codes per length 1..16 and the symbols in order.
struct HuffmanSpec {
  std::array<std::uint8_t, 16> bits;
  std::vector<std::uint8_t> values;
};
const HuffmanSpec kDcLuminance = {{0, 1, 5, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0},
                                  {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}};
const HuffmanSpec kDcChrominance = {{0, 3, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0},
                                    {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}};
const HuffmanSpec kAcLuminance = {
    {0, 2, 1, 3, 3, 2, 4, 3, 5, 5, 4, 4, 0, 0, 1, 0x7d},
    {0x01, 0x02, 0x03, 0x00, 0x04, 0x11, 0x05, 0x12, 0x21, 0x31, 0x41, 0x06, 0x13, 0x51, 0x61,
     0x07, 0x22, 0x71, 0x14, 0x32, 0x81, 0x91, 0xa1, 0x08, 0x23, 0x42, 0xb1, 0xc1, 0x15, 0x52,
     0xd1, 0xf0, 0x24, 0x33, 0x62, 0x72, 0x82, 0x09, 0x0a, 0x16, 0x17, 0x18, 0x19, 0x1a, 0x25,
     0x26, 0x27, 0x28, 0x29, 0x2a, 0x34, 0x35, 0x36, 0x37, 0x38, 0x39, 0x3a, 0x43, 0x44, 0x45,
     0x46, 0x47, 0x48, 0x49, 0x4a, 0x53, 0x54, 0x55, 0x56, 0x57, 0x58, 0x59, 0x5a, 0x63, 0x64,
     0x65, 0x66, 0x67, 0x68, 0x69, 0x6a, 0x73, 0x74, 0x75, 0x76, 0x77, 0x78, 0x79, 0x7a, 0x83,
     0x84, 0x85, 0x86, 0x87, 0x88, 0x89, 0x8a, 0x92, 0x93, 0x94, 0x95, 0x96, 0x97, 0x98, 0x99,
     0x9a, 0xa2, 0xa3, 0xa4, 0xa5, 0xa6, 0xa7, 0xa8, 0xa9, 0xaa, 0xb2, 0xb3, 0xb4, 0xb5, 0xb6,
     0xb7, 0xb8, 0xb9, 0xba, 0xc2, 0xc3, 0xc4, 0xc5, 0xc6, 0xc7, 0xc8, 0xc9, 0xca, 0xd2, 0xd3,
     0xd4, 0xd5, 0xd6, 0xd7, 0xd8, 0xd9, 0xda, 0xe1, 0xe2, 0xe3, 0xe4, 0xe5, 0xe6, 0xe7, 0xe8,
     0xe9, 0xea, 0xf1, 0xf2, 0xf3, 0xf4, 0xf5, 0xf6, 0xf7, 0xf8, 0xf9, 0xfa}};
const HuffmanSpec kAcChrominance = {
    {0, 2, 1, 2, 4, 4, 3, 4, 7, 5, 4, 4, 0, 1, 2, 0x77},
    {0x00, 0x01, 0x02, 0x03, 0x11, 0x04, 0x05, 0x21, 0x31, 0x06, 0x12, 0x41, 0x51, 0x07, 0x61,
     0x71, 0x13, 0x22, 0x32, 0x81, 0x08, 0x14, 0x42, 0x91, 0xa1, 0xb1, 0xc1, 0x09, 0x23, 0x33,
     0x52, 0xf0, 0x15, 0x62, 0x72, 0xd1, 0x0a, 0x16, 0x24, 0x34, 0xe1, 0x25, 0xf1, 0x17, 0x18,
     0x19, 0x1a, 0x26, 0x27, 0x28, 0x29, 0x2a, 0x35, 0x36, 0x37, 0x38, 0x39, 0x3a, 0x43, 0x44,
     0x45, 0x46, 0x47, 0x48, 0x49, 0x4a, 0x53, 0x54, 0x55, 0x56, 0x57, 0x58, 0x59, 0x5a, 0x63,
     0x64, 0x65, 0x66, 0x67, 0x68, 0x69, 0x6a, 0x73, 0x74, 0x75, 0x76, 0x77, 0x78, 0x79, 0x7a,
     0x82, 0x83, 0x84, 0x85, 0x86, 0x87, 0x88, 0x89, 0x8a, 0x92, 0x93, 0x94, 0x95, 0x96, 0x97,
     0x98, 0x99, 0x9a, 0xa2, 0xa3, 0xa4, 0xa5, 0xa6, 0xa7, 0xa8, 0xa9, 0xaa, 0xb2, 0xb3, 0xb4,
     0xb5, 0xb6, 0xb7, 0xb8, 0xb9, 0xba, 0xc2, 0xc3, 0xc4, 0xc5, 0xc6, 0xc7, 0xc8, 0xc9, 0xca,
     0xd2, 0xd3, 0xd4, 0xd5, 0xd6, 0xd7, 0xd8, 0xd9, 0xda, 0xe2, 0xe3, 0xe4, 0xe5, 0xe6, 0xe7,
     0xe8, 0xe9, 0xea, 0xf2, 0xf3, 0xf4, 0xf5, 0xf6, 0xf7, 0xf8, 0xf9, 0xfa}};

// Code and length of every symbol (T.81 Annex C: codes of each length consecutive).
struct HuffmanCodes {
  std::array<std::uint16_t, 256> code{};
  std::array<std::uint8_t, 256> length{};
};
HuffmanCodes make_codes(const HuffmanSpec& spec) {
  HuffmanCodes c;
  std::uint32_t code = 0;
  std::size_t k = 0;
  for (int len = 1; len <= 16; ++len) {
    for (int i = 0; i < spec.bits[std::size_t(len - 1)]; ++i, ++k) {
      c.code[spec.values[k]] = std::uint16_t(code++);
      c.length[spec.values[k]] = std::uint8_t(len);
    }
    code <<= 1;
  }
  return c;
}

// The cosine matrix of the separable DCT: A[u][x] = ½ C(u) cos((2x+1)uπ/16).
std::array<float, 64> cosine_matrix() {
  std::array<float, 64> a{};
  for (int u = 0; u < 8; ++u)
    for (int x = 0; x < 8; ++x)
      a[std::size_t(u * 8 + x)] =
          float(0.5 * (u == 0 ? std::sqrt(0.5) : 1.0) * std::cos((2 * x + 1) * u * M_PI / 16));
  return a;
}

// Entropy-coded data: bits MSB first, 0xFF followed by a stuffed 0x00, padded with ones.
class BitSink {
 public:
  explicit BitSink(std::vector<std::uint8_t>& out) : out_(out) {}
  void put(std::uint32_t bits, int n) {
    for (int i = n - 1; i >= 0; --i) {
      acc_ = std::uint8_t(acc_ << 1 | ((bits >> i) & 1u));
      if (++filled_ == 8) emit();
    }
  }
  void flush() {
    while (filled_ != 0) put(1, 1);
  }

 private:
  void emit() {
    out_.push_back(acc_);
    if (acc_ == 0xFF) out_.push_back(0);
    acc_ = 0, filled_ = 0;
  }
  std::vector<std::uint8_t>& out_;
  std::uint8_t acc_ = 0;
  int filled_ = 0;
};

// The magnitude category of v (T.81 F.1.2.1.1) and its additional bits (negative values as
// v − 1 in the low bits).
int category(int v) {
  int n = 0;
  for (int a = std::abs(v); a; a >>= 1) ++n;
  return n;
}
std::uint32_t magnitude_bits(int v, int n) {
  return std::uint32_t(v >= 0 ? v : v + (1 << n) - 1) & ((1u << n) - 1);
}

void put_u16(std::vector<std::uint8_t>& o, int v) {
  o.push_back(std::uint8_t(v >> 8));
  o.push_back(std::uint8_t(v));
}

// One component's samples, padded by replication to whole blocks of its MCU grid.
struct Plane {
  Index w = 0, h = 0;
  std::vector<float> v;
  float at(Index x, Index y) const {
    return v[std::size_t(std::min(y, h - 1) * w + std::min(x, w - 1))];
  }
};

}  // namespace

const std::array<int, 64> kZigzag = {
    0,  1,  8,  16, 9,  2,  3,  10, 17, 24, 32, 25, 18, 11, 4,  5,  12, 19, 26, 33, 40, 48,
    41, 34, 27, 20, 13, 6,  7,  14, 21, 28, 35, 42, 49, 56, 57, 50, 43, 36, 29, 22, 15, 23,
    30, 37, 44, 51, 58, 59, 52, 45, 38, 31, 39, 46, 53, 60, 61, 54, 47, 55, 62, 63};

Block dct8x8_reference(const Block& f) {
  Block out{};
  for (int v = 0; v < 8; ++v)
    for (int u = 0; u < 8; ++u) {
      double s = 0;
      for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
          s += f[std::size_t(y * 8 + x)] * std::cos((2 * x + 1) * u * M_PI / 16) *
               std::cos((2 * y + 1) * v * M_PI / 16);
      const double cu = u == 0 ? std::sqrt(0.5) : 1.0, cv = v == 0 ? std::sqrt(0.5) : 1.0;
      out[std::size_t(v * 8 + u)] = float(0.25 * cu * cv * s);
    }
  return out;
}

Block dct8x8(const Block& f) {
  static const std::array<float, 64> a = cosine_matrix();
  Block t{}, out{};
  for (int y = 0; y < 8; ++y)  // rows: t = f · Aᵀ
    for (int u = 0; u < 8; ++u) {
      float s = 0;
      for (int x = 0; x < 8; ++x) s += f[std::size_t(y * 8 + x)] * a[std::size_t(u * 8 + x)];
      t[std::size_t(y * 8 + u)] = s;
    }
  for (int v = 0; v < 8; ++v)  // columns: out = A · t
    for (int u = 0; u < 8; ++u) {
      float s = 0;
      for (int y = 0; y < 8; ++y) s += a[std::size_t(v * 8 + y)] * t[std::size_t(y * 8 + u)];
      out[std::size_t(v * 8 + u)] = s;
    }
  return out;
}

Block idct8x8(const Block& F) {
  static const std::array<float, 64> a = cosine_matrix();
  Block t{}, out{};
  for (int v = 0; v < 8; ++v)  // rows: t = F · A
    for (int x = 0; x < 8; ++x) {
      float s = 0;
      for (int u = 0; u < 8; ++u) s += F[std::size_t(v * 8 + u)] * a[std::size_t(u * 8 + x)];
      t[std::size_t(v * 8 + x)] = s;
    }
  for (int y = 0; y < 8; ++y)  // columns: out = Aᵀ · t
    for (int x = 0; x < 8; ++x) {
      float s = 0;
      for (int v = 0; v < 8; ++v) s += a[std::size_t(v * 8 + y)] * t[std::size_t(v * 8 + x)];
      out[std::size_t(y * 8 + x)] = s;
    }
  return out;
}

std::array<int, 64> quant_table(bool chroma, int quality) {
  check_arg(quality >= 1 && quality <= 100, "quant_table", "quality", "must be in 1..100");
  const int scale = quality < 50 ? 5000 / quality : 200 - 2 * quality;
  std::array<int, 64> q{};
  const auto& base = chroma ? kChrominance : kLuminance;
  for (int i = 0; i < 64; ++i)
    q[std::size_t(i)] = std::clamp((base[std::size_t(i)] * scale + 50) / 100, 1, 255);
  return q;
}

std::vector<std::uint8_t> jpeg_study_encode(ImageView<const u8> img, const JpegStudyOptions& o) {
  constexpr const char* kOp = "jpeg_study_encode";
  check_arg(!img.empty(), kOp, "image", "is empty");
  check_arg(img.channels() == 1 || img.channels() == 3, kOp, "image",
            "needs 1 (grey) or 3 (RGB) channels");
  check_arg(img.width() <= 65535 && img.height() <= 65535, kOp, "image",
            "is larger than JPEG's 65535 × 65535");
  const int nc = img.channels();
  const bool sub = o.subsample && nc == 3;
  const std::array<int, 64> qt[2] = {quant_table(false, o.quality), quant_table(true, o.quality)};

  // 1. Colour transform (JFIF): Y, Cb, Cr in 0..255, rounded as libjpeg stores them.
  const Index W = img.width(), H = img.height();
  Plane planes[3];
  for (int c = 0; c < nc; ++c) planes[c] = {W, H, std::vector<float>(std::size_t(W * H))};
  for (Index y = 0; y < H; ++y) {
    const u8* p = img.row(y);
    for (Index x = 0; x < W; ++x) {
      const std::size_t i = std::size_t(y * W + x);
      if (nc == 1) {
        planes[0].v[i] = p[x];
        continue;
      }
      const float r = p[3 * x], g = p[3 * x + 1], b = p[3 * x + 2];
      const auto store = [](float v) { return std::clamp(std::nearbyint(v), 0.f, 255.f); };
      planes[0].v[i] = store(0.299f * r + 0.587f * g + 0.114f * b);
      planes[1].v[i] = store(-0.168736f * r - 0.331264f * g + 0.5f * b + 128);
      planes[2].v[i] = store(0.5f * r - 0.418688f * g - 0.081312f * b + 128);
    }
  }
  // 2. Chroma subsampling 4:2:0: the mean of each 2 × 2 (edges replicated), rounded.
  if (sub)
    for (int c = 1; c < 3; ++c) {
      Plane s{(W + 1) / 2, (H + 1) / 2, {}};
      s.v.resize(std::size_t(s.w * s.h));
      for (Index y = 0; y < s.h; ++y)
        for (Index x = 0; x < s.w; ++x)
          s.v[std::size_t(y * s.w + x)] =
              std::floor((planes[c].at(2 * x, 2 * y) + planes[c].at(2 * x + 1, 2 * y) +
                          planes[c].at(2 * x, 2 * y + 1) + planes[c].at(2 * x + 1, 2 * y + 1) + 2) /
                         4);
      planes[c] = std::move(s);
    }

  // Headers: SOI, JFIF APP0, the two quantisation tables (zig-zag order), SOF0, the Huffman
  // tables, SOS.
  std::vector<std::uint8_t> out = {0xFF, 0xD8, 0xFF, 0xE0, 0, 16, 'J', 'F', 'I', 'F',
                                   0,    1,    1,    0,    0, 1,  0,   1,   0,   0};
  const int ntables = nc == 3 ? 2 : 1;
  out.insert(out.end(), {0xFF, 0xDB});
  put_u16(out, 2 + 65 * ntables);
  for (int t = 0; t < ntables; ++t) {
    out.push_back(std::uint8_t(t));
    for (int k = 0; k < 64; ++k)
      out.push_back(std::uint8_t(qt[t][std::size_t(kZigzag[std::size_t(k)])]));
  }
  out.insert(out.end(), {0xFF, 0xC0});
  put_u16(out, 8 + 3 * nc);
  out.push_back(8);
  put_u16(out, int(H));
  put_u16(out, int(W));
  out.push_back(std::uint8_t(nc));
  for (int c = 0; c < nc; ++c) {
    out.push_back(std::uint8_t(c + 1));
    out.push_back(c == 0 && sub ? 0x22 : 0x11);
    out.push_back(c == 0 ? 0 : 1);
  }
  const HuffmanSpec* specs[4] = {&kDcLuminance, &kAcLuminance, &kDcChrominance, &kAcChrominance};
  const std::uint8_t classes[4] = {0x00, 0x10, 0x01, 0x11};
  for (int t = 0; t < 2 * ntables; ++t) {
    out.insert(out.end(), {0xFF, 0xC4});
    put_u16(out, 2 + 1 + 16 + int(specs[t]->values.size()));
    out.push_back(classes[t]);
    out.insert(out.end(), specs[t]->bits.begin(), specs[t]->bits.end());
    out.insert(out.end(), specs[t]->values.begin(), specs[t]->values.end());
  }
  out.insert(out.end(), {0xFF, 0xDA});
  put_u16(out, 6 + 2 * nc);
  out.push_back(std::uint8_t(nc));
  for (int c = 0; c < nc; ++c) {
    out.push_back(std::uint8_t(c + 1));
    out.push_back(c == 0 ? 0x00 : 0x11);
  }
  out.insert(out.end(), {0, 63, 0});

  // 3–6. Per MCU, per block: level shift, DCT, quantisation, zig-zag, then DC difference and
  // AC runs Huffman-coded.
  const HuffmanCodes dc[2] = {make_codes(kDcLuminance), make_codes(kDcChrominance)};
  const HuffmanCodes ac[2] = {make_codes(kAcLuminance), make_codes(kAcChrominance)};
  BitSink bits(out);
  int previous_dc[3] = {0, 0, 0};
  const auto code_block = [&](int c, Index bx, Index by) {
    Block f;
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) f[std::size_t(y * 8 + x)] = planes[c].at(bx + x, by + y) - 128;
    const Block F = dct8x8(f);
    const int t = c == 0 ? 0 : 1;
    int zz[64];
    for (int k = 0; k < 64; ++k) {
      const int i = kZigzag[std::size_t(k)];
      zz[k] = int(std::lround(F[std::size_t(i)] / float(qt[t][std::size_t(i)])));
    }
    const int diff = zz[0] - previous_dc[c];
    previous_dc[c] = zz[0];
    const int n = category(diff);
    bits.put(dc[t].code[std::size_t(n)], dc[t].length[std::size_t(n)]);
    bits.put(magnitude_bits(diff, n), n);
    int run = 0;
    for (int k = 1; k < 64; ++k) {
      if (zz[k] == 0) {
        ++run;
        continue;
      }
      for (; run > 15; run -= 16) bits.put(ac[t].code[0xF0], ac[t].length[0xF0]);  // ZRL
      const int m = category(zz[k]);
      const int sym = run << 4 | m;
      bits.put(ac[t].code[std::size_t(sym)], ac[t].length[std::size_t(sym)]);
      bits.put(magnitude_bits(zz[k], m), m);
      run = 0;
    }
    if (run > 0) bits.put(ac[t].code[0x00], ac[t].length[0x00]);  // EOB
  };
  const Index mcu = sub ? 16 : 8;
  for (Index my = 0; my < H; my += mcu)
    for (Index mx = 0; mx < W; mx += mcu) {
      if (sub) {
        for (Index dy = 0; dy < 16; dy += 8)
          for (Index dx = 0; dx < 16; dx += 8) code_block(0, mx + dx, my + dy);
        code_block(1, mx / 2, my / 2);
        code_block(2, mx / 2, my / 2);
      } else {
        for (int c = 0; c < nc; ++c) code_block(c, mx, my);
      }
    }
  bits.flush();
  out.insert(out.end(), {0xFF, 0xD9});
  return out;
}

}  // namespace vc::io::compression
