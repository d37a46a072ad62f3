#pragma once
// ContextState: everything a vc::gl::Context holds besides its framebuffer, readable through
// Context::state() (glGet reads it; the C API's glGet* is a table over these fields). Values
// start as GL's initial state (OpenGL 2.1 spec, tables 6.5–6.37); Context's set functions are
// the only writers, and they validate.

#include <array>
#include <functional>
#include <memory>
#include <unordered_map>
#include <vector>

#include "vc/gl/lighting.hpp"
#include "vc/gl/matrix_stack.hpp"
#include "vc/gl/texture.hpp"
#include "vc/gl/vertex.hpp"
#include "vc/pipeline/sampler.hpp"
#include "vc/pipeline/state.hpp"
#include "vc/pipeline/texture.hpp"

namespace vc::gl {

using Mode = pipeline::Topology;  // GL_POINTS ... GL_POLYGON

enum class MatrixMode { Modelview, Projection, Texture };
enum class Cap {
  DepthTest,
  CullFace,
  Lighting,
  Light0,  // Light0 + i for light i < 8
  Light1,
  Light2,
  Light3,
  Light4,
  Light5,
  Light6,
  Light7,
  Texture2D,
  Blend,
  PolygonOffsetFill,
  Normalize,
  ColourMaterial,
  ScissorTest,
  RescaleNormal,
  StencilTest,
  Texture1D,    // the 2D target wins when both are on (GL §3.8.15)
  TextureGenS,  // TextureGenS + i for coordinate i of s, t, r, q
  TextureGenT,
  TextureGenR,
  TextureGenQ,
  Fog,
  AlphaTest,
  ColourLogicOp,
  LineStipple,
  PolygonStipple,
  LineSmooth,
  PointSmooth,
  ClipPlane0,  // ClipPlane0 + i for plane i < kMaxClipPlanes
  ClipPlane1,
  ClipPlane2,
  ClipPlane3,
  ClipPlane4,
  ClipPlane5,
  Count,  // not a capability: the number of them
};
inline constexpr int kMaxClipPlanes = 6;  // GL_MAX_CLIP_PLANES, as Mesa
enum class Face { Front, Back, FrontAndBack };
// Flat and Smooth are GL's; Phong (reflection vector) and BlinnPhong (GL's half vector) light
// every fragment with the interpolated eye-space position and normal (extensions).
enum class ShadeModel { Flat, Smooth, Phong, BlinnPhong };
// glTexEnv's modes (GL 1.3 §3.8.13, table 3.22 for each base format).
enum class TexEnv { Modulate, Replace, Decal, Blend, Add };
// glTexGen's modes (§2.11.4). SphereMap is for s and t only.
enum class TexGenMode { ObjectLinear, EyeLinear, SphereMap };
struct TexGen {
  TexGenMode mode = TexGenMode::EyeLinear;
  math::Vec4 object_plane, eye_plane;  // the eye plane as stored: given · modelview⁻¹
};
// glFog (§3.10): the factor f = (end - c) / (end - start), exp(-density c), exp(-(density c)²)
// of the fragment's eye distance c, clamped to [0, 1]; colour = f C + (1 - f) fog colour.
enum class FogMode { Linear, Exp, Exp2 };
struct Fog {
  FogMode mode = FogMode::Exp;
  float density = 1.f, start = 0.f, end = 1.f;
  math::Vec4 colour{0.f, 0.f, 0.f, 0.f};  // clamped to [0, 1]
  float index = 0.f;                      // colour-index mode's: kept, not drawn
};
// glAccum's operations (§4.2.4).
enum class AccumOp { Accum, Load, Return, Mult, Add };
enum class ColourMaterial { Ambient, Diffuse, Specular, Emission, AmbientAndDiffuse };

class Context;

// A display list: the recorded calls, run in order by Context::call_list.
using ListCommand = std::function<void(Context&)>;
struct DisplayList {
  std::vector<ListCommand> commands;
};
inline constexpr int kMaxListNesting = 64;  // GL_MAX_LIST_NESTING, as Mesa

// The current raster position (GL 2.1 §2.13): where glBitmap draws, set by glRasterPos through
// the transforms or by glWindowPos directly, and moved by each glBitmap.
struct RasterPos {
  math::Vec4 window{0.f, 0.f, 0.f, 1.f};  // window x, y, z in [0, 1], clip w
  bool valid = true;
  math::Vec4 colour{1.f, 1.f, 1.f, 1.f};  // the current (or lit) colour at the call
  math::Vec4 tex_coord{0.f, 0.f, 0.f, 1.f};
  float distance = 0.f;  // eye distance (GL_CURRENT_RASTER_DISTANCE)
};

struct ContextState {
  MatrixStack modelview{kMaxModelviewStackDepth, "modelview"};
  MatrixStack projection{kMaxProjectionStackDepth, "projection"};
  MatrixStack texture{kMaxTextureStackDepth, "texture"};
  MatrixMode mode = MatrixMode::Modelview;

  bool in_begin = false;
  Mode begin_mode = Mode::Triangles;
  std::vector<Vertex> immediate;
  Vertex current;                 // current normal, colour, texcoord
  float current_index = 1.f;      // glIndex (colour-index mode is accepted, drawn in RGBA)
  bool current_edge_flag = true;  // glEdgeFlag

  RasterPos raster;

  std::array<bool, std::size_t(Cap::Count)> caps{};
  std::array<Light, kMaxLights> lights;
  std::array<Material, 2> materials;
  math::Vec4 global_ambient{0.2f, 0.2f, 0.2f, 1.f};
  bool local_viewer = false;
  bool two_side = false;
  bool separate_specular = false;  // GL_SEPARATE_SPECULAR_COLOR
  Face cm_face = Face::FrontAndBack;
  ColourMaterial cm_mode = ColourMaterial::AmbientAndDiffuse;
  ShadeModel shade = ShadeModel::Smooth;
  // User clip planes (glClipPlane) in eye space: the plane given, times the inverse of the
  // modelview in force at the call; a point p_eye is kept where dot(plane, p_eye) >= 0.
  std::array<math::Vec4, kMaxClipPlanes> clip_planes_eye{};

  // Texture objects (name -> object); the default textures (name 0) of each target, and what
  // is bound. Objects are shared with display lists that bind them, so they outlive deletion
  // while a list holds them.
  std::unordered_map<unsigned, std::shared_ptr<TextureObject>> textures;
  std::shared_ptr<TextureObject> default_1d = make_texture(TexTarget::Tex1D),
                                 default_2d = make_texture(TexTarget::Tex2D);
  std::shared_ptr<TextureObject> bound_1d = default_1d, bound_2d = default_2d;
  unsigned bound_1d_name = 0, bound_2d_name = 0;
  TexEnv env = TexEnv::Modulate;
  math::Vec4 env_colour{0.f, 0.f, 0.f, 0.f};  // GL_TEXTURE_ENV_COLOR, clamped to [0, 1]
  std::array<TexGen, 4> tex_gen{};            // s, t, r, q
  Fog fog;
  pipeline::CompareFunc alpha_func = pipeline::CompareFunc::Always;
  float alpha_ref = 0.f;  // clamped to [0, 1]
  pipeline::LogicOp logic_op = pipeline::LogicOp::Copy;
  int line_stipple_factor = 1;  // [1, 256]
  std::uint16_t line_stipple_pattern = 0xffff;
  pipeline::PolygonStipple polygon_stipple = all_ones_stipple();
  math::Vec4 accum_clear{0.f, 0.f, 0.f, 0.f};  // glClearAccum, clamped to [-1, 1]

  static std::shared_ptr<TextureObject> make_texture(TexTarget t) {
    auto o = std::make_shared<TextureObject>();
    o->target = t;
    return o;
  }
  static pipeline::PolygonStipple all_ones_stipple() {
    pipeline::PolygonStipple p;
    p.fill(0xffffffffu);
    return p;
  }

  // Everything of the pipeline's state but topology; scissor kept in scissor_rect, and
  // ds.polygon_mode is the front faces' mode.
  pipeline::DrawState ds;
  pipeline::PolygonMode polygon_mode_back = pipeline::PolygonMode::Fill;
  Rect scissor_rect;
  Face cull = Face::Back;
  std::array<float, 4> clear_rgba{0.f, 0.f, 0.f, 0.f};
  float clear_z = 1.f;
  int clear_stencil = 0;
  // The stencil masks as given (GL keeps all their bits; the 8-bit buffer uses the low 8).
  unsigned stencil_value_mask = ~0u, stencil_write_mask = ~0u;

  // glBegin/glEnd batches gathered into one draw of `mode`: indexed vertices, runs of
  // strips, fans, loops and polygons separated by the restart index 0xffffffff.
  struct Batch {
    bool active = false;
    Mode mode = Mode::Triangles;
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
  } batch;

  std::unordered_map<unsigned, std::shared_ptr<const DisplayList>> lists;
  unsigned list_name = 0;     // the list being compiled (GL_LIST_INDEX), 0 = none
  bool list_execute = false;  // GL_COMPILE_AND_EXECUTE
  std::shared_ptr<DisplayList> list_new;
  int list_depth = 0;      // calls of lists in progress
  unsigned list_base = 0;  // glListBase
};

}  // namespace vc::gl
