#pragma once
// Template matching: a score for every placement of the template T (w × h) over the image I,
// as cv::matchTemplate. The result is f32 of size (W - w + 1) × (H - h + 1), one channel;
// score(x, y) compares T with the window I(x .. x+w-1, y .. y+h-1), summed over channels:
//   SqDiff        Σ (T - I)²
//   SqDiffNormed  Σ (T - I)² / sqrt(Σ T² · Σ I²)
//   CCorr         Σ T · I
//   CCorrNormed   Σ T · I / sqrt(Σ T² · Σ I²)
//   CCoeff        Σ T' · I'   with T' = T - mean(T), I' = I - mean(window) (per channel)
//   CCoeffNormed  Σ T' · I' / sqrt(Σ T'² · Σ I'²)
//   Sad           Σ |T - I|  (sum of absolute differences; not in OpenCV)
// Best match: minimum for SqDiff*, Sad; maximum for the others. Normalised scores follow
// OpenCV's conventions where the denominator vanishes (a flat window): 0, or 1 for
// SqDiffNormed; a CCoeffNormed with a flat template gives 1 everywhere.
//
// Σ T · I is computed directly (exact 32-bit integers for u8, SIMD) or, for large templates,
// by FFT correlation (a real 2D FFT in double); MatchPath::Auto weighs the two by a cost model
// (on 1080p the FFT from about 20 × 20 for u8, 16 × 16 for f32). Window sums come from
// integral images in double. Other terms are double; the result is rounded to f32 once.
// u8 and f32 images; the template must have the image's type and channel count and fit in it.
// Source: Lewis, "Fast normalized cross-correlation", Vision Interface (1995).

#include <optional>
#include <string_view>
#include <vector>

#include "vc/core/image.hpp"

namespace vc::imgproc {

enum class MatchMethod { SqDiff, SqDiffNormed, CCorr, CCorrNormed, CCoeff, CCoeffNormed, Sad };

enum class MatchPath { Auto, Direct, Fft };

template <PixelType T>
Image<f32> match_template(ImageView<const T> image, ImageView<const T> templ, MatchMethod method,
                          MatchPath path = MatchPath::Auto);

// The general path that match_template's fast paths are tested against: each channel as a
// whole plane, Σ T·I into an image-sized accumulator (double), window sums from integral
// images. match_template runs direct matching (not SAD) per band of output rows instead: for
// u8 with exact integer sums, the same scores bit for bit; for f32 with the window sums slid
// in double (within double rounding of the integral differences).
template <PixelType T>
Image<f32> match_template_reference(ImageView<const T> image, ImageView<const T> templ,
                                    MatchMethod method, MatchPath path = MatchPath::Auto);

// True when smaller scores are better (SqDiff, SqDiffNormed, Sad).
constexpr bool lower_is_better(MatchMethod m) {
  return m == MatchMethod::SqDiff || m == MatchMethod::SqDiffNormed || m == MatchMethod::Sad;
}

struct Match {
  Index x = 0, y = 0;  // top-left of the template in the image
  float score = 0;
};

struct MinMaxLoc {
  Match min, max;  // first occurrence in row-major order, as cv::minMaxLoc
};
MinMaxLoc min_max_loc(ImageView<const f32> scores);

// Up to `count` best matches, best first, each at least suppress_w × suppress_h apart
// (non-maximum suppression: a match removes every candidate whose top-left is within
// (suppress_w - 1, suppress_h - 1) of it — typically the template size, so boxes do not overlap
// more than they touch). Ties go to the first in row-major order.
std::vector<Match> best_matches(ImageView<const f32> scores, MatchMethod method, int count,
                                Index suppress_w, Index suppress_h);

// Parses "sqdiff", "sqdiff-normed", "ccorr", "ccorr-normed", "ccoeff", "ccoeff-normed", "sad".
std::optional<MatchMethod> parse_match_method(std::string_view name);

}  // namespace vc::imgproc
