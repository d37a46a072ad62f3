// Freeman chain codes in the course's convention (chain_code.hpp).
#include "vc/imgproc/chain_code.hpp"

#include <algorithm>
#include <cmath>

#include "vc/core/error.hpp"

namespace vc::imgproc {

namespace {
constexpr Index kDx[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr Index kDy[8] = {-1, -1, 0, 1, 1, 1, 0, -1};

// The start of the lexicographically least rotation: the two-candidate scan (Shiloach's
// minimum-expression algorithm), O(n): candidates i < j are compared k symbols deep, and the
// loser skips past the compared stretch.
std::size_t least_rotation(const ChainCode& s) {
  const std::size_t n = s.size();
  std::size_t i = 0, j = 1, k = 0;
  while (i < n && j < n && k < n) {
    const std::uint8_t a = s[(i + k) % n], b = s[(j + k) % n];
    if (a == b) {
      ++k;
      continue;
    }
    if (a > b)
      i += k + 1;
    else
      j += k + 1;
    if (i == j) ++j;
    k = 0;
  }
  return n ? std::min(i, j) % n : 0;
}
}  // namespace

std::uint8_t chain_direction(Index dx, Index dy) {
  for (int d = 0; d < 8; ++d)
    if (kDx[d] == dx && kDy[d] == dy) return std::uint8_t(d);
  throw_invalid("chain_code", "boundary", "consecutive pixels are not 8-adjacent");
}

raster::Point chain_step(std::uint8_t code) {
  check_arg(code < 8, "chain_step", "code", "must be 0..7");
  return {kDx[code], kDy[code]};
}

ChainCode chain_code(std::span<const raster::Point> boundary) {
  ChainCode c;
  if (boundary.size() < 2) return c;
  c.reserve(boundary.size());
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    const raster::Point a = boundary[i], b = boundary[(i + 1) % boundary.size()];
    c.push_back(chain_direction(b.x - a.x, b.y - a.y));
  }
  return c;
}

std::vector<raster::Point> chain_points(raster::Point start, const ChainCode& code) {
  std::vector<raster::Point> pts{start};
  for (std::size_t i = 0; i + 1 < code.size(); ++i) {
    const raster::Point s = chain_step(code[i]);
    pts.push_back({pts.back().x + s.x, pts.back().y + s.y});
  }
  return pts;
}

ChainCode differential_chain_code(const ChainCode& code) {
  ChainCode d(code.size());
  for (std::size_t i = 0; i < code.size(); ++i) {
    const std::uint8_t prev = code[(i + code.size() - 1) % code.size()];
    d[i] = std::uint8_t((code[i] + 8 - prev) % 8);
  }
  return d;
}

ChainCode normalise_chain_code(const ChainCode& code) {
  ChainCode r(code.size());
  const std::size_t k = least_rotation(code);
  for (std::size_t i = 0; i < code.size(); ++i) r[i] = code[(k + i) % code.size()];
  return r;
}

bool same_chain(const ChainCode& a, const ChainCode& b, bool rotation_invariant) {
  if (a.size() != b.size()) return false;
  if (rotation_invariant)
    return normalise_chain_code(differential_chain_code(a)) ==
           normalise_chain_code(differential_chain_code(b));
  return normalise_chain_code(a) == normalise_chain_code(b);
}

double chain_perimeter(const ChainCode& code) {
  Index even = 0, odd = 0;
  for (std::uint8_t c : code) (c % 2 ? odd : even) += 1;
  return double(even) + std::sqrt(2.0) * double(odd);
}

double chain_area(const ChainCode& code) {
  // Shoelace over the vertices visited from (0, 0): Σ x_i y_{i+1} − x_{i+1} y_i, halved.
  Index x = 0, y = 0, twice = 0;
  for (std::uint8_t c : code) {
    check_arg(c < 8, "chain_area", "code", "must be 0..7");
    const Index nx = x + kDx[c], ny = y + kDy[c];
    twice += x * ny - nx * y;
    x = nx;
    y = ny;
  }
  return double(twice) / 2;
}

std::uint8_t to_opencv_freeman(std::uint8_t c) {
  check_arg(c < 8, "to_opencv_freeman", "code", "must be 0..7");
  return std::uint8_t((10 - c) % 8);
}
std::uint8_t from_opencv_freeman(std::uint8_t f) {
  check_arg(f < 8, "from_opencv_freeman", "code", "must be 0..7");
  return std::uint8_t((10 - f) % 8);
}

std::string to_string(const ChainCode& code) {
  std::string s;
  s.reserve(code.size());
  for (std::uint8_t c : code) s.push_back(char('0' + c));
  return s;
}

}  // namespace vc::imgproc
