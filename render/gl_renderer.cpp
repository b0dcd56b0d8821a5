#include "render/gl_renderer.h"

#include <algorithm>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <QOpenGLShaderProgram>

#include "render/gl_mesh.h"
#include "render/meshes.h"

namespace styleirl::render {

namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model;
uniform mat3 normal_matrix;
uniform mat4 flatten;
uniform mat4 view_proj;
out vec3 v_normal;
void main() {
  v_normal = normal_matrix * normal;
  gl_Position = view_proj * (flatten * (model * vec4(position, 1.0)));
})";

const char* kFragmentShader = R"(#version 330 core
in vec3 v_normal;
uniform vec4 color;
uniform vec3 light;
uniform float lit;
out vec4 frag;
void main() {
  vec3 n = normalize(v_normal);
  float diffuse = max(dot(n, -light), 0.0);
  float sky = 0.5 + 0.5 * n.y;
  vec3 shaded = color.rgb * (0.30 + 0.25 * sky + 0.60 * diffuse);
  frag = vec4(mix(color.rgb, shaded, lit), color.a);
})";

using Mat4 = Eigen::Matrix4f;

Mat4 translate_scale(const Eigen::Vector3f& t, const Eigen::Vector3f& s) {
  Mat4 m = Mat4::Identity();
  m.block<3, 3>(0, 0) = s.asDiagonal();
  m.block<3, 1>(0, 3) = t;
  return m;
}

// The unit cylinder (radius 1, y from 0 to 1) stretched from a to b with radius r.
Mat4 limb_matrix(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float r) {
  const Eigen::Vector3f axis = b - a;
  const Eigen::Quaternionf q = Eigen::Quaternionf::FromTwoVectors(Eigen::Vector3f::UnitY(), axis);
  Mat4 m = Mat4::Identity();
  m.block<3, 3>(0, 0) = q.toRotationMatrix() * Eigen::Vector3f(r, axis.norm(), r).asDiagonal();
  m.block<3, 1>(0, 3) = a;
  return m;
}

// Projects world points along the light onto the plane y = height.
Mat4 shadow_matrix(const Eigen::Vector3f& light, float height) {
  Mat4 m = Mat4::Identity();
  const float ly = light.y() < -1e-3f ? light.y() : -1e-3f;
  m(0, 1) = -light.x() / ly;
  m(0, 3) = light.x() / ly * height;
  m(1, 1) = 0;
  m(1, 3) = height;
  m(2, 1) = -light.z() / ly;
  m(2, 3) = light.z() / ly * height;
  return m;
}

}  // namespace

struct GlRenderer::Impl {
  std::unique_ptr<QOpenGLShaderProgram> program;
  GlMesh sphere, cylinder, cube, ground, minor_lines, major_lines;
  Grid grid_uploaded;
  bool grid_valid = false;
  QString name;
  void upload_grid(QOpenGLFunctions* gl, const Grid& grid);
  void mesh(QOpenGLFunctions* gl, GlMesh& m, const Mat4& model, Rgb c, float alpha, float lit);
  // Obstacles and limbs, in their colours or all in one (the shadows).
  void solids(QOpenGLFunctions* gl, const Scene& scene, float alpha, float lit,
              const Rgb* override_color);
  void ground_and_grid(QOpenGLFunctions* gl, const Scene& scene);
  void shadows(QOpenGLFunctions* gl, const Scene& scene);
  // The floor's overlays: heat-map tiles grouped by colour, then each path; a group's mesh is
  // uploaded again only when its vertices change.
  struct Overlay {
    GlMesh mesh;
    std::vector<float> vertices;
  };
  std::vector<std::unique_ptr<Overlay>> overlays;
  void draw_overlay(QOpenGLFunctions* gl, size_t k, std::vector<float>&& vertices, Rgb c,
                    float alpha);
  void floor_overlays(QOpenGLFunctions* gl, const Scene& scene);

  int u_model = -1, u_normal = -1, u_flatten = -1, u_view_proj = -1, u_color = -1, u_light = -1,
      u_lit = -1;
};

GlRenderer::GlRenderer() : d_(std::make_unique<Impl>()) {}
GlRenderer::~GlRenderer() = default;

bool GlRenderer::initialized() const { return d_->program != nullptr; }

QString GlRenderer::renderer_name() const { return d_->name; }

bool GlRenderer::initialize(QString* error) {
  initializeOpenGLFunctions();
  auto text = [this](GLenum what) {
    const GLubyte* s = glGetString(what);
    return s ? QString::fromLatin1(reinterpret_cast<const char*>(s)) : QString();
  };
  d_->name = text(GL_VENDOR) + QStringLiteral(" ") + text(GL_RENDERER) + QStringLiteral(" ") +
             text(GL_VERSION);
  auto program = std::make_unique<QOpenGLShaderProgram>();
  if (!program->addShaderFromSourceCode(QOpenGLShader::Vertex, kVertexShader) ||
      !program->addShaderFromSourceCode(QOpenGLShader::Fragment, kFragmentShader) ||
      !program->link()) {
    if (error) *error = program->log();
    return false;
  }
  d_->u_model = program->uniformLocation("model");
  d_->u_normal = program->uniformLocation("normal_matrix");
  d_->u_flatten = program->uniformLocation("flatten");
  d_->u_view_proj = program->uniformLocation("view_proj");
  d_->u_color = program->uniformLocation("color");
  d_->u_light = program->uniformLocation("light");
  d_->u_lit = program->uniformLocation("lit");
  d_->program = std::move(program);
  d_->sphere.upload(this, sphere_mesh(8, 12), GL_TRIANGLES);
  d_->cylinder.upload(this, cylinder_mesh(14), GL_TRIANGLES);
  d_->cube.upload(this, cube_mesh(), GL_TRIANGLES);
  d_->ground.upload(this, ground_mesh(), GL_TRIANGLES);
  d_->grid_valid = false;
  return true;
}

void GlRenderer::release() {
  for (GlMesh* m :
       {&d_->sphere, &d_->cylinder, &d_->cube, &d_->ground, &d_->minor_lines, &d_->major_lines}) {
    m->release();
  }
  for (auto& o : d_->overlays) o->mesh.release();
  d_->overlays.clear();
  d_->program.reset();
  d_->grid_valid = false;
}

void GlRenderer::Impl::upload_grid(QOpenGLFunctions* gl, const Grid& g) {
  if (grid_valid && g.cell == grid_uploaded.cell && g.half_cells == grid_uploaded.half_cells &&
      g.major_every == grid_uploaded.major_every && g.centre == grid_uploaded.centre) {
    return;
  }
  minor_lines.upload(gl, grid_lines(g, false), GL_LINES);
  major_lines.upload(gl, grid_lines(g, true), GL_LINES);
  grid_uploaded = g;
  grid_valid = true;
}

void GlRenderer::Impl::mesh(QOpenGLFunctions* gl, GlMesh& m, const Mat4& model, Rgb c, float alpha,
                            float lit) {
  gl->glUniformMatrix4fv(u_model, 1, GL_FALSE, model.data());
  if (lit > 0) {
    const Eigen::Matrix3f normal = model.block<3, 3>(0, 0).inverse().transpose();
    gl->glUniformMatrix3fv(u_normal, 1, GL_FALSE, normal.data());
  }
  gl->glUniform4f(u_color, c.r, c.g, c.b, alpha);
  gl->glUniform1f(u_lit, lit);
  m.draw(gl);
}

void GlRenderer::Impl::solids(QOpenGLFunctions* gl, const Scene& scene, float alpha, float lit,
                              const Rgb* override_color) {
  for (const Box& b : scene.boxes) {
    if (b.kind != BoxKind::obstacle) continue;
    mesh(gl, cube, translate_scale(b.min, b.max - b.min),
         override_color ? *override_color : b.color, alpha, lit);
  }
  for (const Ball& b : scene.balls) {
    if (b.alpha < 1) continue;  // blasts: translucent, drawn later, no shadow
    mesh(gl, sphere, translate_scale(b.centre, Eigen::Vector3f::Constant(b.radius)),
         override_color ? *override_color : b.color, alpha, lit);
  }
  for (const Limb& l : scene.limbs) {
    const Rgb c = override_color ? *override_color : l.color;
    const Eigen::Vector3f r = Eigen::Vector3f::Constant(l.radius);
    mesh(gl, cylinder, limb_matrix(l.a, l.b, l.radius), c, alpha, lit);
    mesh(gl, sphere, translate_scale(l.b, r), c, alpha, lit);
    // The joint at a gets its sphere from the limb ending there, unless there is none.
    const bool capped = std::any_of(scene.limbs.begin(), scene.limbs.end(), [&](const Limb& o) {
      return o.b == l.a && o.radius >= l.radius;
    });
    if (!capped) mesh(gl, sphere, translate_scale(l.a, r), c, alpha, lit);
  }
}

void GlRenderer::Impl::ground_and_grid(QOpenGLFunctions* gl, const Scene& scene) {
  // Slightly below y = 0, so the grid lines and shadows lie on top of it.
  const Grid& g = scene.grid;
  const float e = g.extent();
  const Eigen::Vector3f centre(g.centre.x(), -0.002f, g.centre.y());
  mesh(gl, ground, translate_scale(centre, Eigen::Vector3f(e, 1, e)), scene.ground, 1, 0);
  mesh(gl, minor_lines, Mat4::Identity(), Rgb{0.72f, 0.73f, 0.74f}, 1, 0);
  mesh(gl, major_lines, Mat4::Identity(), Rgb{0.50f, 0.52f, 0.55f}, 1, 0);
}

void GlRenderer::Impl::draw_overlay(QOpenGLFunctions* gl, size_t k, std::vector<float>&& vertices,
                                    Rgb c, float alpha) {
  if (k >= overlays.size()) overlays.push_back(std::make_unique<Overlay>());
  Overlay& o = *overlays[k];
  if (o.vertices != vertices) {
    o.vertices = std::move(vertices);
    o.mesh.upload(gl, o.vertices, GL_TRIANGLES);
  }
  mesh(gl, o.mesh, Mat4::Identity(), c, alpha, 0);
}

void GlRenderer::Impl::floor_overlays(QOpenGLFunctions* gl, const Scene& scene) {
  size_t k = 0;
  std::vector<Rgb> colors;
  for (const FloorTile& t : scene.tiles) {
    const bool seen = std::any_of(colors.begin(), colors.end(), [&](const Rgb& c) {
      return c.r == t.color.r && c.g == t.color.g && c.b == t.color.b;
    });
    if (!seen) colors.push_back(t.color);
  }
  for (const Rgb& c : colors) {
    std::vector<float> v;
    for (const FloorTile& t : scene.tiles) {
      if (t.color.r == c.r && t.color.g == c.g && t.color.b == c.b) {
        append_rectangle(t.min, t.max, 0.001f, v);
      }
    }
    draw_overlay(gl, k++, std::move(v), c, 0.6f);
  }
  for (const FloorPath& p : scene.paths) {
    std::vector<float> v;
    append_ribbon(p.points, p.width, 0.005f, v);
    draw_overlay(gl, k++, std::move(v), p.color, 0.95f);
  }
}

void GlRenderer::Impl::shadows(QOpenGLFunctions* gl, const Scene& scene) {
  // Each shadow pixel is darkened once, however many shapes cover it.
  gl->glEnable(GL_STENCIL_TEST);
  gl->glStencilFunc(GL_EQUAL, 0, 0xff);
  gl->glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  const Mat4 flatten = shadow_matrix(scene.light, 0.003f);
  gl->glUniformMatrix4fv(u_flatten, 1, GL_FALSE, flatten.data());
  const Rgb shadow{0.12f, 0.13f, 0.16f};
  solids(gl, scene, 0.5f, 0, &shadow);
  const Mat4 identity = Mat4::Identity();
  gl->glUniformMatrix4fv(u_flatten, 1, GL_FALSE, identity.data());
  gl->glDisable(GL_STENCIL_TEST);
}

void GlRenderer::draw(const Scene& scene, const OrbitCamera& camera, int width, int height) {
  if (!initialized() || width <= 0 || height <= 0) return;
  Impl& d = *d_;
  d.upload_grid(this, scene.grid);
  glViewport(0, 0, width, height);
  glClearColor(scene.background.r, scene.background.g, scene.background.b, 1);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  d.program->bind();
  const Mat4 view_proj =
      camera.projection(static_cast<float>(width) / static_cast<float>(height)) * camera.view();
  const Mat4 identity = Mat4::Identity();
  glUniformMatrix4fv(d.u_view_proj, 1, GL_FALSE, view_proj.data());
  glUniformMatrix4fv(d.u_flatten, 1, GL_FALSE, identity.data());
  glUniform3f(d.u_light, scene.light.x(), scene.light.y(), scene.light.z());
  d.ground_and_grid(this, scene);
  // Slabs falling away are seen through the ground, down in their pits (drawn over next).
  glDisable(GL_DEPTH_TEST);
  for (const Box& b : scene.falling) {
    d.mesh(this, d.cube, translate_scale(b.min, b.max - b.min), b.color, 1, 1);
  }
  glEnable(GL_DEPTH_TEST);
  // Translucent layers on the ground: shadows, then goal regions; they write no depth.
  glEnable(GL_BLEND);
  // The framebuffer's alpha stays 1: QOpenGLWidget composes it as premultiplied, and a
  // translucent one would turn the blended colours into saturated garbage.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glDepthMask(GL_FALSE);
  d.floor_overlays(this, scene);
  if (scene.shadows) d.shadows(this, scene);
  for (const Box& b : scene.boxes) {
    if (b.kind == BoxKind::goal) {
      d.mesh(this, d.cube, translate_scale(b.min, b.max - b.min), b.color, 0.45f, 0);
    }
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  d.solids(this, scene, 1, 1, nullptr);
  // Blasts over the solids, translucent, writing no depth.
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  for (const Ball& b : scene.balls) {
    if (b.alpha >= 1) continue;
    d.mesh(this, d.sphere, translate_scale(b.centre, Eigen::Vector3f::Constant(b.radius)), b.color,
           b.alpha, 0.5f);
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  d.program->release();
}

}  // namespace styleirl::render
