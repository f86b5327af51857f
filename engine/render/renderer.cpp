// The OpenGL 3.3 core renderer of a SceneView.
//
// [SECTION] GPU meshes     vertex arrays of the generated primitive meshes, cached
// [SECTION] Frame setup    matrices, lights, the key light's shadow frustum
// [SECTION] Passes         shadow map, background, opaque, lines, translucent
// [SECTION] Fast level     the programs and the low-resolution target of RenderQuality::Fast
// [SECTION] State          what render() leaves bound (for Dear ImGui on top)
//
// One frame: shadow pass (opaque shapes and arrows, depth only, from the key
// light) -> background gradient -> opaque shapes, arrows, floor, taxels (instanced)
// -> lines -> translucent shapes, arrows and cones, back to front, depth-tested
// without depth writes. Nothing depends on time or on uninitialised memory, so
// the same SceneView, camera and options give the same pixels on the same driver.
//
// The fast level (render_options.h) keeps the order but drops the shadow pass,
// lights the shapes per vertex, draws taxels as point sprites and may draw it all
// into a smaller target that is then upscaled into the caller's framebuffer.
#include "render/renderer.h"

#include <algorithm>
#include <array>
#include <chrono>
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

// Attributes 2..5 of the bound vertex array from TaxelInstance records in `buffer`,
// advancing per instance (divisor 1: the disc and ring templates) or per vertex
// (divisor 0: one point per taxel).
void taxel_attributes(GLuint buffer, GLuint divisor) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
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
    glVertexAttribDivisor(f.index, divisor);
  }
}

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
  std::filesystem::path shader_dir;
  std::unique_ptr<ShaderProgram> mesh, shadow, floor, taxel, cone, line, background;
  // The fast level's programs, built on its first frame (a renderer that only ever
  // draws high never compiles them).
  std::unique_ptr<ShaderProgram> fast_mesh, fast_floor, fast_background, taxel_point, upscale;
  // Lines wider than a pixel, built when first asked for.
  std::unique_ptr<ShaderProgram> wide_line;
  GLuint wide_line_vao = 0, wide_line_vbo = 0;
  GLuint point_vao = 0;  // the taxel instances as plain vertices (one point each)
  // The fast level's low-resolution target (resolution_scale < 1).
  GLuint scaled_fbo = 0, scaled_color = 0, scaled_depth = 0;
  GLuint upscale_vao = 0, upscale_vbo = 0;
  int scaled_width = 0, scaled_height = 0;
  GpuMesh box, sphere, arrow_shaft, arrow_head, disc, small_disc, ring, cone_template;
  std::map<std::tuple<int, float, float, float>, GpuMesh> sized_meshes;  // cylinders, capsules
  GLuint empty_vao = 0;  // for the gl_VertexID-driven passes (background, floor)
  GLuint taxel_vao = 0, small_taxel_vao = 0, ring_vao = 0, taxel_instances = 0, ring_instances = 0;
  float taxel_pixels_per_metre = 0;  // at the camera's target distance, this frame
  float pixels_per_metre_at_unit = 0;  // one metre in pixels at one metre from the eye
  // This frame's options.
  bool fast = false;
  float taxel_scale = 1.0f;
  float line_width = 1.0f;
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

  void build_fast_programs();
  void bind_scaled_target(int w, int h);
  void cover(std::span<const PixelRect> rects, int full_width, int full_height);
  void draw_upscaled(GLuint target_fbo, int w, int h, std::span<const PixelRect> covered);
  const ShaderProgram& solid_program() const { return fast ? *fast_mesh : *mesh; }

  const GpuMesh& mesh_for(const ViewShape& s);
  bool solid_for(const ViewShape& s, SolidDraw& out);
  void arrow_solids(const ViewArrow& a, std::vector<SolidDraw>& out);
  void set_lighting(const ShaderProgram& p) const;
  void setup_frame(const SceneView& scene, const Camera& camera);
  void shadow_pass(const std::vector<SolidDraw>& casters, double floor_z);
  void draw_solids(const std::vector<SolidDraw>& solids);
  void draw_translucent_solid(const SolidDraw& solid);
  void draw_floor(const SceneView& scene);
  void draw_taxels(const SceneView& scene);
  void draw_taxel_points(const std::vector<TaxelInstance>& all,
                         const std::vector<TaxelInstance>& highlighted);
  void draw_lines(const SceneView& scene);
  void draw_wide_lines(const std::vector<float>& ends);
  void draw_cone(const ViewCone& cone);
};

Renderer::Impl::Impl(const std::filesystem::path& dir) : shader_dir(dir) {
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
    taxel_attributes(instances, 1);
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
  const GLuint buffers[] = {taxel_instances, ring_instances, line_vbo, wide_line_vbo, upscale_vbo};
  glDeleteBuffers(5, buffers);
  const GLuint arrays[] = {empty_vao, taxel_vao, small_taxel_vao, ring_vao,
                           line_vao,  point_vao, wide_line_vao,   upscale_vao};
  glDeleteVertexArrays(8, arrays);
  glDeleteFramebuffers(1, &shadow_fbo);
  glDeleteTextures(1, &shadow_depth);
  glDeleteFramebuffers(1, &scaled_fbo);
  glDeleteTextures(1, &scaled_color);
  glDeleteRenderbuffers(1, &scaled_depth);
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

namespace {
// The scene's lights (linear colours), as the shaders' lights.glsl names them.
const Vec3f kKeyColor = Vec3f(1.0f, 0.95f, 0.88f) * 1.6f;
const Vec3f kFillColor = Vec3f(0.78f, 0.85f, 1.0f) * 0.32f;
const Vec3f kSkyColor(0.25f, 0.27f, 0.31f);
const Vec3f kFloorColor(0.31f, 0.33f, 0.37f);  // sRGB

// lights.glsl's colour functions, for the colours the fast level encodes once a frame.
float srgb_to_linear(float c) {
  return c < 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
float linear_to_srgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c < 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
float tone_map(float c) {
  return std::min(c, 0.6f) + 0.4f * (1.0f - std::exp(-std::max(c - 0.6f, 0.0f) / 0.4f));
}
// The sRGB colour of the matte, unshadowed floor of sRGB `albedo`, times `boost` in linear light.
Vec3f lit_floor_srgb(const Vec3f& key_dir, const Vec3f& fill_dir, float boost) {
  const Vec3f light = kSkyColor + kKeyColor * std::max(key_dir.z(), 0.0f) +
                      kFillColor * std::max(fill_dir.z(), 0.0f);
  Vec3f out;
  for (int i = 0; i < 3; ++i)
    out[i] = linear_to_srgb(tone_map(srgb_to_linear(kFloorColor[i]) * boost * light[i]));
  return out;
}
}  // namespace

void Renderer::Impl::set_lighting(const ShaderProgram& p) const {
  set(p, "u_eye", eye);
  set(p, "u_key_dir", key_dir);
  set(p, "u_key_color", kKeyColor);
  set(p, "u_fill_dir", fill_dir);
  set(p, "u_fill_color", kFillColor);
  set(p, "u_sky_color", kSkyColor);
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

void Renderer::Impl::setup_frame(const SceneView& scene, const Camera& camera) {
  const double aspect = double(width) / double(height);
  view_projection = (camera.projection(aspect) * camera.view()).cast<float>();
  eye = camera.eye().cast<float>();
  pixels_per_metre_at_unit = float(height / (2 * std::tan(camera.fovy / 2)));
  taxel_pixels_per_metre = float(pixels_per_metre_at_unit / camera.distance);
  // The key light is fixed in the world: above, in front of the robot and to
  // its right (upper left of the front view), so the body shades and casts
  // its shadow behind it. The fill follows the camera, from its right.
  key_dir = Vec3f(-0.50f, 0.42f, 0.76f).normalized();
  const Vec3 f = (camera.target - camera.eye()).normalized();
  const Vec3 right = Vec3(std::sin(camera.azimuth), -std::cos(camera.azimuth), 0);
  fill_dir = (-f + 0.8 * right + Vec3(0, 0, 0.35)).normalized().cast<float>();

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
  const ShaderProgram& p = solid_program();
  p.use();
  set_lighting(p);
  for (const SolidDraw& s : solids) {
    set(p, "u_model", s.model);
    set(p, "u_normal_matrix", s.normal_matrix);
    set(p, "u_color", s.color);
    draw(*s.mesh);
  }
}

void Renderer::Impl::draw_translucent_solid(const SolidDraw& s) {
  const ShaderProgram& p = solid_program();
  p.use();
  set_lighting(p);
  set(p, "u_model", s.model);
  set(p, "u_normal_matrix", s.normal_matrix);
  set(p, "u_color", s.color);
  // Inner (far) walls first, then the near ones: correct for convex shapes.
  glCullFace(GL_FRONT);
  draw(*s.mesh);
  glCullFace(GL_BACK);
  draw(*s.mesh);
}

void Renderer::Impl::draw_floor(const SceneView& scene) {
  if (!scene.show_floor || !std::isfinite(scene.floor_z) || eye.z() <= scene.floor_z) return;
  const ShaderProgram& p = fast ? *fast_floor : *floor;
  p.use();
  set_lighting(p);
  set(p, "u_floor_centre", Vec3f(0, 0, float(scene.floor_z)));
  set(p, "u_floor_half_size", 12.0f);
  set(p, "u_floor_color", kFloorColor);
  if (fast) {
    set(p, "u_floor_srgb", lit_floor_srgb(key_dir, fill_dir, 1.0f));
    set(p, "u_line_srgb", lit_floor_srgb(key_dir, fill_dir, 1.5f));
  }
  glUniform2f(p.uniform("u_floor_fade"), 2.2f, 7.0f);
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
                       std::min(t.radius * taxel_scale, 0.05f)};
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
  if (fast) {
    draw_taxel_points(all, highlighted);
    return;
  }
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
  const bool small = taxel_pixels_per_metre * kTaxelRadiusForDetail * taxel_scale < 4.0f;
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
  if (line_width > 1.0f) {
    draw_wide_lines(v);
    return;
  }
  line->use();
  set(*line, "u_view_projection", view_projection);
  glBindBuffer(GL_ARRAY_BUFFER, line_vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(float)), v.data(), GL_STREAM_DRAW);
  glBindVertexArray(line_vao);
  glEnable(GL_BLEND);
  glDrawArrays(GL_LINES, 0, GLsizei(v.size() / 7));
  glDisable(GL_BLEND);
}

// `ends`: two vertices (position, colour: 7 floats each) per segment, as draw_lines has them.
void Renderer::Impl::draw_wide_lines(const std::vector<float>& ends) {
  if (!wide_line) {
    wide_line =
        std::make_unique<ShaderProgram>(shader_dir / "wide_line.vert", shader_dir / "line.frag");
    glGenVertexArrays(1, &wide_line_vao);
    glBindVertexArray(wide_line_vao);
    glGenBuffers(1, &wide_line_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, wide_line_vbo);
    const GLsizei stride = 11 * sizeof(float);
    const struct {
      GLuint index;
      GLint size;
      std::size_t offset;
    } fields[] = {{0, 3, 0},
                  {1, 4, 3 * sizeof(float)},
                  {2, 3, 7 * sizeof(float)},
                  {3, 1, 10 * sizeof(float)}};
    for (const auto& f : fields) {
      glEnableVertexAttribArray(f.index);
      glVertexAttribPointer(f.index, f.size, GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<const void*>(f.offset));
    }
  }
  // Six vertices per segment: this end, the other end, the side of the quad.
  std::vector<float> q;
  q.reserve(ends.size() / 14 * 66);
  for (std::size_t k = 0; k + 14 <= ends.size(); k += 14) {
    const float* a = &ends[k];
    const float* b = &ends[k + 7];
    auto vertex = [&](const float* self, const float* other, float side) {
      q.insert(q.end(), self, self + 7);
      q.insert(q.end(), other, other + 3);
      q.push_back(side);
    };
    // Seen from b, "across" points the other way, so b's sides are negated.
    vertex(a, b, 1);
    vertex(a, b, -1);
    vertex(b, a, 1);
    vertex(a, b, 1);
    vertex(b, a, 1);
    vertex(b, a, -1);
  }
  wide_line->use();
  set(*wide_line, "u_view_projection", view_projection);
  glUniform2f(wide_line->uniform("u_viewport"), float(width), float(height));
  set(*wide_line, "u_width", line_width);
  glBindVertexArray(wide_line_vao);
  glBindBuffer(GL_ARRAY_BUFFER, wide_line_vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(q.size() * sizeof(float)), q.data(), GL_STREAM_DRAW);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(q.size() / 11));
  glDisable(GL_BLEND);
  glEnable(GL_CULL_FACE);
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

// ---- [SECTION] Fast level ---------------------------------------------------------------------

void Renderer::Impl::build_fast_programs() {
  if (fast_mesh) return;
  const std::vector<std::string> fast_define = {"PERISKIN_FAST"};
  fast_mesh = std::make_unique<ShaderProgram>(shader_dir / "mesh.vert", shader_dir / "mesh.frag",
                                              fast_define);
  fast_floor = std::make_unique<ShaderProgram>(shader_dir / "floor.vert", shader_dir / "floor.frag",
                                               fast_define);
  fast_background = std::make_unique<ShaderProgram>(shader_dir / "background.vert",
                                                    shader_dir / "background.frag", fast_define);
  taxel_point = std::make_unique<ShaderProgram>(shader_dir / "taxel_point.vert",
                                                shader_dir / "taxel_point.frag");
  upscale =
      std::make_unique<ShaderProgram>(shader_dir / "upscale.vert", shader_dir / "upscale.frag");
  glGenVertexArrays(1, &upscale_vao);
  glBindVertexArray(upscale_vao);
  glGenBuffers(1, &upscale_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, upscale_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  // The taxel instances read as plain per-vertex attributes: one point per taxel.
  glGenVertexArrays(1, &point_vao);
  glBindVertexArray(point_vao);
  taxel_attributes(taxel_instances, 0);
  glBindVertexArray(0);
  gl::check_errors("Renderer: fast-level programs");
}

void Renderer::Impl::draw_taxel_points(const std::vector<TaxelInstance>& all,
                                       const std::vector<TaxelInstance>& highlighted) {
  taxel_point->use();
  set_lighting(*taxel_point);
  set(*taxel_point, "u_pixels_per_metre", pixels_per_metre_at_unit);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glBindVertexArray(point_vao);
  auto draw_points = [&](const std::vector<TaxelInstance>& list, int ring_flag, float outer,
                         float lift) {
    if (list.empty()) return;
    // The same buffer for both lists, each drawn before the next is uploaded.
    glBindBuffer(GL_ARRAY_BUFFER, taxel_instances);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(list.size() * sizeof(TaxelInstance)), list.data(),
                 GL_STREAM_DRAW);
    set(*taxel_point, "u_ring", ring_flag);
    set(*taxel_point, "u_outer", outer);
    set(*taxel_point, "u_inner", 1.2f / 1.65f);
    set(*taxel_point, "u_lift", lift);
    glDrawArrays(GL_POINTS, 0, GLsizei(list.size()));
  };
  draw_points(all, 0, 1.0f, kTaxelLift);
  draw_points(highlighted, 1, 1.65f, kRingLift);  // the ring of the high level's ring mesh
  glDisable(GL_PROGRAM_POINT_SIZE);
}

// The nearest depth in the covered rectangles: every fragment there fails the depth
// test, before its shader runs.
void Renderer::Impl::cover(std::span<const PixelRect> rects, int full_width, int full_height) {
  const double sx = double(width) / full_width, sy = double(height) / full_height;
  glEnable(GL_SCISSOR_TEST);
  glClearDepth(0.0);
  for (const PixelRect& c : rects) {
    // Inwards to whole pixels of this target (GL counts rows from the bottom).
    const int x0 = std::max(0, int(std::ceil(c.x0 * sx)));
    const int x1 = std::min(width, int(std::floor(c.x1 * sx)));
    const int y0 = std::max(0, int(std::ceil((full_height - c.y1) * sy)));
    const int y1 = std::min(height, int(std::floor((full_height - c.y0) * sy)));
    if (x1 <= x0 || y1 <= y0) continue;
    glScissor(x0, y0, x1 - x0, y1 - y0);
    glClear(GL_DEPTH_BUFFER_BIT);
  }
  glClearDepth(1.0);
  glDisable(GL_SCISSOR_TEST);
}

void Renderer::Impl::bind_scaled_target(int w, int h) {
  if (scaled_fbo == 0 || scaled_width != w || scaled_height != h) {
    if (scaled_fbo == 0) {
      glGenFramebuffers(1, &scaled_fbo);
      glGenTextures(1, &scaled_color);
      glGenRenderbuffers(1, &scaled_depth);
    }
    glBindTexture(GL_TEXTURE_2D, scaled_color);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, scaled_depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, scaled_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, scaled_color, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              scaled_depth);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw Error("low-resolution framebuffer is incomplete (status " + std::to_string(status) +
                  ")");
    scaled_width = w;
    scaled_height = h;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, scaled_fbo);
}

void Renderer::Impl::draw_upscaled(GLuint target_fbo, int w, int h,
                                   std::span<const PixelRect> covered) {
  const std::vector<PixelRect> open = uncovered_rects(w, h, covered);
  std::vector<float> v;
  v.reserve(open.size() * 12);
  for (const PixelRect& c : open) {
    // NDC, y up.
    const float x0 = 2.0f * c.x0 / w - 1, x1 = 2.0f * c.x1 / w - 1;
    const float y0 = 1 - 2.0f * c.y1 / h, y1 = 1 - 2.0f * c.y0 / h;
    v.insert(v.end(), {x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1});
  }
  glBindFramebuffer(GL_FRAMEBUFFER, target_fbo);
  glViewport(0, 0, w, h);
  // The covered parts get the clear colour, as at full resolution.
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_FALSE);
  upscale->use();
  set(*upscale, "u_scene", 0);
  glUniform2f(upscale->uniform("u_target_size"), float(w), float(h));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, scaled_color);
  glBindVertexArray(upscale_vao);
  glBindBuffer(GL_ARRAY_BUFFER, upscale_vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(float)), v.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(v.size() / 2));
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace periskin

namespace periskin {

Renderer::Renderer(const std::filesystem::path& shader_dir)
    : impl_(std::make_unique<Impl>(shader_dir.empty() ? resource_dir("shaders") : shader_dir)) {}

Renderer::~Renderer() = default;

namespace {
void check_options(const RenderOptions& o) {
  auto within = [](float v, float lo, float hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (!within(o.taxel_scale, 1e-3f, 10.0f))
    throw Error("render option taxel_scale " + std::to_string(o.taxel_scale) +
                " is out of range (0, 10]");
  if (!within(o.line_width, 1.0f, 16.0f))
    throw Error("render option line_width " + std::to_string(o.line_width) +
                " is out of range [1, 16]");
  if (!within(o.resolution_scale, 0.25f, 1.0f))
    throw Error("render option resolution_scale " + std::to_string(o.resolution_scale) +
                " is out of range [0.25, 1]");
}

// Times the passes of one frame when asked: glFinish, then the time since the last mark.
class PassClock {
 public:
  explicit PassClock(PassTimes* out) : out_(out) {
    if (!out_) return;
    const bool cpu = out_->process_cpu;
    *out_ = {};
    out_->process_cpu = cpu;
    glFinish();
    last_ = out_->clock_now();
  }
  void mark(double PassTimes::*slot) {
    if (!out_) return;
    glFinish();
    const double now = out_->clock_now();
    (*out_).*slot += now - last_;
    last_ = now;
  }

 private:
  PassTimes* out_;
  double last_ = 0;
};
}  // namespace

void Renderer::render(const SceneView& scene, const Camera& camera, int width, int height,
                      const RenderOptions& options) {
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
  check_options(options);
  Impl& r = *impl_;
  if (r.sized_meshes.size() > kMaxCachedMeshes) {  // e.g. animated sizes: start over, stay bounded
    for (auto& [key, m] : r.sized_meshes) destroy(m);
    r.sized_meshes.clear();
    r.shadow_casters.clear();  // it points at the meshes just freed
  }
  r.fast = options.quality == RenderQuality::Fast;
  r.taxel_scale = options.taxel_scale;
  r.line_width = options.line_width;
  if (r.fast) r.build_fast_programs();
  PassClock clock(options.profile);

  GLint target_fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_fbo);
  // The fast level may draw the scene smaller, into its own target, upscaled at the end.
  const bool scaled = r.fast && options.resolution_scale < 1.0f;
  r.width =
      scaled ? std::max(1, int(std::lround(width * double(options.resolution_scale)))) : width;
  r.height =
      scaled ? std::max(1, int(std::lround(height * double(options.resolution_scale)))) : height;
  r.setup_frame(scene, camera);

  std::vector<SolidDraw> opaque;
  opaque.reserve(scene.shapes.size() + 2 * scene.arrows.size());
  for (const ViewShape& s : scene.shapes) {
    SolidDraw d;
    if (!is_translucent(s.color) && r.solid_for(s, d)) opaque.push_back(d);
  }
  for (const ViewArrow& a : scene.arrows)
    if (!is_translucent(a.color)) r.arrow_solids(a, opaque);

  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, r.shadow_depth);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_BLEND);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (r.fast)
    r.shadows = false;  // the map of earlier high frames stays valid for its casters
  else
    r.shadow_pass(opaque, scene.show_floor ? scene.floor_z : NAN);
  clock.mark(&PassTimes::shadow);

  const GLuint scene_fbo = GLuint(target_fbo);
  if (scaled)
    r.bind_scaled_target(r.width, r.height);
  else
    glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo);
  glViewport(0, 0, r.width, r.height);
  glClearColor(r.background_bottom.x(), r.background_bottom.y(), r.background_bottom.z(), 1.0f);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (r.fast && !options.covered.empty()) r.cover(options.covered, width, height);

  // Background: behind everything, writes no depth. High draws it first; fast after
  // the opaque geometry, where nothing covers it (background.vert).
  auto draw_background = [&] {
    const ShaderProgram& p = r.fast ? *r.fast_background : *r.background;
    if (r.fast) {
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LEQUAL);
    } else {
      glDisable(GL_DEPTH_TEST);
    }
    glDepthMask(GL_FALSE);
    p.use();
    r.set_lighting(p);
    glBindVertexArray(r.empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    clock.mark(&PassTimes::background);
  };
  if (!r.fast) draw_background();

  // Opaque geometry.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  r.draw_solids(opaque);
  clock.mark(&PassTimes::opaque);
  r.draw_floor(scene);
  clock.mark(&PassTimes::floor);
  r.draw_taxels(scene);
  clock.mark(&PassTimes::taxels);
  if (r.fast) draw_background();
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  r.draw_lines(scene);
  clock.mark(&PassTimes::lines);

  // Translucent: back to front, depth-tested, no depth writes.
  const auto order = translucent_draw_order(scene, camera.eye(), camera.target - camera.eye());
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
  clock.mark(&PassTimes::cones);
  if (scaled) {
    r.draw_upscaled(scene_fbo, width, height, options.covered);
    clock.mark(&PassTimes::upscale);
  }
  r.width = width;
  r.height = height;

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
