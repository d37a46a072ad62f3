#pragma once
// A scene: a camera, up to eight GL lights and objects (a mesh, its materials and a model
// transform), plus the background and the light model's global ambient. Everything has
// OpenGL 1.x's meaning and, where GL has one, GL's default, so that a scene reads like the
// gluLookAt / gluPerspective / glLight / glMaterial calls that would draw it.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vc/math/mat.hpp"
#include "vc/math/vec.hpp"
#include "vc/mesh/bounds.hpp"
#include "vc/mesh/mesh.hpp"
#include "vc/pipeline/texture.hpp"

namespace vc::scene {

// gluLookAt + gluPerspective (fovy in degrees, aspect from the image) or glOrtho with a
// half-height. Unset parts are chosen to frame the scene: the centre of the objects' bounding
// box, an eye on the diagonal (0.35, 0.45, 1) at the distance where the bounding sphere fills
// the view, near and far around the sphere.
struct Camera {
  std::optional<math::Vec3> eye, center, up;  // up defaults to +y
  float fov_deg = 45.f;                       // (0, 180)
  std::optional<float> near, far;             // 0 < near < far
  std::optional<float> ortho_half_height;     // orthographic when set (> 0)
};

// glLight. The position is given in world space (GL_POSITION set right after the view
// transform); w = 0 makes it directional. Colours default to white diffuse and specular with
// no ambient (GL's light 0), not to GL's black for lights 1–7, so that a listed light shines.
struct Light {
  math::Vec4 position{0.f, 0.f, 1.f, 0.f};
  math::Vec4 ambient{0.f, 0.f, 0.f, 1.f};
  math::Vec4 diffuse{1.f, 1.f, 1.f, 1.f};
  math::Vec4 specular{1.f, 1.f, 1.f, 1.f};
  math::Vec3 spot_direction{0.f, 0.f, -1.f};  // world space
  float spot_exponent = 0.f;                  // [0, 128]
  float spot_cutoff_deg = 180.f;              // [0, 90] or 180 (no spot)
  float constant_attenuation = 1.f, linear_attenuation = 0.f, quadratic_attenuation = 0.f;
};

// glMaterial for front and back; GL's defaults.
struct Material {
  math::Vec4 ambient{0.2f, 0.2f, 0.2f, 1.f};
  math::Vec4 diffuse{0.8f, 0.8f, 0.8f, 1.f};
  math::Vec4 specular{0.f, 0.f, 0.f, 1.f};
  math::Vec4 emission{0.f, 0.f, 0.f, 1.f};
  float shininess = 0.f;  // [0, 128]
  // When set, drawn with GL_TEXTURE_2D and GL_MODULATE (the texel times the lit colour, or
  // the diffuse colour without lighting), mipmapped trilinear (GL_LINEAR_MIPMAP_LINEAR).
  std::shared_ptr<const pipeline::Texture2D> texture;
  // The texture matrix: st' = st * scale + offset (MTL -s and -o); clamp: GL_CLAMP_TO_EDGE
  // instead of GL_REPEAT (MTL -clamp on).
  math::Vec2 texture_scale{1.f, 1.f}, texture_offset{0.f, 0.f};
  bool texture_clamp = false;
};

// A run of the mesh's faces drawn with one material (from an OBJ's usemtl groups).
struct MaterialRange {
  Index first_face = 0, face_count = 0;
  Material material;
};

struct Object {
  std::string name;
  mesh::PolygonMesh mesh;
  // The model matrix: object to world coordinates (what glMultMatrix would set before the
  // draw, after the view).
  math::Mat4 transform = math::Mat4::identity();
  Material material;
  // When not empty, these ranges override `material` for their faces (faces outside every
  // range use `material`).
  std::vector<MaterialRange> ranges;
};

struct Scene {
  Camera camera;
  std::vector<Light> lights;  // none: GL's light 0, white and directional from the viewer
  std::vector<Object> objects;
  math::Vec3 background{0.f, 0.f, 0.f};
  math::Vec4 global_ambient{0.2f, 0.2f, 0.2f, 1.f};  // GL_LIGHT_MODEL_AMBIENT
};

// The box around every object's transformed positions, in world space (empty when the scene
// has no vertices).
mesh::Aabb world_bounds(const Scene& scene);

}  // namespace vc::scene
