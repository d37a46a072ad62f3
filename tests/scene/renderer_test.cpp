// Rendering a scene: model transforms place objects where the camera maths says, materials
// and their ranges colour the faces they name, lights light, framing keeps the scene in view,
// supersampling antialiases edges, and bad scenes are vc::Error before anything is drawn.
#include <gtest/gtest.h>

#include <cmath>

#include "vc/core/error.hpp"
#include "vc/math/transform.hpp"
#include "vc/scene/renderer.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::scene {
namespace {

using math::Vec3;
using math::Vec4;

// Front view, orthographic, half-height 2: world (x, y) maps to pixel
// ((x / (2 aspect) + 0.5) W, (0.5 - y / 4) H).
Scene front_view() {
  Scene s;
  s.camera.eye = Vec3(0, 0, 10);
  s.camera.center = Vec3(0, 0, 0);
  s.camera.ortho_half_height = 2.f;
  s.camera.near = 1.f;
  s.camera.far = 20.f;
  return s;
}

RenderOptions unlit(Index w, Index h) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.lighting = false;
  return o;
}

Object quad(const Material& lower_left, const Material& upper_right) {
  Object o;
  o.mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  const std::uint32_t a[] = {0, 1, 3}, b[] = {1, 2, 3};
  o.mesh.add_face(a);
  o.mesh.add_face(b);
  o.material = lower_left;
  o.ranges.push_back({1, 1, upper_right});
  return o;
}

Material diffuse(float r, float g, float b) {
  Material m;
  m.diffuse = Vec4(r, g, b, 1.f);
  return m;
}

// Centroid of the pixels whose red channel is above 128.
Vec3 red_centroid(const Image<u8>& im) {
  double sx = 0, sy = 0, n = 0;
  for (Index y = 0; y < im.height(); ++y)
    for (Index x = 0; x < im.width(); ++x)
      if (im.at(x, y, 0) > 128) sx += double(x) + 0.5, sy += double(y) + 0.5, n += 1;
  return Vec3(float(sx / n), float(sy / n), float(n));
}

TEST(SceneRenderer, ModelTransformPlacesTheObject) {
  Scene s = front_view();
  Object o;
  o.mesh = shapes::solid_cube(1.f);
  o.material = diffuse(1, 0, 0);
  o.transform = math::translate(Vec3(1.f, 0.5f, 0.f)) * math::scale(Vec3(0.5f));
  s.objects.push_back(std::move(o));
  const Image<u8> im = render(s, unlit(160, 120));
  const Vec3 c = red_centroid(im);
  const float aspect = 160.f / 120.f;
  EXPECT_NEAR(c.x, (1.f / (2.f * 2.f * aspect) + 0.5f) * 160.f, 0.5f);
  EXPECT_NEAR(c.y, (0.5f - 0.5f / 4.f) * 120.f, 0.5f);
  // A 0.5-unit square seen face on covers (0.5 / 4 · 120)² = 225 pixels.
  EXPECT_NEAR(c.z, 225.f, 20.f);
}

TEST(SceneRenderer, UnlitSurfacesAreTheirDiffuseColourAndRangesOverrideTheMaterial) {
  Scene s = front_view();
  s.background = Vec3(0.f, 0.f, 1.f);
  s.objects.push_back(quad(diffuse(1, 0, 0), diffuse(0, 0.8f, 0)));
  const Image<u8> im = render(s, unlit(80, 80));
  // Lower-left triangle red, upper-right green (0.8 -> 204), outside blue.
  EXPECT_EQ(im.at(25, 55, 0), 255);
  EXPECT_EQ(im.at(25, 55, 1), 0);
  EXPECT_EQ(im.at(55, 25, 0), 0);
  EXPECT_EQ(im.at(55, 25, 1), 204);
  EXPECT_EQ(im.at(2, 2, 2), 255);
  EXPECT_EQ(im.at(2, 2, 0), 0);
}

TEST(SceneRenderer, LightsLightTheFacingSide) {
  Scene s = front_view();
  Object o;
  o.mesh = shapes::solid_sphere(1.f, 32, 16);
  o.material = diffuse(1, 1, 1);
  o.material.ambient = Vec4(0, 0, 0, 1);
  s.objects.push_back(std::move(o));
  s.global_ambient = Vec4(0, 0, 0, 1);
  Light red;
  red.position = Vec4(1, 0, 0, 0);  // from +x, in world space
  red.diffuse = Vec4(1, 0, 0, 1);
  red.specular = Vec4(0, 0, 0, 1);
  s.lights = {red};
  RenderOptions lit;
  lit.width = 80;
  lit.height = 80;
  const Image<u8> im = render(s, lit);
  // World +x is image right: the right side is red, the left dark, no green anywhere.
  // 20 pixels per unit: x = +0.6 is pixel 52, x = -0.6 pixel 28.
  EXPECT_GT(im.at(52, 40, 0), 150);
  EXPECT_EQ(im.at(28, 40, 0), 0);
  for (Index x = 0; x < 80; ++x) EXPECT_EQ(im.at(x, 40, 1), 0);
}

TEST(SceneRenderer, FramingKeepsTheSceneInView) {
  Scene s;
  Object o;
  o.mesh = shapes::solid_torus(0.3f, 1.f, 16, 32);
  o.material = diffuse(1, 0, 0);
  o.transform = math::translate(Vec3(40.f, -7.f, 3.f)) * math::scale(Vec3(5.f));
  s.objects.push_back(std::move(o));
  for (const auto& [w, h] : {std::pair<Index, Index>{120, 80}, {80, 120}}) {
    const Image<u8> im = render(s, unlit(w, h));
    Index x0 = w, x1 = -1, y0 = h, y1 = -1;
    for (Index y = 0; y < h; ++y)
      for (Index x = 0; x < w; ++x)
        if (im.at(x, y, 0) > 128)
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    EXPECT_GT(x0, 0) << w << "x" << h;
    EXPECT_GT(y0, 0);
    EXPECT_LT(x1, w - 1);
    EXPECT_LT(y1, h - 1);
    EXPECT_GT(std::max(x1 - x0, y1 - y0), std::min(w, h) / 2);
  }
}

TEST(SceneRenderer, SupersamplingBlendsEdges) {
  Scene s = front_view();
  Object o;
  o.mesh = shapes::solid_sphere(1.f, 32, 16);
  o.material = diffuse(1, 1, 1);
  s.objects.push_back(std::move(o));
  auto mixed = [&](int samples) {
    RenderOptions opt = unlit(64, 48);
    opt.samples = samples;
    const Image<u8> im = render(s, opt);
    EXPECT_EQ(im.width(), 64);
    EXPECT_EQ(im.height(), 48);
    int n = 0;
    for (Index y = 0; y < im.height(); ++y)
      for (Index x = 0; x < im.width(); ++x) n += im.at(x, y, 0) != 0 && im.at(x, y, 0) != 255;
    return n;
  };
  EXPECT_EQ(mixed(1), 0);
  EXPECT_GT(mixed(16), 40);  // the silhouette: about 2π·12 px
}

TEST(SceneRenderer, BadScenesAndOptionsAreErrors) {
  Scene s = front_view();
  s.objects.push_back(quad(diffuse(1, 0, 0), diffuse(0, 1, 0)));
  RenderOptions o = unlit(16, 16);
  o.samples = 3;
  EXPECT_THROW(Renderer(s, o), Error);
  o = unlit(0, 16);
  EXPECT_THROW(Renderer(s, o), Error);
  o = unlit(16, 16);
  Scene lights = s;
  lights.lights.resize(9);
  EXPECT_THROW(Renderer(lights, o), Error);
  Scene cam = s;
  cam.camera.near = -1.f;
  EXPECT_THROW(Renderer(cam, o), Error);
  Scene range = s;
  range.objects[0].ranges[0].face_count = 5;
  EXPECT_THROW(Renderer(range, o), Error);
  Scene nan = s;
  nan.camera.eye = Vec3(NAN, 0, 0);
  EXPECT_THROW(Renderer(nan, o), Error);
  // An empty scene draws the background.
  const Image<u8> empty = render(Scene{}, o);
  EXPECT_EQ(empty.at(8, 8, 0), 0);
}

}  // namespace
}  // namespace vc::scene
