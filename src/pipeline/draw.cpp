#include "vc/pipeline/draw.hpp"

#include <atomic>

namespace vc::pipeline::detail {

void check_draw(const Framebuffer& fb, const DrawState& state, int varying_floats,
                std::size_t vertex_count, const char* op) {
  check_arg(fb.width() > 0 && fb.height() > 0, op, "framebuffer", "is empty");
  validate_state(state, fb.width(), fb.height(), op);
  check_arg(varying_floats <= kMaxVaryingFloats, op, "Varyings",
            std::to_string(varying_floats) + " floats, more than the " +
                std::to_string(kMaxVaryingFloats) + " allowed");
  // Shaded vertices are held whole: bound the allocation.
  check_arg(vertex_count <= (std::size_t(1) << 31) / std::size_t(4 + varying_floats), op,
            "vertices", "too many vertices for one draw");
}

namespace {
std::atomic<bool> g_reference{false};
}

void set_use_reference_rasteriser(bool on) {
  g_reference.store(on);
}
bool use_reference_rasteriser() {
  return g_reference.load();
}

DrawScratch& draw_scratch() {
  thread_local DrawScratch scratch;
  return scratch;
}

RasterTargets make_targets(Framebuffer& fb) {
  RasterTargets t;
  t.width = fb.width();
  t.height = fb.height();
  t.colour_count = fb.colour_count();
  for (int i = 0; i < fb.colour_count(); ++i) {
    t.format[i] = fb.colour_format(i);
    if (t.format[i] == ColourFormat::RGBA8)
      t.c8[i] = fb.colour8(i);
    else
      t.c32[i] = fb.colour32(i);
  }
  t.depth = fb.has_depth() ? fb.depth() : nullptr;
  t.stencil = fb.has_stencil() ? fb.stencil() : nullptr;
  t.overdraw = fb.overdraw_enabled() ? fb.overdraw() : nullptr;
  return t;
}

}  // namespace vc::pipeline::detail

namespace vc::pipeline {
void release_draw_memory() {
  detail::draw_scratch() = detail::DrawScratch{};
}
}  // namespace vc::pipeline
