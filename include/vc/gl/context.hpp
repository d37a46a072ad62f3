#pragma once
// vc::gl::Context: an OpenGL 1.x-style fixed-function context on top of vc::pipeline
// (OpenGL 2.1 specification, chapters 2–4, the fixed-function parts). Names follow GL
// without the gl prefix (glPushMatrix -> push_matrix), angles are in degrees as GL takes them,
// and GL's errors (GL_INVALID_OPERATION, GL_STACK_OVERFLOW, ...) throw vc::Error naming the
// call instead of setting a flag; a call that throws changes no state.
//
// Drawing: begin/vertex/end (immediate mode) or the array draws. Each draw reduces the current
// state to a small key (shade model, two-sided lighting, texture environment) that picks one
// of the built-in vc::pipeline programs (src/gl/programs.hpp); the state itself becomes that
// program's uniforms and the pipeline's DrawState. Lighting runs in the vertex shader for
// Flat and Smooth (GL), in the fragment shader for the Phong and BlinnPhong extensions.
//
// The rarer states (1D textures, texture coordinate generation, projective texture
// coordinates, the BLEND and ADD environments and the base formats that the common programs
// cannot express, separate specular colour with texturing, fog, alpha test) select one general
// program (src/gl/general_program.hpp) instead of the common ones, so that those stay as fast
// as they are. Stipples, antialiased lines and points and the logic op are the pipeline's.
//
// Differences from GL, on purpose or for now:
//  - one texture unit; 1D and 2D textures, 8 bits per component whatever the internal format;
//  - different polygon modes per face are drawn in two passes (front, then back faces);
//  - glRotate with a zero axis is a no-op (as Mesa).

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "vc/core/image.hpp"
#include "vc/gl/lighting.hpp"
#include "vc/gl/matrix_stack.hpp"
#include "vc/gl/state.hpp"
#include "vc/gl/vertex.hpp"
#include "vc/pipeline/framebuffer.hpp"
#include "vc/pipeline/sampler.hpp"
#include "vc/pipeline/state.hpp"
#include "vc/pipeline/texture.hpp"

namespace vc::gl {

using math::Mat4;
using math::Vec2;

// Client-side vertex arrays (glVertexPointer ...): positions required, the others empty or
// as long as positions; empty arrays take the current normal/colour/texcoord.
struct VertexArrays {
  std::span<const Vec3> positions;
  std::span<const Vec3> normals;
  std::span<const Vec4> colours;
  std::span<const Vec2> texcoords;
};

class Context {
 public:
  // A context drawing into its own RGBA8 + depth + stencil framebuffer of width × height
  // (1..16384), viewport and scissor the whole framebuffer, every other state GL's initial one.
  Context(Index width, Index height);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // The window-system hook (OSMesaMakeCurrent, a GLUT window's resize): gives the context a
  // new framebuffer of width × height (1..16384) with one colour buffer of `format` and with
  // or without depth and stencil buffers, cleared to 0 (depth 1); all other state is kept.
  void resize(Index width, Index height, bool depth = true, bool stencil = true,
              pipeline::ColourFormat format = pipeline::ColourFormat::RGBA8, bool accum = false);

  // Everything but the framebuffer, as glGet reads it.
  const ContextState& state() const { return *s_; }
  bool in_begin() const { return s_->in_begin; }

  // The framebuffer, with every draw made so far in it. Consecutive glBegin/glEnd batches of
  // one kind are drawn together (as Mesa's vbo module gathers them), when a state change, a
  // draw of another kind or an access to the framebuffer comes; the bytes are those of
  // drawing each batch at its glEnd.
  pipeline::Framebuffer& framebuffer() {
    flush();
    return fb_;
  }
  const pipeline::Framebuffer& framebuffer() const {
    const_cast<Context*>(this)->flush();
    return fb_;
  }
  // Draws the gathered glBegin/glEnd batches now.
  void flush();
  // glReadPixels of the colour buffer, top row first (an ordinary image), RGBA.
  Image<u8> read_colour() const { return framebuffer().read_colour_u8(0); }
  // The depth buffer, window z in [0, 1], top row first.
  Image<f32> read_depth() const { return framebuffer().read_depth(); }

  // --- matrices (§2.11) ---
  void matrix_mode(MatrixMode mode);
  void load_identity();
  void load_matrix(const Mat4& m);
  void mult_matrix(const Mat4& m);  // current = current · m
  void push_matrix();
  void pop_matrix();
  void translate(float x, float y, float z);
  void rotate(float angle_deg, float x, float y, float z);
  void scale(float x, float y, float z);
  void frustum(float left, float right, float bottom, float top, float near, float far);
  void ortho(float left, float right, float bottom, float top, float near, float far);
  const Mat4& matrix(MatrixMode mode) const;
  // glDepthRange: window z = near + (ndc z + 1) (far - near) / 2; both clamped to [0, 1].
  void depth_range(float near, float far);
  // glClipPlane: plane i < kMaxClipPlanes, given in object coordinates and stored in eye space
  // (times the inverse of the current modelview); enabled with Cap::ClipPlane0 + i.
  void clip_plane(int i, const math::Vec4& plane);
  int stack_depth(MatrixMode mode) const;

  // --- immediate mode (§2.6) ---
  void begin(Mode mode);  // InvalidArgument inside begin/end
  void end();             // InvalidArgument outside begin/end; draws what was given
  void vertex(float x, float y, float z = 0.f, float w = 1.f);
  void normal(float x, float y, float z);
  void colour(float r, float g, float b, float a = 1.f);
  void tex_coord(float s, float t = 0.f, float r = 0.f, float q = 1.f);
  void index(float i);  // colour-index mode's current index: kept, not drawn (RGBA only)
  void edge_flag(bool on);

  // --- raster position and bitmaps (§2.13, §3.7.5; src/gl/raster_pos.cpp) ---
  // glRasterPos: the point goes through the modelview and projection, is clip-tested against
  // the view volume and the enabled clip planes (invalid outside), and through the viewport;
  // the raster colour is the current colour, or with lighting on the lit front colour.
  void raster_pos(float x, float y, float z = 0.f, float w = 1.f);
  // glWindowPos (GL 1.4): window coordinates directly; z is clamped to [0, 1] and mapped
  // through the depth range; always valid.
  void window_pos(float x, float y, float z = 0.f);
  // glBitmap: width x height bits, `rows` bottom row first, (width + 7) / 8 bytes a row, most
  // significant bit leftmost (the unpacked form; the C API applies glPixelStore). Each set bit
  // is a fragment at (floor(x_r - xorig) + i, floor(y_r - yorig) + j) with the raster colour
  // and z, through scissor, stencil, depth, blending and the colour mask; then the raster
  // position moves by (xmove, ymove). Nothing is drawn or moved while it is invalid.
  void bitmap(int width, int height, float xorig, float yorig, float xmove, float ymove,
              std::span<const std::uint8_t> rows);

  // --- arrays (§2.8) ---
  void draw_arrays(Mode mode, const VertexArrays& arrays, Index first, Index count);
  void draw_elements(Mode mode, const VertexArrays& arrays, std::span<const std::uint32_t> indices);
  // The same with interleaved vertices (glInterleavedArrays); the fastest path.
  void draw_vertices(Mode mode, std::span<const Vertex> vertices);
  void draw_vertices(Mode mode, std::span<const Vertex> vertices,
                     std::span<const std::uint32_t> indices);

  // --- display lists (§5.4) ---
  // Between new_list and end_list the context's calls are recorded into list `name` (> 0),
  // and run too with CompileAndExecute; calls that only read state are not recorded, nor
  // those of lists being called. Arrays are copied when they are drawn into a list. A list
  // replaces the old one of its name at end_list. Errors: InvalidArgument for name 0, for
  // new_list while a list is open and end_list while none is.
  enum class ListMode { Compile, CompileAndExecute };
  void new_list(unsigned name, ListMode mode);
  void end_list();
  // Runs list `name` (a name without a list does nothing); nesting deeper than
  // kMaxListNesting calls nothing, as GL.
  void call_list(unsigned name);
  void call_lists(std::span<const unsigned> names);  // each name + list_base
  void list_base(unsigned base);
  // The first of `range` consecutive unused names, reserved (empty lists); 0 if none.
  unsigned gen_lists(unsigned range);
  void delete_lists(unsigned first, unsigned range);
  bool is_list(unsigned name) const;
  // The list being compiled (0: none) and whether calls run now.
  unsigned compiling_list() const { return s_->list_name; }
  bool compile_only() const { return s_->list_name != 0 && !s_->list_execute; }

  // Vertices gathered from client arrays (glDrawArrays, glDrawElements): the attributes not
  // in `from_arrays` (ArrayAttrib bits) take the current values when the draw runs, so that a
  // display list's draw uses the values current when the list is called, as GL.
  enum ArrayAttrib : unsigned { kNormalArray = 1, kColourArray = 2, kTexCoordArray = 4 };
  void draw_array_vertices(Mode mode, std::span<const Vertex> vertices,
                           std::span<const std::uint32_t> indices, bool indexed,
                           unsigned from_arrays);

  // --- enables ---
  void enable(Cap cap) { set(cap, true); }
  void disable(Cap cap) { set(cap, false); }
  void set(Cap cap, bool on);
  bool is_enabled(Cap cap) const;

  // --- lighting (§2.14) ---
  // Light i in [0, 8). Position and spot direction are transformed by the current modelview.
  void light_ambient(int i, const Vec4& c);
  void light_diffuse(int i, const Vec4& c);
  void light_specular(int i, const Vec4& c);
  void light_position(int i, const Vec4& p);
  void light_spot(int i, const Vec3& direction, float exponent, float cutoff_deg);
  void light_attenuation(int i, float constant, float linear, float quadratic);
  // The spot parameters one at a time (glLight's GL_SPOT_DIRECTION, _EXPONENT, _CUTOFF): the
  // direction is transformed by the current modelview, the others are kept.
  void light_spot_direction(int i, const Vec3& direction);
  void light_spot_exponent(int i, float exponent);  // [0, 128]
  void light_spot_cutoff(int i, float cutoff_deg);  // [0, 90] or 180
  const Light& light(int i) const;
  void material_ambient(Face f, const Vec4& c);
  void material_diffuse(Face f, const Vec4& c);
  void material_specular(Face f, const Vec4& c);
  void material_emission(Face f, const Vec4& c);
  void material_shininess(Face f, float s);  // [0, 128]
  const Material& material(Face f) const;    // Front or Back
  void light_model_ambient(const Vec4& c);
  void light_model_local_viewer(bool on);
  void light_model_two_side(bool on);
  // GL_LIGHT_MODEL_COLOR_CONTROL: GL_SEPARATE_SPECULAR_COLOR when true.
  void light_model_separate_specular(bool on);
  // While Cap::ColourMaterial is on, the current colour is written into the material
  // parameters it tracks (at colour(), at enable and at colour_material()), as GL does, so the
  // material keeps the last colour when tracking stops.
  void colour_material(Face f, ColourMaterial mode);
  void shade_model(ShadeModel m);

  // --- texture objects and texturing (§3.8), one unit ---
  // Names are the context's. gen_textures reserves unused names (> 0); bind_texture binds
  // `name` to `target` (0: the target's default texture), making it a texture of that target
  // at its first bind (InvalidArgument when it is already one of the other target).
  // delete_textures frees names (a bound one reverts to 0); unknown names are ignored.
  void gen_textures(std::span<unsigned> names);
  void delete_textures(std::span<const unsigned> names);
  bool is_texture(unsigned name) const;
  void bind_texture(TexTarget target, unsigned name);
  unsigned bound_texture(TexTarget target) const;
  const TextureObject& texture(TexTarget target) const;  // the bound one
  // For C++ programs that hold a pipeline::Texture2D: binds the default 2D texture (name 0)
  // and gives it `t`'s levels (RGBA8 only, InvalidArgument otherwise) as RGBA images and
  // `s`'s wraps, filters, border colour and LOD range as its parameters (lod_bias is GL 1.4's
  // and not kept).
  void bind_texture(const pipeline::Texture2D& t, const pipeline::Sampler& s);
  // The object of a name: null for a name that is unused or only reserved.
  const TextureObject* texture_object(unsigned name) const;
  // glTexImage1D/2D into the bound texture of `target`: level `level` (0..kMaxTextureLevel)
  // becomes width × height texels (height 1 for Tex1D; sides 1..kMaxTextureSide, or 0 for no
  // image) in `base`, from `rgba`, RGBA8 as GL's unpacking leaves them (§3.6.4: L data as
  // (L, L, L, 1), A as (0, 0, 0, A)), row 0 first; empty `rgba`: zeros. internal_format is
  // kept for the queries.
  void tex_image(TexTarget target, int level, BaseFormat base, int internal_format, Index width,
                 Index height, std::span<const u8> rgba);
  // glTexSubImage: the rectangle at (x, y) of an existing level (InvalidArgument outside it).
  void tex_sub_image(TexTarget target, int level, Index x, Index y, Index width, Index height,
                     std::span<const u8> rgba);
  // glCopyTexImage / glCopyTexSubImage: the same from the colour buffer's rectangle at window
  // (x, y), width × height (pixels outside the window read as 0).
  void copy_tex_image(TexTarget target, int level, BaseFormat base, int internal_format, Index x,
                      Index y, Index width, Index height);
  void copy_tex_sub_image(TexTarget target, int level, Index xoffset, Index yoffset, Index x,
                          Index y, Index width, Index height);
  // glTexParameter of the bound texture of `target` (of the one bound when a display list
  // runs); a parameter given as nullopt keeps its value.
  void tex_wrap(TexTarget target, std::optional<pipeline::Wrap> s,
                std::optional<pipeline::Wrap> t = std::nullopt);
  void tex_filter(TexTarget target, std::optional<MinFilter> min,
                  std::optional<pipeline::Filter> mag = std::nullopt);
  void tex_border_colour(TexTarget target, const math::Vec4& c);  // clamped to [0, 1]
  void tex_lod(TexTarget target, std::optional<float> min_lod,
               std::optional<float> max_lod = std::nullopt);
  void tex_levels(TexTarget target, std::optional<int> base_level,
                  std::optional<int> max_level = std::nullopt);  // both >= 0
  void tex_priority(TexTarget target, float priority);           // clamped to [0, 1]
  // glTexEnv: mode and GL_TEXTURE_ENV_COLOR (clamped to [0, 1]).
  void tex_env(TexEnv mode);
  void tex_env_colour(const math::Vec4& c);
  // glTexGen of coordinate `coord` (0..3: s, t, r, q), used while Cap::TextureGenS + coord is
  // on. SphereMap only for s and t. The eye plane is stored times the inverse of the current
  // modelview, as GL.
  void tex_gen_mode(int coord, TexGenMode mode);
  void tex_gen_object_plane(int coord, const math::Vec4& plane);
  void tex_gen_eye_plane(int coord, const math::Vec4& plane);

  // --- fog, alpha test, logic op, stipples (§3.4–3.6, §3.10, §4.1) ---
  void fog_mode(FogMode mode);
  void fog_density(float density);  // >= 0
  void fog_range(float start, float end);
  void fog_colour(const math::Vec4& c);  // clamped to [0, 1]
  void fog_index(float index);
  void alpha_func(pipeline::CompareFunc func, float ref);  // ref clamped to [0, 1]
  void logic_op(pipeline::LogicOp op);
  void line_stipple(int factor, std::uint16_t pattern);  // factor clamped to [1, 256]
  void polygon_stipple(const pipeline::PolygonStipple& pattern);

  // --- the accumulation buffer (§4.2.4) ---
  // Present when the framebuffer was made with one (resize); RGBA 16-bit signed normalised
  // values, as Mesa keeps it, each op computed as Mesa computes it: Accum/Load add/set
  // trunc(colour · value · 32767), Add/Mult trunc, Return writes clamp(acc · value / 32767)
  // through the colour mask; all inside the scissor box when the scissor test is on.
  // InvalidArgument without an accumulation buffer.
  void accum(AccumOp op, float value);
  void clear_accum(const math::Vec4& c);  // clamped to [-1, 1]
  bool has_accum() const { return !accum_.empty(); }
  // The accumulation buffer's value (x, y, channel) as a float in [-1, 1] (for tests).
  float accum_value(Index x, Index y, int channel) const;

  // --- rasterisation and fragment state (§3, §4) ---
  void polygon_mode(pipeline::PolygonMode mode);  // both faces
  void polygon_mode(Face face, pipeline::PolygonMode mode);
  void line_width(float w);  // > 0
  void point_size(float s);  // > 0
  void cull_face(Face f);
  void front_face(pipeline::FrontFace f);
  void depth_func(pipeline::CompareFunc f);
  void depth_mask(bool write);
  // glStencilFunc / glStencilOp / glStencilMask (8-bit stencil buffer; ref clamped to [0, 255]),
  // used while Cap::StencilTest is on.
  void stencil_func(pipeline::CompareFunc f, int ref, unsigned mask);
  void stencil_op(pipeline::StencilOp fail, pipeline::StencilOp depth_fail,
                  pipeline::StencilOp pass);
  void stencil_mask(unsigned mask);
  void blend_func(pipeline::BlendFactor src, pipeline::BlendFactor dst);
  void blend_equation(pipeline::BlendEquation e);  // glBlendEquation, rgb and alpha
  void blend_colour(const math::Vec4& c);          // glBlendColor, clamped to [0, 1]
  void polygon_offset(float factor, float units);
  void viewport(Index x, Index y, Index width, Index height);
  void scissor(Index x, Index y, Index width, Index height);
  void clear_colour(float r, float g, float b, float a);
  void clear_depth(float z);
  void clear_stencil(int s);
  // glColorMask: which channels draws and clears write.
  void colour_mask(bool r, bool g, bool b, bool a);
  // glClear of the colour, depth, stencil and accumulation buffers, inside the scissor box when
  // the scissor test is on, through the colour, depth and stencil write masks.
  void clear(bool colour, bool depth, bool stencil = false, bool accum = false);

  // The pipeline state a draw of `mode` would use now (for tests and tools).
  pipeline::DrawState draw_state(Mode mode) const;

 private:
  MatrixStack& current_stack();
  void draw(Mode mode, std::span<const Vertex> vertices, std::span<const std::uint32_t> indices,
            bool indexed, bool restart = false);
  void append_to_batch(Mode mode, std::span<const Vertex> vertices);
  void check_outside_begin(const char* op) const;
  void bitmap_fragment(Index x, Index y);
  void track_colour_material();
  template <class F>
  bool record(F&& f);
  template <class F>
  bool record_call(F&& f);
  Light& light_ref(int i, const char* op);
  TextureObject& bound_object(TexTarget target, const char* op);
  TexImage& level_image(TexTarget target, int level, const char* op);
  std::vector<u8> read_colour_rect(Index x, Index y, Index width, Index height);
  // The framebuffer, or its part inside the scissor box when the scissor test is on.
  Rect scissored_bounds() const;
  void clear_accum_buffer();

  pipeline::Framebuffer fb_;
  std::unique_ptr<ContextState> s_;
  std::vector<std::int16_t> accum_;  // RGBA snorm16, row 0 at the bottom; empty: none
};

}  // namespace vc::gl
