#pragma once
// Freeman chain codes of closed 8-connected boundaries, in the course's convention:
//
//     7 0 1        0 = up (−y), then clockwise on the screen (y points down):
//     6 · 2        1 up-right, 2 right, 3 down-right, 4 down, 5 down-left, 6 left, 7 up-left.
//     5 4 3
//
// OpenCV 1.x's CV_CHAIN_CODE (Freeman's original) starts at 0 = right and counts
// counter-clockwise on the screen (1 = up-right, 2 = up, …): course = (2 − freeman) mod 8, and
// freeman = (2 − course) mod 8 (to_opencv_freeman / from_opencv_freeman).
//
// Even codes are edge steps (length 1), odd codes diagonal steps (length √2): the perimeter is
// E + √2·D. The differential code d_i = (c_i − c_{i−1}) mod 8 (cyclic, d_0 from the last code)
// does not change when the shape is rotated by a multiple of 45°; the normalised form is its
// rotation that is least in lexicographic order, which does not depend on the start pixel.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "vc/raster/geometry.hpp"

namespace vc::imgproc {

using ChainCode = std::vector<std::uint8_t>;

// The course direction of a unit step (dx, dy) (|dx|, |dy| <= 1, not both 0); throws otherwise.
std::uint8_t chain_direction(Index dx, Index dy);
// The step of a course direction 0..7.
raster::Point chain_step(std::uint8_t code);

// The chain code of a closed boundary given as its pixels in order (each 8-adjacent to the
// next, the last to the first): one code per step, the closing one included. A boundary of one
// pixel has an empty code; two pixels give two opposite codes.
ChainCode chain_code(std::span<const raster::Point> boundary);
// The boundary's pixels from a start pixel and its code (the inverse of chain_code, without
// repeating the start pixel at the end).
std::vector<raster::Point> chain_points(raster::Point start, const ChainCode& code);

ChainCode differential_chain_code(const ChainCode& code);
// The rotation of code that is least in lexicographic order (O(n)).
ChainCode normalise_chain_code(const ChainCode& code);
// True when the two codes describe the same closed boundary up to the start pixel (one is a
// rotation of the other); with rotation_invariant, also up to rotations by multiples of 45°
// (their differential codes are compared).
bool same_chain(const ChainCode& a, const ChainCode& b, bool rotation_invariant = false);

// E + √2·D: the length of the closed chain.
double chain_perimeter(const ChainCode& code);
// The area enclosed by the polygon through the pixel centres (shoelace formula), positive for a
// chain that runs clockwise on the screen. The area of a blob's pixels is larger: the polygon
// through the centres of its boundary pixels leaves out half a boundary pixel (about P / 2 + 1
// for a convex blob; see the docs).
double chain_area(const ChainCode& code);

std::uint8_t to_opencv_freeman(std::uint8_t course_code);
std::uint8_t from_opencv_freeman(std::uint8_t freeman_code);
// The code as a string of digits "0".."7".
std::string to_string(const ChainCode& code);

}  // namespace vc::imgproc
