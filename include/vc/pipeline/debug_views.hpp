#pragma once
// Debug views: pictures of what the pipeline did.
//  * depth_view: the depth buffer as grey levels (near = white, far = dark, cleared = black);
//  * overdraw_heat_map: how many fragments reached each pixel (Framebuffer::enable_overdraw),
//    as colours from a fixed palette;
//  * wireframe_overlay: the draw state that draws a mesh's polygon edges over its own filled
//    render (glPolygonMode(GL_LINE) with a LEQUAL depth test and no depth writes).

#include "vc/core/image.hpp"
#include "vc/pipeline/framebuffer.hpp"
#include "vc/pipeline/state.hpp"

namespace vc::pipeline {

// Grey u8 image (1 channel, top-left origin). Depths of drawn pixels (< the clear value 1) are
// stretched over [min, max] of the frame to 255..32 so structure shows; untouched pixels are 0.
Image<u8> depth_view(const Framebuffer& fb);

// RGB u8 image: 0 fragments black, 1 dark blue, 2 blue, 3 cyan, 4 green, 5 yellow, 6 orange,
// 7 red, 8 or more white. Throws when overdraw counting is off.
Image<u8> overdraw_heat_map(const Framebuffer& fb);

// `base` changed to draw polygon outlines in `line_width` pixels that pass where the surface
// is visible: PolygonMode::Line, depth test LessEqual, depth writes off.
DrawState wireframe_overlay(const DrawState& base, float line_width = 1.f);

}  // namespace vc::pipeline
