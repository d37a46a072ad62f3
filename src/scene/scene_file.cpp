#include "vc/scene/scene_file.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "vc/core/error.hpp"
#include "vc/io/image_io.hpp"
#include "vc/io/mesh_io.hpp"
#include "vc/math/transform.hpp"
#include "vc/scene/mesh_object.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::scene {

namespace {

using Json = nlohmann::json;
using math::Vec3;
using math::Vec4;

constexpr std::size_t kMaxSceneBytes = std::size_t(16) << 20;
constexpr float kDegToRad = 3.14159265358979f / 180.f;

// Reading one JSON value with its path ("objects[2].material") for messages.
class Reader {
 public:
  Reader(const std::string& file) : file_(file) {}
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& path, const std::string& reason) const {
    throw Error(ErrorCode::BadFormat, "read_scene", file_,
                path.empty() ? reason : path + ": " + reason);
  }

  void expect_object(const Json& j, const std::string& path,
                     std::initializer_list<const char*> keys) const {
    if (!j.is_object()) fail(path, "expected an object");
    const std::set<std::string_view> known(keys.begin(), keys.end());
    for (const auto& [k, v] : j.items())
      if (!known.count(k)) fail(join(path, k), "unknown key");
  }

  static std::string index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }
  static std::string short_number(float v) {
    std::string s = std::to_string(v);
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s;
  }

  static std::string join(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
  }

  float number(const Json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v) || std::abs(v) > 3.4e38) fail(path, "must be a finite float");
    return float(v);
  }
  float number_in(const Json& j, const std::string& path, float lo, float hi) const {
    const float v = number(j, path);
    if (!(v >= lo && v <= hi))
      fail(path, "must be in [" + short_number(lo) + ", " + short_number(hi) + "]");
    return v;
  }
  bool boolean(const Json& j, const std::string& path) const {
    if (!j.is_boolean()) fail(path, "expected true or false");
    return j.get<bool>();
  }
  std::string string(const Json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "expected a string");
    return j.get<std::string>();
  }
  std::vector<float> numbers(const Json& j, const std::string& path, std::size_t lo,
                             std::size_t hi) const {
    const std::string want =
        lo == hi ? std::to_string(lo) : std::to_string(lo) + " or " + std::to_string(hi);
    if (!j.is_array() || j.size() < lo || j.size() > hi)
      fail(path, "expected " + want + " numbers");
    std::vector<float> v;
    for (std::size_t i = 0; i < j.size(); ++i) v.push_back(number(j[i], index(path, i)));
    return v;
  }
  Vec3 vec3(const Json& j, const std::string& path) const {
    const auto v = numbers(j, path, 3, 3);
    return {v[0], v[1], v[2]};
  }
  Vec4 vec4(const Json& j, const std::string& path) const {
    const auto v = numbers(j, path, 4, 4);
    return {v[0], v[1], v[2], v[3]};
  }
  // r,g,b or r,g,b,a in [0, 1]; alpha defaults to 1.
  Vec4 colour(const Json& j, const std::string& path) const {
    const auto v = numbers(j, path, 3, 4);
    for (float c : v)
      if (!(c >= 0.f && c <= 1.f)) fail(path, "colour components must be in [0, 1]");
    return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.f};
  }

 private:
  std::string file_;
};

Camera read_camera(const Reader& r, const Json& j) {
  const std::string p = "camera";
  r.expect_object(j, p, {"eye", "center", "up", "fov", "near", "far", "ortho"});
  Camera c;
  if (j.contains("eye")) c.eye = r.vec3(j["eye"], p + ".eye");
  if (j.contains("center")) c.center = r.vec3(j["center"], p + ".center");
  if (j.contains("up")) c.up = r.vec3(j["up"], p + ".up");
  if (j.contains("fov")) {
    c.fov_deg = r.number(j["fov"], p + ".fov");
    if (!(c.fov_deg > 0.f && c.fov_deg < 180.f)) r.fail(p + ".fov", "must be in (0, 180)");
  }
  if (j.contains("near")) {
    c.near = r.number(j["near"], p + ".near");
    if (!(*c.near > 0.f)) r.fail(p + ".near", "must be > 0");
  }
  if (j.contains("far")) {
    c.far = r.number(j["far"], p + ".far");
    if (!(*c.far > c.near.value_or(0.f))) r.fail(p + ".far", "must be > near (and > 0)");
  }
  if (j.contains("ortho")) {
    c.ortho_half_height = r.number(j["ortho"], p + ".ortho");
    if (!(*c.ortho_half_height > 0.f)) r.fail(p + ".ortho", "the half-height must be > 0");
  }
  return c;
}

Light read_light(const Reader& r, const Json& j, const std::string& p) {
  r.expect_object(j, p,
                  {"position", "ambient", "diffuse", "specular", "colour", "color",
                   "spot_direction", "spot_cutoff", "spot_exponent", "attenuation"});
  Light l;
  if (j.contains("position")) l.position = r.vec4(j["position"], p + ".position");
  // "colour" sets diffuse and specular together, as `viscomp render --light-colour` does.
  for (const char* k : {"colour", "color"})
    if (j.contains(k)) l.diffuse = l.specular = r.colour(j[k], p + "." + k);
  if (j.contains("ambient")) l.ambient = r.colour(j["ambient"], p + ".ambient");
  if (j.contains("diffuse")) l.diffuse = r.colour(j["diffuse"], p + ".diffuse");
  if (j.contains("specular")) l.specular = r.colour(j["specular"], p + ".specular");
  if (j.contains("spot_direction"))
    l.spot_direction = r.vec3(j["spot_direction"], p + ".spot_direction");
  if (j.contains("spot_cutoff")) {
    l.spot_cutoff_deg = r.number(j["spot_cutoff"], p + ".spot_cutoff");
    if (!((l.spot_cutoff_deg >= 0.f && l.spot_cutoff_deg <= 90.f) || l.spot_cutoff_deg == 180.f))
      r.fail(p + ".spot_cutoff", "must be in [0, 90] or 180 (GL_SPOT_CUTOFF)");
  }
  if (j.contains("spot_exponent"))
    l.spot_exponent = r.number_in(j["spot_exponent"], p + ".spot_exponent", 0.f, 128.f);
  if (j.contains("attenuation")) {
    const Vec3 a = r.vec3(j["attenuation"], p + ".attenuation");
    if (!(a.x >= 0.f && a.y >= 0.f && a.z >= 0.f)) r.fail(p + ".attenuation", "must be >= 0");
    l.constant_attenuation = a.x;
    l.linear_attenuation = a.y;
    l.quadratic_attenuation = a.z;
  }
  return l;
}

Material read_material(const Reader& r, const Json& j, const std::string& p) {
  r.expect_object(j, p, {"ambient", "diffuse", "specular", "emission", "shininess"});
  Material m;
  if (j.contains("ambient")) m.ambient = r.colour(j["ambient"], p + ".ambient");
  if (j.contains("diffuse")) m.diffuse = r.colour(j["diffuse"], p + ".diffuse");
  if (j.contains("specular")) m.specular = r.colour(j["specular"], p + ".specular");
  if (j.contains("emission")) m.emission = r.colour(j["emission"], p + ".emission");
  if (j.contains("shininess"))
    m.shininess = r.number_in(j["shininess"], p + ".shininess", 0.f, 128.f);
  return m;
}

math::Mat4 read_transform(const Reader& r, const Json& j, const std::string& p) {
  if (!j.is_array()) r.fail(p, "expected an array of steps");
  math::Mat4 m = math::Mat4::identity();
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string q = Reader::index(p, i);
    const Json& step = j[i];
    if (!step.is_object() || step.size() != 1)
      r.fail(
          q,
          "expected one of {\"translate\": …}, {\"rotate\": …}, {\"scale\": …}, {\"matrix\": …}");
    // (Not items(): its proxy is a temporary, and a reference into it would dangle.)
    const auto only = step.begin();
    const std::string key = only.key();
    const Json& value = only.value();
    const std::string qk = q + "." + key;
    if (key == "translate") {
      m = m * math::translate(r.vec3(value, qk));
    } else if (key == "rotate") {
      const Vec4 a = r.vec4(value, qk);  // degrees, then the axis (as glRotate)
      const Vec3 axis = Vec3(a.y, a.z, a.w);
      if (!(math::length(axis) > 0.f)) r.fail(qk, "the axis must not be zero");
      m = m * math::rotate(a.x * kDegToRad, axis);
    } else if (key == "scale") {
      const Vec3 s = value.is_number() ? Vec3(r.number(value, qk)) : r.vec3(value, qk);
      m = m * math::scale(s);
    } else if (key == "matrix") {
      const auto v = r.numbers(value, qk, 16, 16);
      math::Mat4 a;
      for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) a(row, c) = v[std::size_t(c * 4 + row)];
      m = m * a;
    } else {
      r.fail(qk, "unknown transform step (translate, rotate, scale or matrix)");
    }
  }
  return m;
}

Object read_object(const Reader& r, const Json& j, const std::string& p,
                   const std::filesystem::path& base_dir, std::vector<std::string>& warnings,
                   TextureCache& textures) {
  r.expect_object(j, p, {"name", "shape", "mesh", "material", "texture", "transform"});
  Object o;
  if (j.contains("name")) o.name = r.string(j["name"], p + ".name");
  if (j.contains("shape") == j.contains("mesh")) r.fail(p, "needs exactly one of shape or mesh");
  if (j.contains("shape")) {
    const std::string name = r.string(j["shape"], p + ".shape");
    bool known = false;
    for (std::string_view s : shapes::shape_names()) known = known || s == name;
    if (!known) {
      std::string names;
      for (std::string_view s : shapes::shape_names())
        names += (names.empty() ? "" : ", ") + std::string(s);
      r.fail(p + ".shape", "'" + name + "' is not a shape (" + names + ")");
    }
    o.mesh = shapes::solid_by_name(name);
    if (o.name.empty()) o.name = name;
  } else {
    const std::filesystem::path rel = r.string(j["mesh"], p + ".mesh");
    const std::filesystem::path path = rel.is_absolute() ? rel : base_dir / rel;
    io::MeshFile file = io::read_mesh(path.string());  // its errors name the mesh file
    warnings.insert(warnings.end(), file.warnings.begin(), file.warnings.end());
    if (j.contains("material")) {
      o.mesh = std::move(file.mesh);  // the object's material replaces the MTL's
    } else {
      o = mesh_object(std::move(file), warnings, textures);
      if (j.contains("name")) o.name = r.string(j["name"], p + ".name");
    }
    if (o.name.empty()) o.name = rel.stem().string();
  }
  if (j.contains("material")) o.material = read_material(r, j["material"], p + ".material");
  if (j.contains("texture")) {
    // One image for the whole object, replacing any MTL texture: a missing or undecodable
    // file is a warning, as an MTL's map_Kd is.
    const std::string rel = r.string(j["texture"], p + ".texture");
    const std::string file = io::find_texture(base_dir.string(), rel);
    std::shared_ptr<const pipeline::Texture2D> t;
    if (file.empty()) {
      warnings.push_back("read_scene: " + r.file() + ": " + p + ".texture: '" + rel +
                         "' not found: drawn untextured");
    } else if (auto it = textures.find(file); it != textures.end()) {
      t = it->second;
    } else {
      try {
        t = load_texture(file);
      } catch (const Error& e) {
        warnings.push_back(std::string(e.what()) + ": " + p + ".texture drawn untextured");
      }
      textures.emplace(file, t);
    }
    o.material.texture = t;
    for (MaterialRange& range : o.ranges) {
      const Material plain;  // MTL -s/-o/-clamp belonged to the replaced map
      range.material.texture = t;
      range.material.texture_scale = plain.texture_scale;
      range.material.texture_offset = plain.texture_offset;
      range.material.texture_clamp = plain.texture_clamp;
    }
  }
  if (j.contains("transform")) o.transform = read_transform(r, j["transform"], p + ".transform");
  return o;
}

RenderOptions read_render(const Reader& r, const Json& j) {
  const std::string p = "render";
  r.expect_object(j, p, {"size", "shading", "samples", "lighting", "wireframe", "cull"});
  RenderOptions o;
  if (j.contains("size")) {
    const auto v = r.numbers(j["size"], p + ".size", 2, 2);
    for (float x : v)
      if (!(x >= 1.f && x <= 16384.f && x == std::floor(x)))
        r.fail(p + ".size", "width and height must be whole numbers in [1, 16384]");
    o.width = Index(v[0]);
    o.height = Index(v[1]);
  }
  if (j.contains("shading")) {
    const std::string s = r.string(j["shading"], p + ".shading");
    if (s == "flat")
      o.shading = gl::ShadeModel::Flat;
    else if (s == "gouraud")
      o.shading = gl::ShadeModel::Smooth;
    else if (s == "phong")
      o.shading = gl::ShadeModel::Phong;
    else if (s == "blinn")
      o.shading = gl::ShadeModel::BlinnPhong;
    else
      r.fail(p + ".shading", "expected flat, gouraud, phong or blinn");
  }
  if (j.contains("samples")) {
    const float s = r.number(j["samples"], p + ".samples");
    if (s != 1.f && s != 4.f && s != 9.f && s != 16.f)
      r.fail(p + ".samples", "must be 1, 4, 9 or 16");
    o.samples = int(s);
  }
  if (j.contains("lighting")) o.lighting = r.boolean(j["lighting"], p + ".lighting");
  if (j.contains("wireframe")) o.wireframe = r.boolean(j["wireframe"], p + ".wireframe");
  if (j.contains("cull")) o.cull = r.boolean(j["cull"], p + ".cull");
  return o;
}

}  // namespace

SceneFile parse_scene(std::string_view text, const std::string& name,
                      const std::filesystem::path& base_dir) {
  const Reader r(name);
  Json j;
  try {
    j = Json::parse(text.begin(), text.end());
  } catch (const Json::exception& e) {
    // A syntax error (parse_error) or a number too large for a double (out_of_range, found
    // by fuzz_scene); nlohmann's message starts with its exception id: keep the reason.
    std::string what = e.what();
    if (const auto k = what.find("] "); k != std::string::npos) what = what.substr(k + 2);
    r.fail("", "not valid JSON: " + what);
  }
  r.expect_object(j, "", {"camera", "lights", "objects", "background", "global_ambient", "render"});
  SceneFile f;
  Scene& s = f.scene;
  if (j.contains("camera")) s.camera = read_camera(r, j["camera"]);
  if (j.contains("background")) s.background = r.colour(j["background"], "background").xyz();
  if (j.contains("global_ambient"))
    s.global_ambient = r.colour(j["global_ambient"], "global_ambient");
  if (j.contains("render")) f.options = read_render(r, j["render"]);
  if (j.contains("lights")) {
    const Json& l = j["lights"];
    if (!l.is_array()) r.fail("lights", "expected an array");
    if (l.size() > std::size_t(gl::kMaxLights)) r.fail("lights", "at most 8 (GL_MAX_LIGHTS)");
    for (std::size_t i = 0; i < l.size(); ++i)
      s.lights.push_back(read_light(r, l[i], Reader::index("lights", i)));
  }
  if (!j.contains("objects")) r.fail("", "missing key \"objects\"");
  const Json& objects = j["objects"];
  if (!objects.is_array() || objects.empty()) r.fail("objects", "expected a non-empty array");
  TextureCache textures;
  for (std::size_t i = 0; i < objects.size(); ++i)
    s.objects.push_back(
        read_object(r, objects[i], Reader::index("objects", i), base_dir, f.warnings, textures));
  return f;
}

SceneFile read_scene(const std::string& path) {
  const std::vector<std::byte> bytes = io::read_file(path, kMaxSceneBytes);
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const std::filesystem::path base =
      path == "-" ? std::filesystem::current_path() : std::filesystem::path(path).parent_path();
  return parse_scene(text, path, base);
}

}  // namespace vc::scene
