#pragma once
// The compression chapter's study codecs, written to be read: run-length coding in the PCX
// style, canonical Huffman coding of bytes, and LZW as GIF codes it. Each encodes a byte
// string and decodes it back; decoders check every field, never read past the input, and stop
// at `max_bytes` of output (vc::Error BadFormat naming the codec and what is wrong).
//
// RLE (PCX): a byte 0xC0 | n (n = 1..63) says "the next byte, n times"; any other byte is
//   itself. Bytes of 0xC0 and above need a run of one, so random data grows by up to 2×: the
//   stream's first byte says 1 for RLE or 0 for the raw copy the encoder falls back to when
//   RLE would be larger.
// Huffman: the original length (u64, little-endian), the 256 code lengths (4 bits each, 0 for
//   an absent byte; at most 15, limited as JPEG's Annex K.3 does), then the codes, most
//   significant bit first. Codes are canonical (DEFLATE's rule: shorter codes first, then
//   by byte value), so the lengths alone define them.
// LZW (GIF's variant, minimum code size 8): codes of 9 to 12 bits, least significant bit
//   first; 256 clears the table, 257 ends the data; a new code after every code but the
//   first after a clear; the width grows when the next code needs another bit, and the
//   encoder clears when all 4096 codes are taken. The codes are exactly the image data of a
//   GIF whose pixels are the bytes (tests decode them with giflib).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace vc::io::compression {

enum class Method { Rle, Huffman, Lzw };
// "rle", "huffman", "lzw".
bool parse_method(std::string_view name, Method& out);
std::string_view method_name(Method m);

constexpr std::size_t kDefaultMaxBytes = std::size_t(1) << 30;

std::vector<std::uint8_t> rle_encode(std::span<const std::uint8_t> data);
std::vector<std::uint8_t> rle_decode(std::span<const std::uint8_t> stream,
                                     std::size_t max_bytes = kDefaultMaxBytes);

std::vector<std::uint8_t> huffman_encode(std::span<const std::uint8_t> data);
std::vector<std::uint8_t> huffman_decode(std::span<const std::uint8_t> stream,
                                         std::size_t max_bytes = kDefaultMaxBytes);
// The code lengths huffman_encode gives each byte value for data (0: absent), at most 15.
std::vector<int> huffman_code_lengths(std::span<const std::uint8_t> data);

std::vector<std::uint8_t> lzw_encode(std::span<const std::uint8_t> data);
std::vector<std::uint8_t> lzw_decode(std::span<const std::uint8_t> stream,
                                     std::size_t max_bytes = kDefaultMaxBytes);

std::vector<std::uint8_t> encode(Method m, std::span<const std::uint8_t> data);
std::vector<std::uint8_t> decode(Method m, std::span<const std::uint8_t> stream,
                                 std::size_t max_bytes = kDefaultMaxBytes);

}  // namespace vc::io::compression
