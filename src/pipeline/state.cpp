#include "vc/pipeline/state.hpp"

#include <cmath>
#include <string>

#include "vc/pipeline/framebuffer.hpp"

namespace vc::pipeline {

void validate_state(const DrawState& s, Index fb_width, Index fb_height, const char* op) {
  (void)fb_width;
  (void)fb_height;
  const Viewport& v = s.viewport;
  const float max_side = float(kMaxFramebufferSide);
  check_arg(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.width) &&
                std::isfinite(v.height) && std::isfinite(v.near) && std::isfinite(v.far),
            op, "viewport", "has a non-finite value");
  check_arg(v.width >= 1.f && v.height >= 1.f, op, "viewport",
            "width and height must be >= 1 pixel");
  check_arg(v.width <= max_side && v.height <= max_side, op, "viewport",
            "width and height must be <= " + std::to_string(kMaxFramebufferSide));
  check_arg(std::fabs(v.x) <= max_side && std::fabs(v.y) <= max_side, op, "viewport",
            "origin must be within ±" + std::to_string(kMaxFramebufferSide));
  if (s.scissor)
    check_arg(s.scissor->width >= 0 && s.scissor->height >= 0, op, "scissor",
              "width and height must be >= 0");
  check_arg(s.clip_planes.size() <= std::size_t(kMaxClipPlanes), op, "clip_planes",
            "at most " + std::to_string(kMaxClipPlanes) + " user clip planes");
  for (const auto& p : s.clip_planes)
    check_arg(math::all_finite(p), op, "clip_planes", "a plane has a non-finite coefficient");
  check_arg(std::isfinite(s.line_width) && s.line_width > 0.f && s.line_width <= 256.f, op,
            "line_width", "must be in (0, 256]");
  check_arg(std::isfinite(s.point_size) && s.point_size > 0.f && s.point_size <= 256.f, op,
            "point_size", "must be in (0, 256]");
  check_arg(s.line_stipple.factor >= 1 && s.line_stipple.factor <= 256, op, "line_stipple",
            "factor must be in [1, 256]");
  check_arg(std::isfinite(s.offset_factor) && std::isfinite(s.offset_units), op, "polygon_offset",
            "factor and units must be finite");
}

}  // namespace vc::pipeline
