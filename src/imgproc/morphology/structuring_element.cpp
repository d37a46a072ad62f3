// Structuring elements: OpenCV's shapes, scikit-image's disk and diamond, masks and text.
#include "vc/imgproc/structuring_element.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "checks.hpp"

namespace vc::imgproc {

namespace {

void check_size(const char* op, Index w, Index h) {
  check_arg(w >= 1 && h >= 1, op, "size", "must be at least 1 × 1");
  check_arg(w <= kMaxElementSize && h <= kMaxElementSize, op, "size",
            "must be at most " + std::to_string(kMaxElementSize) + " on a side");
}

raster::Point resolve_anchor(const char* op, raster::Point a, Index w, Index h) {
  if (a.x == -1 && a.y == -1) return {w / 2, h / 2};
  check_arg(a.x >= 0 && a.y >= 0 && a.x < w && a.y < h, op, "anchor",
            "must be inside the element (or (-1, -1) for the centre)");
  return a;
}

StructuringElement blank(Index w, Index h, raster::Point anchor) {
  StructuringElement se;
  se.width = w;
  se.height = h;
  se.anchor = anchor;
  se.values.assign(std::size_t(w * h), 0);
  return se;
}

[[noreturn]] void bad_text(std::string_view source, const std::string& why) {
  throw Error(ErrorCode::BadFormat, "parse_structuring_element", source, why);
}

}  // namespace

Index StructuringElement::count_nonzero() const {
  return Index(std::count_if(values.begin(), values.end(), [](std::int8_t v) { return v != 0; }));
}

bool StructuringElement::is_rectangle() const {
  return !values.empty() && count_nonzero() == Index(values.size());
}

StructuringElement structuring_element(MorphShape shape, Index width, Index height,
                                       raster::Point anchor) {
  const char* op = "structuring_element";
  check_size(op, width, height);
  anchor = resolve_anchor(op, anchor, width, height);
  if (width == 1 && height == 1) shape = MorphShape::Rect;
  StructuringElement se = blank(width, height, anchor);
  const Index r = height / 2, c = width / 2;
  const double inv_r2 = r ? 1.0 / double(r * r) : 0;
  for (Index i = 0; i < height; ++i) {
    Index j1 = 0, j2 = 0;
    if (shape == MorphShape::Rect || (shape == MorphShape::Cross && i == anchor.y)) {
      j2 = width;
    } else if (shape == MorphShape::Cross) {
      j1 = anchor.x;
      j2 = j1 + 1;
    } else {
      const Index dy = i - r;
      if (std::abs(dy) <= r) {
        // saturate_cast<int>: to nearest, ties to even.
        const Index dx =
            Index(std::nearbyint(double(c) * std::sqrt(double(r * r - dy * dy) * inv_r2)));
        j1 = std::max<Index>(c - dx, 0);
        j2 = std::min<Index>(c + dx + 1, width);
      }
    }
    for (Index j = j1; j < j2; ++j) se.values[std::size_t(i * width + j)] = 1;
  }
  return se;
}

namespace {
// A (2r + 1)² element centred on its middle cell, holding the offsets (dx, dy) where inside.
template <class Inside>
StructuringElement centred(const char* op, Index radius, Inside inside) {
  check_arg(radius >= 0 && 2 * radius + 1 <= kMaxElementSize, op, "radius",
            "must be in 0.." + std::to_string((kMaxElementSize - 1) / 2));
  const Index n = 2 * radius + 1;
  StructuringElement se = blank(n, n, {radius, radius});
  for (Index y = 0; y < n; ++y)
    for (Index x = 0; x < n; ++x)
      se.values[std::size_t(y * n + x)] = inside(x - radius, y - radius);
  return se;
}
}  // namespace

StructuringElement disk(Index radius) {
  return centred("disk", radius,
                 [radius](Index dx, Index dy) { return dx * dx + dy * dy <= radius * radius; });
}

StructuringElement diamond(Index radius) {
  return centred("diamond", radius,
                 [radius](Index dx, Index dy) { return std::abs(dx) + std::abs(dy) <= radius; });
}

StructuringElement structuring_element_from_mask(ImageView<const u8> mask, raster::Point anchor) {
  const char* op = "structuring_element_from_mask";
  detail::check_not_empty(op, mask, "mask");
  detail::check_channels(op, mask, 1, 1, "mask");
  check_size(op, mask.width(), mask.height());
  StructuringElement se =
      blank(mask.width(), mask.height(), resolve_anchor(op, anchor, mask.width(), mask.height()));
  for (Index y = 0; y < mask.height(); ++y)
    for (Index x = 0; x < mask.width(); ++x)
      se.values[std::size_t(y * mask.width() + x)] = mask.at(x, y) != 0;
  return se;
}

StructuringElement parse_structuring_element(std::string_view text, std::string_view source) {
  std::vector<std::vector<std::int8_t>> rows;
  raster::Point anchor{-1, -1};
  bool have_anchor = false;
  std::size_t line_no = 0, pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t'))
      line.remove_suffix(1);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    const std::string where = "line " + std::to_string(line_no);
    if (line.empty() || line.substr(0, 2) == "//") continue;
    if (line.substr(0, 6) == "anchor") {
      if (have_anchor || !rows.empty())
        bad_text(source, where + ": 'anchor' must come first, once");
      std::istringstream in{std::string(line.substr(6))};
      long long ax = 0, ay = 0;
      std::string rest;
      if (!(in >> ax >> ay) || (in >> rest)) bad_text(source, where + ": expected 'anchor X Y'");
      if (ax < 0 || ay < 0 || ax >= kMaxElementSize || ay >= kMaxElementSize)
        bad_text(source, where + ": anchor out of range");
      anchor = {Index(ax), Index(ay)};
      have_anchor = true;
      continue;
    }
    std::vector<std::int8_t> row;
    const bool separated = line.find_first_of(" \t,") != std::string_view::npos;
    if (separated) {
      std::size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == ',')) ++i;
        if (i >= line.size()) break;
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != ',') ++j;
        const std::string_view tok = line.substr(i, j - i);
        if (tok == "1")
          row.push_back(1);
        else if (tok == "0")
          row.push_back(0);
        else if (tok == "-1")
          row.push_back(-1);
        else
          bad_text(source, where + ": '" + std::string(tok.substr(0, 20)) + "' is not 1, 0 or -1");
        i = j;
      }
    } else {
      for (char ch : line) {
        if (ch == '1' || ch == '#' || ch == 'x')
          row.push_back(1);
        else if (ch == '0' || ch == '.')
          row.push_back(0);
        else if (ch == 'o')
          row.push_back(-1);
        else
          bad_text(source, where + ": unexpected character (cells are 1 # x, 0 ., o)");
      }
    }
    if (Index(row.size()) > kMaxElementSize || Index(rows.size()) >= kMaxElementSize)
      bad_text(source, where + ": element larger than " + std::to_string(kMaxElementSize));
    if (!rows.empty() && row.size() != rows[0].size())
      bad_text(source, where + ": rows have different lengths");
    rows.push_back(std::move(row));
  }
  if (rows.empty() || rows[0].empty()) bad_text(source, "no cells");
  const Index w = Index(rows[0].size()), h = Index(rows.size());
  if (have_anchor && (anchor.x >= w || anchor.y >= h))
    bad_text(source, "anchor is outside the element");
  StructuringElement se = blank(w, h, have_anchor ? anchor : raster::Point{w / 2, h / 2});
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x)
      se.values[std::size_t(y * w + x)] = rows[std::size_t(y)][std::size_t(x)];
  return se;
}

std::string to_string(const StructuringElement& se) {
  std::string s =
      "anchor " + std::to_string(se.anchor.x) + " " + std::to_string(se.anchor.y) + "\n";
  for (Index y = 0; y < se.height; ++y) {
    for (Index x = 0; x < se.width; ++x) {
      const std::int8_t v = se.at(x, y);
      s += v > 0 ? '1' : v < 0 ? 'o' : '.';
    }
    s += '\n';
  }
  return s;
}

}  // namespace vc::imgproc
