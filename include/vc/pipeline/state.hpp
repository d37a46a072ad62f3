#pragma once
// DrawState: everything besides the program that decides what a draw does, in GL's terms.
// It is validated once per draw (validate_state) and reduced to a small key that selects the
// template-specialised rasteriser (depth function, blending on/off).
//
// Window coordinates follow GL: origin at the bottom-left of the framebuffer, y up, pixel
// centres at half-integers.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "vc/core/image.hpp"
#include "vc/math/vec.hpp"

namespace vc::pipeline {

enum class Topology {
  Points,
  Lines,
  LineStrip,
  LineLoop,
  Triangles,
  TriangleStrip,
  TriangleFan,
  Quads,      // fixed-function layer: each 4 vertices a convex quad
  QuadStrip,  // fixed-function layer: pairs of vertices
  Polygon,    // fixed-function layer: one convex polygon of all vertices
};

enum class CompareFunc { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };
enum class StencilOp {
  Keep,
  Zero,
  Replace,
  Increment,
  IncrementWrap,
  Decrement,
  DecrementWrap,
  Invert
};
enum class BlendFactor {
  Zero,
  One,
  SrcColour,
  OneMinusSrcColour,
  DstColour,
  OneMinusDstColour,
  SrcAlpha,
  OneMinusSrcAlpha,
  DstAlpha,
  OneMinusDstAlpha,
  ConstantColour,
  OneMinusConstantColour,
  ConstantAlpha,
  OneMinusConstantAlpha,
  SrcAlphaSaturate,
};
enum class BlendEquation { Add, Subtract, ReverseSubtract, Min, Max };
enum class CullMode { None, Front, Back, FrontAndBack };
enum class FrontFace { CounterClockwise, Clockwise };
enum class PolygonMode { Fill, Line, Point };
// glLogicOp's sixteen operations, in GL's order (GL_CLEAR + i): s the fragment's colour, d the
// stored one, bit by bit on unorm8 values.
enum class LogicOp {
  Clear,         // 0
  And,           // s & d
  AndReverse,    // s & ~d
  Copy,          // s
  AndInverted,   // ~s & d
  Noop,          // d
  Xor,           // s ^ d
  Or,            // s | d
  Nor,           // ~(s | d)
  Equiv,         // ~(s ^ d)
  Invert,        // ~d
  OrReverse,     // s | ~d
  CopyInverted,  // ~s
  OrInverted,    // ~s | d
  Nand,          // ~(s & d)
  Set,           // all ones
};

// The viewport transform (glViewport + glDepthRange): window x = x + (ndc.x + 1) width / 2,
// y likewise, z = near + (ndc.z + 1) (far - near) / 2. Sizes in pixels, 1..kMaxFramebufferSide.
struct Viewport {
  float x = 0.f, y = 0.f, width = 0.f, height = 0.f;
  float near = 0.f, far = 1.f;  // depth range, each clamped to [0, 1]
};

struct StencilState {
  bool enabled = false;
  CompareFunc func = CompareFunc::Always;
  u8 ref = 0;
  u8 read_mask = 0xff;
  u8 write_mask = 0xff;
  StencilOp fail = StencilOp::Keep;        // stencil test fails
  StencilOp depth_fail = StencilOp::Keep;  // stencil passes, depth fails
  StencilOp pass = StencilOp::Keep;        // both pass
};

struct BlendState {
  bool enabled = false;
  BlendFactor src_rgb = BlendFactor::One, dst_rgb = BlendFactor::Zero;
  BlendFactor src_alpha = BlendFactor::One, dst_alpha = BlendFactor::Zero;
  BlendEquation equation_rgb = BlendEquation::Add, equation_alpha = BlendEquation::Add;
  math::Vec4 constant{0.f, 0.f, 0.f, 0.f};
};

inline constexpr int kMaxClipPlanes = 8;

// glLineStipple: fragment k of a line (counted along its major axis from the start of the
// primitive, across the segments of a strip or loop) is drawn when bit (k / factor) mod 16 of
// the pattern is set. factor in [1, 256].
struct LineStipple {
  bool enabled = false;
  int factor = 1;
  std::uint16_t pattern = 0xffff;
};

// glPolygonStipple: a filled polygon's fragment at window (x, y) is drawn when bit x mod 32 of
// row y mod 32 is set (bit 0 is the leftmost pixel, row 0 the bottom one).
using PolygonStipple = std::array<std::uint32_t, 32>;

struct DrawState {
  Topology topology = Topology::Triangles;
  std::optional<std::uint32_t> primitive_restart;  // index value that restarts strips/fans

  Viewport viewport;            // required: width and height >= 1
  std::optional<Rect> scissor;  // in window coordinates (x, y = bottom-left corner)

  CullMode cull = CullMode::None;
  FrontFace front_face = FrontFace::CounterClockwise;
  PolygonMode polygon_mode = PolygonMode::Fill;
  // User clip planes in clip space: a vertex is kept where dot(plane, clip_position) >= 0
  // (as gl_ClipDistance; the gl layer turns glClipPlane's eye-space planes into these).
  std::vector<math::Vec4> clip_planes;

  bool depth_test = false;
  CompareFunc depth_func = CompareFunc::Less;
  bool depth_write = true;
  // glPolygonOffset for filled polygons: z += factor · max|∂z/∂x|,|∂z/∂y| + units · r, with r
  // the smallest resolvable difference of a float depth buffer at the primitive's depth.
  bool polygon_offset = false;
  float offset_factor = 0.f, offset_units = 0.f;

  StencilState stencil;
  BlendState blend;
  std::array<bool, 4> colour_mask = {true, true, true, true};

  // glLogicOp with GL_COLOR_LOGIC_OP on: replaces blending on unorm8 attachments (float
  // attachments blend as before, as GL says).
  std::optional<LogicOp> logic_op;

  float line_width = 1.f;  // pixels, rounded to an integer >= 1 (non-antialiased GL lines)
  float point_size = 1.f;  // pixels, rounded to an integer >= 1 (non-antialiased GL points)
  LineStipple line_stipple;
  std::optional<PolygonStipple> polygon_stipple;
  // Antialiased lines and points (GL_LINE_SMOOTH, GL_POINT_SMOOTH) as Mesa's draw module makes
  // them, a coverage that multiplies the fragment's alpha after the fragment shader:
  //  - a line of width w is the rectangle around the segment reaching hw = max(1, w/2 + 1/2)
  //    to each side and 1/2 past each end; a pixel centre at distance a along the segment from
  //    its midpoint and d across it has coverage clamp(hw - |d|) · min(clamp(L/2 + 1/2 - |a|),
  //    L) for a segment of length L (clamp to [0, 1]);
  //  - a point of size s is the disc of radius r = max(1, s/2); a pixel centre at distance ρ
  //    has coverage 1 where (ρ/r)² <= k = (1 - 1/r)², (1 - (ρ/r)²) / (1 - k) up to ρ = r.
  bool line_smooth = false;
  bool point_smooth = false;
};

// Throws vc::Error (InvalidArgument) naming `op` when the state cannot be drawn into a
// framebuffer of width × height: zero-size or huge viewport, non-finite values, too many clip
// planes, bad line width or point size, a scissor with negative size.
void validate_state(const DrawState& state, Index fb_width, Index fb_height, const char* op);

}  // namespace vc::pipeline
