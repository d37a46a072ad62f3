#include "vc/pipeline/debug_views.hpp"

#include <algorithm>

namespace vc::pipeline {

Image<u8> depth_view(const Framebuffer& fb) {
  const Image<f32> d = fb.read_depth();
  float lo = 1.f, hi = 0.f;
  for (Index y = 0; y < d.height(); ++y)
    for (Index x = 0; x < d.width(); ++x) {
      const float z = d.at(x, y);
      if (z < 1.f) {
        lo = std::min(lo, z);
        hi = std::max(hi, z);
      }
    }
  Image<u8> out(d.width(), d.height(), 1);
  const float scale = hi > lo ? 223.f / (hi - lo) : 0.f;
  for (Index y = 0; y < d.height(); ++y)
    for (Index x = 0; x < d.width(); ++x) {
      const float z = d.at(x, y);
      out.at(x, y) = z < 1.f ? u8(255.f - (z - lo) * scale + 0.5f) : 0;
    }
  return out;
}

Image<u8> overdraw_heat_map(const Framebuffer& fb) {
  static constexpr u8 kPalette[9][3] = {{0, 0, 0},     {0, 0, 110}, {0, 60, 255},
                                        {0, 220, 255}, {0, 200, 0}, {255, 240, 0},
                                        {255, 140, 0}, {230, 0, 0}, {255, 255, 255}};
  const Image<u16> c = fb.read_overdraw();
  Image<u8> out(c.width(), c.height(), 3);
  for (Index y = 0; y < c.height(); ++y)
    for (Index x = 0; x < c.width(); ++x) {
      const u8* p = kPalette[std::min<int>(c.at(x, y), 8)];
      for (int k = 0; k < 3; ++k) out.at(x, y, k) = p[k];
    }
  return out;
}

DrawState wireframe_overlay(const DrawState& base, float line_width) {
  DrawState s = base;
  s.polygon_mode = PolygonMode::Line;
  s.line_width = line_width;
  s.depth_test = true;
  s.depth_func = CompareFunc::LessEqual;
  s.depth_write = false;
  s.polygon_offset = false;
  return s;
}

}  // namespace vc::pipeline
