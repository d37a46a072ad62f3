#pragma once
// Face culling (glCullFace / glFrontFace): a triangle's facing is the sign of its signed area in
// window coordinates (y up): counter-clockwise is positive.

#include <cstdint>

#include "vc/pipeline/state.hpp"

namespace vc::pipeline {

// True when a triangle of signed window-space area `area2` (twice the area) faces the viewer.
inline bool is_front_facing(std::int64_t area2, FrontFace front) {
  return front == FrontFace::CounterClockwise ? area2 > 0 : area2 < 0;
}

// True when a triangle of this facing is discarded by `mode`.
inline bool is_culled(bool front, CullMode mode) {
  switch (mode) {
    case CullMode::None:
      return false;
    case CullMode::Front:
      return front;
    case CullMode::Back:
      return !front;
    case CullMode::FrontAndBack:
      return true;
  }
  return false;
}

}  // namespace vc::pipeline
