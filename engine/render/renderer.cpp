// The OpenGL 3.3 core renderer of a SceneView.
//
// [SECTION] GPU meshes     vertex arrays of the generated primitive meshes, cached
// [SECTION] Frame setup    matrices, lights, the key light's shadow frustum
// [SECTION] Passes         shadow map, background, opaque, lines, translucent
// [SECTION] State          what render() leaves bound (for Dear ImGui on top)
//
// One frame: shadow pass (opaque shapes and arrows, depth only, from the key
// light) -> background gradient -> opaque shapes, arrows, floor, taxels (instanced)
// -> lines -> translucent shapes, arrows and cones, back to front, depth-tested
// without depth writes. Nothing depends on time or on uninitialised memory, so
// the same SceneView and camera give the same pixels on the same driver.
#include "render/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>

#include "core/error.h"
#include "core/resources.h"
#include "render/draw_order.h"
#include "render/gl.h"
#include "render/mesh.h"
#include "render/shader_program.h"

namespace periskin {

namespace {

// ---- [SECTION] GPU meshes ---------------------------------------------------------------------

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei index_count = 0;
};

// Interleaved position + normal in binding 0; attribute 0 = position, 1 = normal.
GpuMesh upload(const MeshData& data) {
  GpuMesh m;
  std::vector<float> interleaved;
  interleaved.reserve(data.positions.size() * 6);
  for (std::size_t i = 0; i < data.positions.size(); ++i) {
    interleaved.insert(interleaved.end(),
                       {data.positions[i].x(), data.positions[i].y(), data.positions[i].z(),
                        data.normals[i].x(), data.normals[i].y(), data.normals[i].z()});
  }
  glGenVertexArrays(1, &m.vao);
  glBindVertexArray(m.vao);
  glGenBuffers(1, &m.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(interleaved.size() * sizeof(float)), interleaved.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glGenBuffers(1, &m.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(data.indices.size() * sizeof(std::uint32_t)),
               data.indices.data(), GL_STATIC_DRAW);
  m.index_count = GLsizei(data.indices.size());
  glBindVertexArray(0);
  return m;
}

void destroy(GpuMesh& m) {
  glDeleteBuffers(1, &m.ibo);
  glDeleteBuffers(1, &m.vbo);
  glDeleteVertexArrays(1, &m.vao);
  m = {};
}

void draw(const GpuMesh& m) {
  glBindVertexArray(m.vao);
  glDrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr);
}

// Per-taxel instance record (attributes 2..5 of the taxel programs).
struct TaxelInstance {
  float position[3];
  float normal[3];
  float color[4];
  float radius;
};

// One solid to draw with the mesh program: which mesh, its model matrix.
struct SolidDraw {
  const GpuMesh* mesh = nullptr;
  Mat4f model = Mat4f::Identity();
  Eigen::Matrix3f normal_matrix = Eigen::Matrix3f::Identity();
  Vec4f color = Vec4f::Ones();
};

constexpr int kShadowMapSize = 2048;
constexpr float kTaxelLift = 0.0008f;  // m; picking.cpp uses the same
constexpr float kRingLift = 0.0011f;
constexpr std::size_t kMaxCachedMeshes = 512;
constexpr float kTaxelRadiusForDetail = 0.0022f;  // m: an iCub taxel as drawn

bool finite_color(const Vec4f& c) {
  return c.allFinite();
}

Vec4f clamp_color(const Vec4f& c) {
  return c.cwiseMax(0.0f).cwiseMin(1.0f);
}

void set(const ShaderProgram& p, const char* name, const Mat4f& m) {
  glUniformMatrix4fv(p.uniform(name), 1, GL_FALSE, m.data());
}
void set(const ShaderProgram& p, const char* name, const Eigen::Matrix3f& m) {
  glUniformMatrix3fv(p.uniform(name), 1, GL_FALSE, m.data());
}
void set(const ShaderProgram& p, const char* name, const Vec3f& v) {
  glUniform3f(p.uniform(name), v.x(), v.y(), v.z());
}
void set(const ShaderProgram& p, const char* name, const Vec4f& v) {
  glUniform4f(p.uniform(name), v.x(), v.y(), v.z(), v.w());
}
void set(const ShaderProgram& p, const char* name, float v) {
  glUniform1f(p.uniform(name), v);
}
void set(const ShaderProgram& p, const char* name, int v) {
  glUniform1i(p.uniform(name), v);
}

Mat4f look_at(const Vec3& eye, const Vec3& target, const Vec3& up_hint) {
  const Vec3 f = (target - eye).normalized();
  Vec3 r = f.cross(up_hint);
  if (r.squaredNorm() < 1e-12) r = f.cross(Vec3::UnitX());
  r.normalize();
  const Vec3 u = r.cross(f);
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m.cast<float>();
}

Mat4f orthographic(double half, double near_clip, double far_clip) {
  Mat4 p = Mat4::Identity();
  p(0, 0) = 1 / half;
  p(1, 1) = 1 / half;
  p(2, 2) = -2 / (far_clip - near_clip);
  p(2, 3) = -(far_clip + near_clip) / (far_clip - near_clip);
  return p.cast<float>();
}

}  // namespace

// ---- The renderer's GL objects ----------------------------------------------------------------

struct Renderer::Impl {
  std::unique_ptr<ShaderProgram> mesh, shadow, floor, taxel, cone, line, background;
  GpuMesh box, sphere, arrow_shaft, arrow_head, disc, small_disc, ring, cone_template;
  std::map<std::tuple<int, float, float, float>, GpuMesh> sized_meshes;  // cylinders, capsules
  GLuint empty_vao = 0;  // for the gl_VertexID-driven passes (background, floor)
  GLuint taxel_vao = 0, small_taxel_vao = 0, ring_vao = 0, taxel_instances = 0, ring_instances = 0;
  float taxel_pixels_per_metre = 0;  // at the camera's target distance, this frame
  GLuint line_vao = 0, line_vbo = 0;
  GLuint shadow_fbo = 0, shadow_depth = 0;

  // Per-frame values shared by the lit programs.
  Vec3f eye, key_dir, fill_dir;
  Mat4f view_projection, shadow_matrix, light_view_projection;
  float shadow_offset = 0;
  bool shadows = false;
  // The casters of the shadow map now in shadow_depth: when a frame has the
  // same ones (an orbiting camera, a paused robot), the map is reused.
  std::vector<std::pair<const GpuMesh*, Mat4f>> shadow_casters;
  double shadow_floor_z = 0;
  Vec3f background_top, background_bottom;
  int width = 1, height = 1;

  explicit Impl(const std::filesystem::path& dir);
  ~Impl();

  const GpuMesh& mesh_for(const ViewShape& s);
  bool solid_for(const ViewShape& s, SolidDraw& out);
  void arrow_solids(const ViewArrow& a, std::vector<SolidDraw>& out);
  void set_lighting(const ShaderProgram& p) const;
  void setup_frame(const SceneView& scene, const CameraFrame& camera);
  void shadow_pass(const std::vector<SolidDraw>& casters, double floor_z);
  void draw_solids(const std::vector<SolidDraw>& solids);
  void draw_translucent_solid(const SolidDraw& solid);
  void draw_floor(const SceneView& scene);
  void draw_taxels(const SceneView& scene);
  void draw_lines(const SceneView& scene);
  void draw_cone(const ViewCone& cone);
};

Renderer::Impl::Impl(const std::filesystem::path& dir) {
  auto program = [&](const char* vs, const char* fs) {
    return std::make_unique<ShaderProgram>(dir / vs, dir / fs);
  };
  mesh = program("mesh.vert", "mesh.frag");
  shadow = program("shadow.vert", "shadow.frag");
  floor = program("floor.vert", "floor.frag");
  taxel = program("taxel.vert", "taxel.frag");
  cone = program("cone.vert", "cone.frag");
  line = program("line.vert", "line.frag");
  background = program("background.vert", "background.frag");

  box = upload(make_box_mesh());
  sphere = upload(make_sphere_mesh(36, 18));
  arrow_shaft = upload(make_tapered_cylinder_mesh(1, 1, 1, 20));
  arrow_head = upload(make_tapered_cylinder_mesh(1, 0, 1, 24));
  disc = upload(make_disc_mesh(12));
  small_disc = upload(make_disc_mesh(6));
  ring = upload(make_ring_mesh(1.2, 1.65, 16));
  cone_template = upload(make_cone_template_mesh(56, 6));
  glGenVertexArrays(1, &empty_vao);

  // Taxels: the template's attribute 0 plus per-instance attributes 2..5.
  auto instanced = [](const GpuMesh& templ, GLuint& vao, GLuint& instances) {
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, templ.vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, templ.ibo);
    if (instances == 0) glGenBuffers(1, &instances);
    glBindBuffer(GL_ARRAY_BUFFER, instances);
    const GLsizei stride = sizeof(TaxelInstance);
    const struct {
      GLuint index;
      GLint size;
      std::size_t offset;
    } fields[] = {{2, 3, offsetof(TaxelInstance, position)},
                  {3, 3, offsetof(TaxelInstance, normal)},
                  {4, 4, offsetof(TaxelInstance, color)},
                  {5, 1, offsetof(TaxelInstance, radius)}};
    for (const auto& f : fields) {
      glEnableVertexAttribArray(f.index);
      glVertexAttribPointer(f.index, f.size, GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<const void*>(f.offset));
      glVertexAttribDivisor(f.index, 1);
    }
    glBindVertexArray(0);
  };
  instanced(disc, taxel_vao, taxel_instances);
  instanced(small_disc, small_taxel_vao, taxel_instances);  // same instances, coarser disc
  instanced(ring, ring_vao, ring_instances);

  glGenVertexArrays(1, &line_vao);
  glBindVertexArray(line_vao);
  glGenBuffers(1, &line_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, line_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 7 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);

  // The key light's shadow map: a depth texture compared in the sampler
  // (sampler2DShadow), linearly filtered for soft edges.
  glGenTextures(1, &shadow_depth);
  glBindTexture(GL_TEXTURE_2D, shadow_depth);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, kShadowMapSize, kShadowMapSize, 0,
               GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D, 0);
  GLint previous_fbo = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous_fbo);
  glGenFramebuffers(1, &shadow_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_depth, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous_fbo));
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw Error("shadow-map framebuffer is incomplete (status " + std::to_string(status) + ")");
  gl::check_errors("Renderer::Renderer");
}

Renderer::Impl::~Impl() {
  for (auto& [key, m] : sized_meshes) destroy(m);
  for (GpuMesh* m :
       {&box, &sphere, &arrow_shaft, &arrow_head, &disc, &small_disc, &ring, &cone_template})
    destroy(*m);
  const GLuint buffers[] = {taxel_instances, ring_instances, line_vbo};
  glDeleteBuffers(3, buffers);
  const GLuint arrays[] = {empty_vao, taxel_vao, small_taxel_vao, ring_vao, line_vao};
  glDeleteVertexArrays(5, arrays);
  glDeleteFramebuffers(1, &shadow_fbo);
  glDeleteTextures(1, &shadow_depth);
}

const GpuMesh& Renderer::Impl::mesh_for(const ViewShape& s) {
  switch (s.kind) {
    case ViewShape::Kind::Box:
      return box;
    case ViewShape::Kind::Sphere:
    case ViewShape::Kind::Ellipsoid:
      return sphere;
    case ViewShape::Kind::Cylinder:
    case ViewShape::Kind::Capsule:
      break;
  }
  // Tapered cylinders and capsules do not scale from one template: they are
  // generated at their size and kept (a body's shapes never change size).
  const Vec3 a = s.size.cwiseAbs();
  const auto key = std::make_tuple(int(s.kind), float(a.x()), float(a.y()), float(a.z()));
  auto it = sized_meshes.find(key);
  if (it != sized_meshes.end()) return it->second;
  const MeshData data = s.kind == ViewShape::Kind::Capsule
                            ? make_capsule_mesh(a.x(), a.z(), 28, 6)
                            : make_tapered_cylinder_mesh(a.x(), a.y(), a.z(), 36);
  return sized_meshes.emplace(key, upload(data)).first->second;
}

bool Renderer::Impl::solid_for(const ViewShape& s, SolidDraw& out) {
  if (!all_finite(s.size) || !all_finite(s.pose.matrix()) || !finite_color(s.color)) return false;
  const Vec3 a = s.size.cwiseAbs();
  Vec3 scale = Vec3::Ones();
  switch (s.kind) {
    case ViewShape::Kind::Box:
    case ViewShape::Kind::Ellipsoid:
      scale = a;
      break;
    case ViewShape::Kind::Sphere:
      scale = Vec3::Constant(a.x());
      break;
    case ViewShape::Kind::Cylinder:
      if (a.z() <= 0 || (a.x() <= 0 && a.y() <= 0)) return false;
      break;
    case ViewShape::Kind::Capsule:
      if (a.x() <= 0) return false;
      break;
  }
  if (scale.minCoeff() <= 0) return false;
  Mat4 model = s.pose.matrix();
  model.block<3, 3>(0, 0) = s.pose.linear() * scale.asDiagonal();
  out.mesh = &mesh_for(s);
  out.model = model.cast<float>();
  out.normal_matrix = model.block<3, 3>(0, 0).inverse().transpose().cast<float>();
  out.color = clamp_color(s.color);
  return true;
}

void Renderer::Impl::arrow_solids(const ViewArrow& a, std::vector<SolidDraw>& out) {
  if (!a.from.allFinite() || !a.to.allFinite() || !finite_color(a.color) ||
      !std::isfinite(a.radius))
    return;
  const Vec3 from = a.from.cast<double>(), to = a.to.cast<double>();
  const double length = (to - from).norm();
  const double r = std::abs(double(a.radius));
  if (length < 1e-6 || r <= 0) return;
  const Vec3 dir = (to - from) / length;
  const double head = std::min(0.4 * length, 5.0 * r);
  const double shaft = length - head;
  const Mat3 frame = frame_from_z(dir);
  auto add = [&](const GpuMesh& m, const Vec3& centre, const Vec3& scale) {
    SolidDraw d;
    d.mesh = &m;
    Mat4 model = Mat4::Identity();
    model.block<3, 3>(0, 0) = frame * scale.asDiagonal();
    model.block<3, 1>(0, 3) = centre;
    d.model = model.cast<float>();
    d.normal_matrix = model.block<3, 3>(0, 0).inverse().transpose().cast<float>();
    d.color = clamp_color(a.color);
    out.push_back(d);
  };
  if (shaft > 0) add(arrow_shaft, from + dir * (shaft / 2), Vec3(r, r, shaft));
  add(arrow_head, from + dir * (shaft + head / 2), Vec3(2.2 * r, 2.2 * r, head));
}

// ---- [SECTION] Frame setup --------------------------------------------------------------------

void Renderer::Impl::set_lighting(const ShaderProgram& p) const {
  set(p, "u_eye", eye);
  set(p, "u_key_dir", key_dir);
  set(p, "u_key_color", Vec3f(Vec3f(1.0f, 0.95f, 0.88f) * 1.6f));
  set(p, "u_fill_dir", fill_dir);
  set(p, "u_fill_color", Vec3f(Vec3f(0.78f, 0.85f, 1.0f) * 0.32f));
  set(p, "u_sky_color", Vec3f(0.25f, 0.27f, 0.31f));
  set(p, "u_ground_color", Vec3f(0.10f, 0.095f, 0.09f));
  set(p, "u_shadow_matrix", shadow_matrix);
  set(p, "u_shadow_texel", 1.0f / kShadowMapSize);
  set(p, "u_shadow_offset", shadow_offset);
  set(p, "u_shadows", shadows ? 1 : 0);
  set(p, "u_shadow_map", 1);
  set(p, "u_background_top", background_top);
  set(p, "u_background_bottom", background_bottom);
  glUniform2f(p.uniform("u_viewport"), float(width), float(height));
  set(p, "u_view_projection", view_projection);
}

void Renderer::Impl::setup_frame(const SceneView& scene, const CameraFrame& camera) {
  view_projection = (camera.projection * camera.view).cast<float>();
  eye = camera.eye.cast<float>();
  taxel_pixels_per_metre = float(camera.pixels_per_metre);
  // The key light is fixed in the world: above, in front of the robot and to
  // its right (upper left of the front view), so the body shades and casts
  // its shadow behind it. The fill follows the camera, from its right.
  key_dir = Vec3f(-0.50f, 0.42f, 0.76f).normalized();
  fill_dir = (-camera.forward + 0.8 * camera.right + Vec3(0, 0, 0.35)).normalized().cast<float>();

  Vec4f bg = scene.background;
  if (!bg.allFinite()) bg = SceneView{}.background;
  bg = clamp_color(bg);
  const Vec3f base = bg.head<3>();
  background_top = (base * 1.5f + Vec3f(0.04f, 0.05f, 0.08f)).cwiseMin(1.0f);
  background_bottom = base * 0.62f;
}

// ---- [SECTION] Passes -------------------------------------------------------------------------

void Renderer::Impl::shadow_pass(const std::vector<SolidDraw>& casters, double floor_z) {
  shadows = false;
  if (casters.empty()) {
    shadow_casters.clear();
    return;
  }
  const bool same_floor =
      (std::isnan(floor_z) && std::isnan(shadow_floor_z)) || floor_z == shadow_floor_z;
  if (same_floor && casters.size() == shadow_casters.size() &&
      std::equal(casters.begin(), casters.end(), shadow_casters.begin(),
                 [](const SolidDraw& a, const auto& b) {
                   return a.mesh == b.first && a.model == b.second;
                 })) {
    shadows = true;  // the map and its matrices are those of the last frame
    return;
  }
  shadow_casters.clear();
  for (const SolidDraw& c : casters) shadow_casters.emplace_back(c.mesh, c.model);
  shadow_floor_z = floor_z;
  // A sphere around the casters frames the light's orthographic view.
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const SolidDraw& c : casters) {
    const Vec3 centre = c.model.block<3, 1>(0, 3).cast<double>();
    const double r = c.model.block<3, 3>(0, 0).cast<double>().colwise().norm().maxCoeff();
    lo = lo.cwiseMin(centre - Vec3::Constant(r));
    hi = hi.cwiseMax(centre + Vec3::Constant(r));
  }
  const Vec3 centre = 0.5 * (lo + hi);
  const double radius = std::clamp(0.5 * (hi - lo).norm(), 0.05, 5.0);
  const Vec3 key = key_dir.cast<double>();
  const Vec3 light_eye = centre + key * (radius + 0.05);
  // Deep enough to reach the floor below the casters (they shade it).
  const double drop = std::isfinite(floor_z) ? std::clamp(centre.z() - floor_z, 0.0, 10.0) : 0.0;
  const double depth = 2 * radius + 0.1 + drop / std::max(key.z(), 0.2);
  light_view_projection =
      orthographic(radius, 0.0, depth) * look_at(light_eye, centre, Vec3::UnitZ());
  Mat4f bias = Mat4f::Identity();
  bias.block<3, 3>(0, 0) *= 0.5f;
  bias.block<3, 1>(0, 3) = Vec3f::Constant(0.5f);
  shadow_matrix = bias * light_view_projection;
  shadow_offset = float(2 * radius / kShadowMapSize);

  GLint previous_fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glViewport(0, 0, kShadowMapSize, kShadowMapSize);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.5f, 3.0f);
  shadow->use();
  set(*shadow, "u_light_view_projection", light_view_projection);
  for (const SolidDraw& c : casters) {
    set(*shadow, "u_model", c.model);
    draw(*c.mesh);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous_fbo));
  glViewport(0, 0, width, height);
  shadows = true;
}

void Renderer::Impl::draw_solids(const std::vector<SolidDraw>& solids) {
  if (solids.empty()) return;
  mesh->use();
  set_lighting(*mesh);
  for (const SolidDraw& s : solids) {
    set(*mesh, "u_model", s.model);
    set(*mesh, "u_normal_matrix", s.normal_matrix);
    set(*mesh, "u_color", s.color);
    draw(*s.mesh);
  }
}

void Renderer::Impl::draw_translucent_solid(const SolidDraw& s) {
  mesh->use();
  set_lighting(*mesh);
  set(*mesh, "u_model", s.model);
  set(*mesh, "u_normal_matrix", s.normal_matrix);
  set(*mesh, "u_color", s.color);
  // Inner (far) walls first, then the near ones: correct for convex shapes.
  glCullFace(GL_FRONT);
  draw(*s.mesh);
  glCullFace(GL_BACK);
  draw(*s.mesh);
}

void Renderer::Impl::draw_floor(const SceneView& scene) {
  if (!scene.show_floor || !std::isfinite(scene.floor_z) || eye.z() <= scene.floor_z) return;
  floor->use();
  set_lighting(*floor);
  set(*floor, "u_floor_centre", Vec3f(0, 0, float(scene.floor_z)));
  set(*floor, "u_floor_half_size", 12.0f);
  set(*floor, "u_floor_color", Vec3f(0.31f, 0.33f, 0.37f));
  glUniform2f(floor->uniform("u_floor_fade"), 2.2f, 7.0f);
  glDisable(GL_CULL_FACE);
  glBindVertexArray(empty_vao);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glEnable(GL_CULL_FACE);
}

void Renderer::Impl::draw_taxels(const SceneView& scene) {
  std::vector<TaxelInstance> all, highlighted;
  all.reserve(scene.taxels.size());
  for (const ViewTaxel& t : scene.taxels) {
    const float n = t.normal.norm();
    if (!t.position.allFinite() || !std::isfinite(n) || n < 1e-6f || !finite_color(t.color) ||
        !std::isfinite(t.radius) || t.radius <= 0)
      continue;
    const Vec3f normal = t.normal / n;
    const Vec4f c = clamp_color(t.color);
    TaxelInstance inst{{t.position.x(), t.position.y(), t.position.z()},
                       {normal.x(), normal.y(), normal.z()},
                       {c.x(), c.y(), c.z(), c.w()},
                       std::min(t.radius, 0.05f)};
    all.push_back(inst);
    if (t.highlighted) {
      // The ring's instance carries the ring's colour (the selection, the voters, ...).
      const Vec4f ring_colour =
          finite_color(t.ring_color) ? clamp_color(t.ring_color) : Vec4f(1.0f, 0.80f, 0.18f, 1.0f);
      TaxelInstance outline = inst;
      for (int k = 0; k < 4; ++k) outline.color[k] = ring_colour[k];
      highlighted.push_back(outline);
    }
  }
  if (all.empty()) return;
  taxel->use();
  set_lighting(*taxel);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  // The lift keeps discs above the cover; the offset covers what the lift
  // cannot at grazing angles.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -2.0f);
  auto draw_instances = [&](const std::vector<TaxelInstance>& list, GLuint vao, GLuint buffer,
                            const GpuMesh& templ, int ring_flag, float lift) {
    if (list.empty()) return;
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(list.size() * sizeof(TaxelInstance)), list.data(),
                 GL_STREAM_DRAW);
    set(*taxel, "u_ring", ring_flag);
    set(*taxel, "u_lift", lift);
    glBindVertexArray(vao);
    glDrawElementsInstanced(GL_TRIANGLES, templ.index_count, GL_UNSIGNED_INT, nullptr,
                            GLsizei(list.size()));
  };
  // Seen from afar a taxel is a few pixels wide: a hexagon draws it as well
  // as a 12-gon at half the triangles (tiny triangles are what costs on llvmpipe).
  const bool small = taxel_pixels_per_metre * kTaxelRadiusForDetail < 4.0f;
  draw_instances(all, small ? small_taxel_vao : taxel_vao, taxel_instances,
                 small ? small_disc : disc, 0, kTaxelLift);
  draw_instances(highlighted, ring_vao, ring_instances, ring, 1, kRingLift);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::Impl::draw_lines(const SceneView& scene) {
  std::vector<float> v;
  v.reserve(scene.lines.size() * 14);
  for (const ViewLine& l : scene.lines) {
    if (!l.from.allFinite() || !l.to.allFinite() || !finite_color(l.color)) continue;
    const Vec4f c = clamp_color(l.color);
    for (const Vec3f& p : {l.from, l.to})
      v.insert(v.end(), {p.x(), p.y(), p.z(), c.x(), c.y(), c.z(), c.w()});
  }
  if (v.empty()) return;
  line->use();
  set(*line, "u_view_projection", view_projection);
  glBindBuffer(GL_ARRAY_BUFFER, line_vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(float)), v.data(), GL_STREAM_DRAW);
  glBindVertexArray(line_vao);
  glEnable(GL_BLEND);
  glDrawArrays(GL_LINES, 0, GLsizei(v.size() / 7));
  glDisable(GL_BLEND);
}

void Renderer::Impl::draw_cone(const ViewCone& c) {
  if (!c.apex.allFinite() || !c.axis.allFinite() || !finite_color(c.color) ||
      !std::isfinite(c.start) || !std::isfinite(c.length) || !std::isfinite(c.half_angle))
    return;
  const float axis_norm = c.axis.norm();
  const float start = std::max(c.start, 0.0f), length = c.length;
  if (axis_norm < 1e-6f || length <= start || c.half_angle <= 0 || c.half_angle >= 1.5f) return;
  const Mat3 frame = frame_from_z(c.axis.cast<double>() / axis_norm);
  cone->use();
  set_lighting(*cone);
  set(*cone, "u_apex", c.apex);
  set(*cone, "u_frame", Eigen::Matrix3f(frame.cast<float>()));
  set(*cone, "u_start", start);
  set(*cone, "u_length", length);
  set(*cone, "u_tan_half", std::tan(c.half_angle));
  set(*cone, "u_color", clamp_color(c.color));
  glCullFace(GL_FRONT);
  draw(cone_template);
  glCullFace(GL_BACK);
  draw(cone_template);
}

}  // namespace periskin

namespace periskin {

Renderer::Renderer(const std::filesystem::path& shader_dir)
    : impl_(std::make_unique<Impl>(shader_dir.empty() ? resource_dir("shaders") : shader_dir)) {}

Renderer::~Renderer() = default;

CameraFrame camera_frame(const Camera& camera, int width, int height) {
  CameraFrame f;
  f.view = camera.view();
  f.projection = camera.projection(double(width) / double(height));
  f.eye = camera.eye();
  f.forward = (camera.target - camera.eye()).normalized();
  f.right = Vec3(std::sin(camera.azimuth), -std::cos(camera.azimuth), 0);
  f.pixels_per_metre = height / (2 * std::tan(camera.fovy / 2) * camera.distance);
  return f;
}

void Renderer::render(const SceneView& scene, const Camera& camera, int width, int height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw Error("render size " + std::to_string(width) + "x" + std::to_string(height) +
                " is out of range (1..16384)");
  if (!all_finite(camera.target) || !std::isfinite(camera.distance) ||
      !std::isfinite(camera.azimuth) || !std::isfinite(camera.elevation) ||
      !std::isfinite(camera.fovy) || camera.distance <= 0 || camera.fovy <= 0 ||
      camera.fovy >= kPi || camera.near_clip <= 0 || camera.far_clip <= camera.near_clip)
    throw Error(
        "camera is invalid (non-finite, non-positive distance, fovy outside (0, pi) or bad clip "
        "planes)");
  render(scene, camera_frame(camera, width, height), width, height);
}

void Renderer::render(const SceneView& scene, const CameraFrame& camera, int width, int height,
                      const RenderOptions& options) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw Error("render size " + std::to_string(width) + "x" + std::to_string(height) +
                " is out of range (1..16384)");
  if (!all_finite(camera.view) || !all_finite(camera.projection) || !all_finite(camera.eye) ||
      !all_finite(camera.forward) || !all_finite(camera.right) ||
      !std::isfinite(camera.pixels_per_metre))
    throw Error("camera frame is invalid (non-finite matrices or vectors)");
  Impl& r = *impl_;
  if (r.sized_meshes.size() > kMaxCachedMeshes) {  // e.g. animated sizes: start over, stay bounded
    for (auto& [key, m] : r.sized_meshes) destroy(m);
    r.sized_meshes.clear();
    r.shadow_casters.clear();  // it points at the meshes just freed
  }
  r.width = width;
  r.height = height;
  r.setup_frame(scene, camera);

  std::vector<SolidDraw> opaque;
  opaque.reserve(scene.shapes.size() + 2 * scene.arrows.size());
  for (const ViewShape& s : scene.shapes) {
    SolidDraw d;
    if (!is_translucent(s.color) && r.solid_for(s, d)) opaque.push_back(d);
  }
  for (const ViewArrow& a : scene.arrows)
    if (!is_translucent(a.color)) r.arrow_solids(a, opaque);

  GLint target_fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_fbo);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, r.shadow_depth);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_BLEND);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (options.shadows) {
    r.shadow_pass(opaque, scene.show_floor ? scene.floor_z : NAN);
  } else {
    r.shadows = false;  // the cached map stays valid for the next frame that wants it
  }

  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target_fbo));
  glViewport(0, 0, width, height);
  glClearColor(r.background_bottom.x(), r.background_bottom.y(), r.background_bottom.z(), 1.0f);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  // Background: behind everything, writes no depth.
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  r.background->use();
  r.set_lighting(*r.background);
  glBindVertexArray(r.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  // Opaque geometry.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  r.draw_solids(opaque);
  r.draw_floor(scene);
  r.draw_taxels(scene);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  r.draw_lines(scene);

  // Translucent: back to front, depth-tested, no depth writes.
  const auto order = translucent_draw_order(scene, camera.eye, camera.forward);
  if (!order.empty()) {
    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE);
    std::vector<SolidDraw> parts;
    for (const TranslucentItem& item : order) {
      parts.clear();
      switch (item.kind) {
        case TranslucentItem::Kind::Shape: {
          SolidDraw d;
          if (r.solid_for(scene.shapes[std::size_t(item.index)], d)) parts.push_back(d);
          break;
        }
        case TranslucentItem::Kind::Arrow:
          r.arrow_solids(scene.arrows[std::size_t(item.index)], parts);
          break;
        case TranslucentItem::Kind::Cone:
          r.draw_cone(scene.cones[std::size_t(item.index)]);
          break;
      }
      for (const SolidDraw& d : parts) r.draw_translucent_solid(d);
    }
  }

  // ---- [SECTION] State ----------------------------------------------------------------------
  // Left for the caller (Dear ImGui's OpenGL3 backend sets all it needs, but
  // other code may not): no program or vertex array bound; depth test, cull
  // face, blend, polygon offset, scissor and stencil disabled; depth writes
  // on; blend function SRC_ALPHA / ONE_MINUS_SRC_ALPHA; texture unit 0
  // active with no texture bound (unit 1 unbound too); viewport 0,0,w,h; the
  // framebuffer that was bound on entry still bound.
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glUseProgram(0);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target_fbo));
  glViewport(0, 0, width, height);
  gl::check_errors("Renderer::render");
}

}  // namespace periskin
