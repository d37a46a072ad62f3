// The 3D viewing pipeline of the course (N230–238), one stage at a time, for one vertex:
// modelling M, viewing V = look_at(E, C, V), projection P, clip test, perspective division,
// viewport transform, and the same answer in one call from project(). Then the 2D
// window-to-viewport map of N272–274. The picture: a unit cube through the same matrices,
// its edges drawn at their window positions, the traced vertex circled.

#include <cstdio>
#include <numbers>

#include "example_support.hpp"
#include "vc/math/math.hpp"

using namespace vc::math;

static void print(const char* stage, const Vec4& v) {
  std::printf("  %-28s (%9.4f, %9.4f, %9.4f, %9.4f)\n", stage, v.x, v.y, v.z, v.w);
}

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  const float deg = std::numbers::pi_v<float> / 180;           // the API takes radians
  Mat4 model = translate(Vec3(1, 0, 0)) * rotate_y(30 * deg);  // rotate, then translate
  CameraFrame<float> cam = camera_frame(Vec3(4, 3, 6), Vec3(0, 0, 0), Vec3(0, 1, 0));
  Mat4 view = world_to_camera(cam);
  Mat4 proj = perspective(45 * deg, 640.0f / 480.0f, 0.5f, 50.0f);
  Vec4 viewport(0, 0, 640, 480);

  std::printf("camera axes (course: F = E - C, S = V x F, U = F x S):\n");
  std::printf("  S = (%.4f, %.4f, %.4f)\n  U = (%.4f, %.4f, %.4f)\n  F = (%.4f, %.4f, %.4f)\n",
              cam.s.x, cam.s.y, cam.s.z, cam.u.x, cam.u.y, cam.u.z, cam.f.x, cam.f.y, cam.f.z);

  Vec4 object(0.5f, 0.5f, 0.5f, 1);
  std::printf("vertex through the pipeline:\n");
  print("object", object);
  Vec4 world = model * object;
  print("world (M v)", world);
  Vec4 eye = view * world;
  print("eye (V M v), looks down -Z", eye);
  Vec4 clip = proj * eye;
  print("clip (P V M v)", clip);
  bool inside = -clip.w <= clip.x && clip.x <= clip.w && -clip.w <= clip.y && clip.y <= clip.w &&
                -clip.w <= clip.z && clip.z <= clip.w;
  std::printf("  inside the clip volume: %s\n", inside ? "yes" : "no");
  Vec4 ndc(clip.xyz() / clip.w, 1);
  print("NDC (divide by w)", ndc);
  Vec4 window = viewport_matrix(viewport) * ndc;
  print("window (viewport transform)", window);
  Vec3 p = project(object.xyz(), view * model, proj, viewport);
  print("project() in one call", Vec4(p, 1));
  Vec3 back = unproject(p, view * model, proj, viewport);
  print("unproject() back", Vec4(back, 1));

  std::printf("window [-2, 2] x [-1, 1] to viewport [0, 640] x [480, 0] (y down):\n");
  Mat3 mview = window_to_viewport(Vec2(-2, -1), Vec2(2, 1), Vec2(0, 480), Vec2(640, 0));
  for (Vec2 w : {Vec2(-2, -1), Vec2(0, 0), Vec2(2, 1)}) {
    Vec2 s = transform_point(mview, w);
    std::printf("  (%5.2f, %5.2f) -> (%6.1f, %6.1f)\n", w.x, w.y, s.x, s.y);
  }

  // The cube [0, 1]^3 through the same model, view, projection and viewport. Window y grows
  // upwards as in GL; an image row grows downwards, hence 480 - y.
  vc::Image<vc::u8> picture(640, 480, 3);
  vc::fill(picture.view(), 255.0);
  auto to_pixel = [&](const Vec3& corner) {
    const Vec3 w = project(corner, view * model, proj, viewport);
    return vc::raster::PointF{w.x, 480 - w.y};
  };
  for (int a = 0; a < 8; ++a)
    for (int bit = 1; bit < 8; bit <<= 1) {
      const int b = a | bit;
      if (b == a) continue;
      const Vec3 pa(float(a & 1), float(a >> 1 & 1), float(a >> 2 & 1));
      const Vec3 pb(float(b & 1), float(b >> 1 & 1), float(b >> 2 & 1));
      vc::raster::draw_line_aa(picture.view(), to_pixel(pa), to_pixel(pb), {30, 60, 160});
    }
  const vc::raster::PointF traced = to_pixel(object.xyz());
  vc::raster::draw_circle(picture.view(), {vc::Index(traced.x), vc::Index(traced.y)}, 6,
                          {220, 30, 30});
  out.save("math_viewing", vc::AnyImage(std::move(picture)), "The viewing pipeline (vc::math)",
           "a unit cube through modelling, look-at viewing, perspective projection and the "
           "viewport; the vertex traced stage by stage circled in red");
  // project() in one call agrees with the stages done by hand.
  const bool agree = std::abs(p.x - window.x) < 1e-3f && std::abs(p.y - window.y) < 1e-3f;
  return agree ? 0 : 1;
}
