#pragma once
// Grey and binary morphology with flat structuring elements, as cv::erode, cv::dilate and
// cv::morphologyEx (byte for byte), and with non-flat ones as scipy.ndimage.grey_erosion and
// grey_dilation with `structure`.
//
// Flat, with element B (values ≠ 0) anchored at (ax, ay):
//   erode(I)(x, y)  = min over (i, j) in B of I(x + i − ax, y + j − ay)
//   dilate(I)(x, y) = max over (i, j) in B of I(x + i − ax, y + j − ay)
// Dilation uses B as it is, not reflected (OpenCV's convention; the textbook I ⊕ B reflects B:
// the same for symmetric elements). A binary image is one of 0 and 255 (or 0 and 1): erosion
// and dilation of it are binary erosion and dilation. Pixels outside the image come from the
// border mode; the default is a constant that never wins (the type's maximum for erosion, its
// minimum for dilation, −FLT_MAX… for f32: OpenCV's morphologyDefaultBorderValue), so the
// image's edge neither erodes nor dilates. Border::Wrap has no OpenCV counterpart (cv::erode
// refuses it) and is held to the reference only.
//
// iterations applies the operation n times (each with the border); as OpenCV, a rectangle
// applied n > 1 times is one application of the rectangle grown to w + (n−1)(w−1) ×
// h + (n−1)(h−1) with the anchor scaled by n (the same except near the edge for non-constant
// borders, which is why OpenCV's answer is the one to give). An element of 1 × 1 or 0
// iterations copies the image.
//
// Speed: rectangles are separable — each row's window minimum from a table of minima over
// power-of-two spans (⌈log2 w⌉ vector passes), then van Herk / Gil–Werman down the columns
// (3 vector operations per pixel whatever the height); other elements split into runs per row,
// each looked up in the same row table (2 lookups per run). All SIMD (Highway), split by rows
// over threads; the same bytes at any thread count, equal to the direct reference.
// Sources: van Herk, Pattern Recognit. Lett. 13 (1992); Gil & Werman, IEEE PAMI 15 (1993).

#include <optional>
#include <span>
#include <string_view>

#include "vc/core/border.hpp"
#include "vc/core/image.hpp"
#include "vc/imgproc/structuring_element.hpp"

namespace vc::imgproc {

enum class MorphOp {
  Erode,
  Dilate,
  Open,      // dilate(erode(I))
  Close,     // erode(dilate(I))
  Gradient,  // dilate(I) − erode(I)
  TopHat,    // I − open(I)
  BlackHat,  // close(I) − I
  HitMiss,   // erode(I, B₁) ∧ erode(¬I, B₋₁): u8, one channel (cv::MORPH_HITMISS)
  Boundary,  // I − erode(I): the inner boundary of the course (no OpenCV op)
};
std::string_view to_string(MorphOp op);
// "erode", "dilate", "open", "close", "gradient", "tophat", "blackhat", "hitmiss", "boundary".
std::optional<MorphOp> parse_morph_op(std::string_view name);

struct MorphBorder {
  Border mode = Border::Constant;
  // The constant of Border::Constant, saturated to the pixel type; none: the value that never
  // wins (see above).
  std::optional<double> value;
};

// src: u8, u16, s16 or f32, 1–4 channels (each channel on its own); dst the same shape and
// distinct from src (no overlap). iterations >= 0. The element needs a non-zero value, except
// for HitMiss, where an element with no 1 (or no −1) leaves that half out, and no value at all
// copies the image. Differences (Gradient, TopHat, BlackHat, Boundary) saturate.
template <PixelType T>
void erode(ImageView<const T> src, ImageView<T> dst, const StructuringElement& se,
           int iterations = 1, MorphBorder border = {});
template <PixelType T>
void dilate(ImageView<const T> src, ImageView<T> dst, const StructuringElement& se,
            int iterations = 1, MorphBorder border = {});
template <PixelType T>
void morphology(ImageView<const T> src, ImageView<T> dst, MorphOp op, const StructuringElement& se,
                int iterations = 1, MorphBorder border = {});
template <PixelType T>
Image<T> morphology(ImageView<const T> src, MorphOp op, const StructuringElement& se,
                    int iterations = 1, MorphBorder border = {});

namespace detail {
// The direct reference of one erosion (dilate = false) or dilation: every output pixel the
// extreme of its element's pixels, the border through border_index; one thread, no SIMD, no
// rectangle rewriting (one application of se).
template <PixelType T>
void morph_reference(ImageView<const T> src, ImageView<T> dst, const StructuringElement& se,
                     bool dilate, MorphBorder border = {});
}  // namespace detail

// Non-flat (grey-valued) erosion and dilation, as scipy.ndimage.grey_erosion /
// grey_dilation(input, footprint=F, structure=S, mode, cval) with origin 0:
//   grey_erode(I)(p)  = min over q in F of I(p + q − c) − S(q)
//   grey_dilate(I)(p) = max over q in F of I(p − q + c) + S(q)      (F and S reflected)
// with c = the element's anchor (scipy's origin 0 is the anchor at size / 2, also for even
// sizes, where scipy's dilation shifts its reflected footprint by one to keep that centre).
// F = the element's non-zero values, S = heights
// (width × height values, row-major). The border is Border::Reflect by default (scipy's
// 'reflect'); Constant uses cval. Computed in double, saturated to T. One channel.
template <PixelType T>
Image<T> grey_erode(ImageView<const T> src, const StructuringElement& footprint,
                    std::span<const float> heights, Border border = Border::Reflect,
                    double cval = 0);
template <PixelType T>
Image<T> grey_dilate(ImageView<const T> src, const StructuringElement& footprint,
                     std::span<const float> heights, Border border = Border::Reflect,
                     double cval = 0);

}  // namespace vc::imgproc
