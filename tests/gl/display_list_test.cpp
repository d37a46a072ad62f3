// Display lists in vc::gl::Context (GL 2.1 §5.4): a list replays exactly what its calls do
// when made directly (the same framebuffer bytes), in Compile and CompileAndExecute modes,
// nested, through call_lists and list_base; arrays are copied at compile time; the names of
// gen_lists/delete_lists/is_list; the errors. (tests/capi/lists.c holds the same to Mesa.)

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "vc/core/error.hpp"
#include "vc/gl/context.hpp"

namespace vc::gl::test {
namespace {

constexpr int kListW = 48, kListH = 36;

void list_scene(Context& c, float shift) {
  c.push_matrix();
  c.translate(shift, 0.f, 0.f);
  c.rotate(25.f, 0.f, 0.f, 1.f);
  c.begin(Mode::Triangles);
  c.colour(1.f, 0.2f, 0.1f);
  c.vertex(-0.5f, -0.5f);
  c.colour(0.1f, 1.f, 0.3f);
  c.vertex(0.5f, -0.4f);
  c.colour(0.2f, 0.3f, 1.f);
  c.vertex(0.f, 0.6f);
  c.end();
  c.pop_matrix();
}

bool same_list_pixels(const Context& a, const Context& b) {
  return std::memcmp(a.framebuffer().colour8(0), b.framebuffer().colour8(0),
                     std::size_t(kListW * kListH * 4)) == 0;
}

TEST(GlDisplayList, ReplaysWhatTheCallsDo) {
  Context direct(kListW, kListH), listed(kListW, kListH);
  list_scene(direct, -0.3f);
  list_scene(direct, 0.4f);
  const unsigned n = listed.gen_lists(1);
  ASSERT_NE(n, 0u);
  listed.new_list(n, Context::ListMode::Compile);
  list_scene(listed, -0.3f);
  listed.end_list();
  // Nothing was drawn or changed while compiling.
  EXPECT_EQ(listed.stack_depth(MatrixMode::Modelview), 1);
  EXPECT_EQ(listed.state().current.colour, Vec4(1.f));
  listed.call_list(n);
  listed.new_list(n + 1, Context::ListMode::CompileAndExecute);
  list_scene(listed, 0.4f);
  listed.end_list();
  EXPECT_TRUE(same_list_pixels(direct, listed));
}

TEST(GlDisplayList, NestedListsAndListBase) {
  Context direct(kListW, kListH), listed(kListW, kListH);
  list_scene(direct, -0.3f);
  list_scene(direct, 0.4f);
  list_scene(direct, -0.3f);
  listed.new_list(10, Context::ListMode::Compile);
  list_scene(listed, -0.3f);
  listed.end_list();
  listed.new_list(11, Context::ListMode::Compile);
  list_scene(listed, 0.4f);
  listed.end_list();
  listed.new_list(12, Context::ListMode::Compile);
  listed.call_list(10);
  listed.call_list(11);
  listed.end_list();
  listed.call_list(12);
  listed.list_base(10);
  const unsigned names[] = {0, 99};  // 10, then 109 which has no list
  listed.call_lists(names);
  EXPECT_TRUE(same_list_pixels(direct, listed));
}

TEST(GlDisplayList, ArraysAreCopiedAtCompileTime) {
  Context direct(kListW, kListH), listed(kListW, kListH);
  std::vector<Vertex> v(3);
  v[0].position = Vec4(-0.6f, -0.6f, 0.f, 1.f);
  v[1].position = Vec4(0.6f, -0.5f, 0.f, 1.f);
  v[2].position = Vec4(0.f, 0.7f, 0.f, 1.f);
  direct.draw_vertices(Mode::Triangles, v);
  listed.new_list(1, Context::ListMode::Compile);
  listed.draw_vertices(Mode::Triangles, v);
  listed.end_list();
  v[2].position = Vec4(5.f, 5.f, 0.f, 1.f);
  listed.call_list(1);
  EXPECT_TRUE(same_list_pixels(direct, listed));
}

TEST(GlDisplayList, NamesAndErrors) {
  Context c(kListW, kListH);
  const unsigned first = c.gen_lists(3);
  EXPECT_EQ(first, 1u);
  EXPECT_TRUE(c.is_list(first + 2));
  EXPECT_EQ(c.gen_lists(2), 4u);
  c.delete_lists(first, 2);
  EXPECT_FALSE(c.is_list(first));
  EXPECT_TRUE(c.is_list(first + 2));
  EXPECT_EQ(c.gen_lists(2), first);  // the freed run is reused
  EXPECT_THROW(c.new_list(0, Context::ListMode::Compile), Error);
  EXPECT_THROW(c.end_list(), Error);
  c.new_list(7, Context::ListMode::Compile);
  EXPECT_EQ(c.compiling_list(), 7u);
  EXPECT_TRUE(c.compile_only());
  EXPECT_THROW(c.new_list(8, Context::ListMode::Compile), Error);
  c.end_list();
  EXPECT_EQ(c.compiling_list(), 0u);
  c.call_list(12345);  // no such list: nothing
  // A list that calls itself stops at GL's nesting limit instead of recursing forever.
  c.new_list(20, Context::ListMode::Compile);
  c.call_list(20);
  c.end_list();
  c.call_list(20);
}

TEST(GlDisplayList, AFailingCommandIsSkippedAndTheRestRun) {
  Context c(kListW, kListH);
  c.new_list(1, Context::ListMode::Compile);
  c.pop_matrix();  // underflows when run
  c.translate(1.f, 2.f, 3.f);
  c.end_list();
  EXPECT_THROW(c.call_list(1), Error);
  EXPECT_EQ(c.matrix(MatrixMode::Modelview).cols[3], Vec4(1.f, 2.f, 3.f, 1.f));
}

// Consecutive glBegin/glEnd batches are drawn together at the next state change or
// framebuffer access: the bytes must be those of drawing each at its end (draw_vertices
// flushes per call, which is the direct path).
TEST(GlImmediateBatching, SameBytesAsOneDrawPerBatch) {
  for (Mode mode : {Mode::Triangles, Mode::TriangleStrip, Mode::TriangleFan, Mode::Quads,
                    Mode::QuadStrip, Mode::Polygon, Mode::Lines, Mode::LineLoop, Mode::Points}) {
    for (bool flat : {false, true}) {
      Context batched(kListW, kListH), direct(kListW, kListH);
      for (Context* c : {&batched, &direct}) {
        c->enable(Cap::Blend);  // overlaps show the drawing order
        c->blend_func(pipeline::BlendFactor::SrcAlpha, pipeline::BlendFactor::OneMinusSrcAlpha);
        if (flat) c->shade_model(ShadeModel::Flat);
      }
      for (int k = 0; k < 6; ++k) {
        std::vector<Vertex> v(5);
        for (int i = 0; i < 5; ++i) {
          const float a = 1.2566f * float(i) + 0.3f * float(k);
          v[std::size_t(i)].position =
              Vec4(0.1f * float(k) - 0.3f + 0.6f * std::cos(a), 0.6f * std::sin(a), 0.f, 1.f);
          v[std::size_t(i)].colour = Vec4(float(i) / 4.f, float(k) / 5.f, 0.5f, 0.6f);
        }
        batched.begin(mode);
        for (const Vertex& x : v) {
          batched.colour(x.colour.x, x.colour.y, x.colour.z, x.colour.w);
          batched.vertex(x.position.x, x.position.y);
        }
        batched.end();
        direct.draw_vertices(mode, v);
      }
      EXPECT_TRUE(same_list_pixels(batched, direct)) << int(mode) << (flat ? " flat" : "");
    }
  }
}

}  // namespace
}  // namespace vc::gl::test
