#pragma once
// Look-up tables: dst(x, y, c) = table[src(x, y, c)], the fastest form of any point
// operation on integer images (cv::LUT for u8; u16 tables have 65536 entries).

#include <span>
#include <string>
#include <vector>

#include "vc/core/image.hpp"

namespace vc::imgproc {

// Applies a 256-entry table to every channel of a u8 image. table.size() must be 256 (or
// 256 × channels, entry table[v * channels + c] for channel c, as cv::LUT with a
// multi-channel table). src and dst may be the same view (in place).
void apply_lut(ImageView<const u8> src, ImageView<u8> dst, std::span<const u8> table);
Image<u8> apply_lut(ImageView<const u8> src, std::span<const u8> table);

// The same for u16 images with a 65536-entry table (or 65536 × channels).
void apply_lut(ImageView<const u16> src, ImageView<u16> dst, std::span<const u16> table);
Image<u16> apply_lut(ImageView<const u16> src, std::span<const u16> table);

// Scalar reference of apply_lut (one pixel at a time, one thread): what the fast path
// (rows split over threads; u8 as 64-byte vectors through AVX-512 VBMI byte permutes where
// the CPU has them) is tested against.
template <class T>
void apply_lut_reference(ImageView<const T> src, ImageView<T> dst, std::span<const T> table);

// Reads a table from a text file: whitespace- or comma-separated integers, exactly
// `entries` of them (256 for u8, 65536 for u16), each in [0, max_value]. Throws vc::Error
// (BadFormat) naming the file when the count or a value is wrong.
std::vector<int> read_lut_file(const std::string& path, std::size_t entries, int max_value);

}  // namespace vc::imgproc
