// Mesa's fixed-function pipeline as the reference: every lighting parameter
// is handed to GL through the legacy calls a GL 2.1 program would make
// (glLightfv, glMaterialfv, glLightModel*, glShadeModel), with the matrices
// of api/scene.h loaded by glLoadMatrixd, so that the transforms are the
// same numbers glint uses and only the lighting is under test.
#include "tests/renderer/legacy_gl.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>
#include <string>

#include "renderer/error.h"
#include "renderer/mesh_cache.h"
#include "renderer/shapes.h"

namespace glint::test {
namespace {

void check(const char* where) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", error);
    throw Error(std::string("LegacyRenderer: ") + where + ": GL error " + code);
  }
}

struct Float4 {
  GLfloat v[4];
};
Float4 to_float(const glm::dvec4& c) {
  return {{static_cast<GLfloat>(c.r), static_cast<GLfloat>(c.g), static_cast<GLfloat>(c.b),
           static_cast<GLfloat>(c.a)}};
}

// GL_LIGHTi as a GL 2.1 program sets it. Position and spot direction are
// specified with the modelview that docs/SCENE.md names for the light's space
// loaded: the viewing matrix for "world", the identity for "eye" (§2.14.2:
// GL transforms them by the modelview current at the call).
void set_light(GLenum id, const Light& light, const glm::dmat4& view) {
  glEnable(id);
  const glm::dmat4 modelview = light.space == LightSpace::world ? view : glm::dmat4(1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(glm::value_ptr(modelview));
  glLightfv(id, GL_POSITION, to_float(light.position).v);
  const Float4 spot_direction = to_float(glm::dvec4(light.spot_direction, 0.0));
  glLightfv(id, GL_SPOT_DIRECTION, spot_direction.v);
  glLightfv(id, GL_AMBIENT, to_float(light.ambient).v);
  glLightfv(id, GL_DIFFUSE, to_float(light.diffuse).v);
  glLightfv(id, GL_SPECULAR, to_float(light.specular).v);
  glLightf(id, GL_SPOT_EXPONENT, static_cast<GLfloat>(light.spot_exponent));
  glLightf(id, GL_SPOT_CUTOFF, static_cast<GLfloat>(light.spot_cutoff_deg));
  glLightf(id, GL_CONSTANT_ATTENUATION, static_cast<GLfloat>(light.constant_attenuation));
  glLightf(id, GL_LINEAR_ATTENUATION, static_cast<GLfloat>(light.linear_attenuation));
  glLightf(id, GL_QUADRATIC_ATTENUATION, static_cast<GLfloat>(light.quadratic_attenuation));
}

void set_light_model(const LightModel& model) {
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, to_float(model.ambient).v);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, model.local_viewer ? GL_TRUE : GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, model.two_side ? GL_TRUE : GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, model.color_control == ColorControl::separate_specular
                                                  ? GL_SEPARATE_SPECULAR_COLOR
                                                  : GL_SINGLE_COLOR);
}

// A workaround for a defect of Mesa's fixed-function vertex program (Mesa
// 22.3 src/mesa/main/ffvertex_prog.c, build_lighting(); still there in the
// NIR rewrite). When every shininess in use is 0 (state key
// material_shininess_is_zero) it computes the dot products as
// DP3 dots, normal, VPpli with all four channels written, so dots = n.l in
// x, y, z and w. A light without attenuation or spot cone then takes the
// "degenerate" path, (n.l > 0) for the specular factor, which is right. But
// a light with a spot cone or distance attenuation takes LIT, whose specular
// channel is pow(max(dots.y, 0), dots.w) = (n.l)^(n.l), between 0.69 and 1,
// where GL 2.1 eq. 2.2 gives (n.h)^0 = 1: up to 31% of the specular colour
// is lost (measured: 30/255 on random scenes 3, 25, 42 before this).
// Specifying a shininess of 1e-9 instead of 0 moves Mesa off that key onto
// its general path, LIT with dots.y = n.h and dots.w = 1e-9, where
// (n.h)^1e-9 rounds to exactly 1.0f for any n.h above 2^-60: the spec's
// value. Not where n.h <= 0 < n.l (a normal turned from the viewer, lit
// from the side): there LIT gives max(n.h, 0)^1e-9 = 0 where docs/LIGHTING.md
// (and Mesa's own degenerate path) give 1; so the scenes that rely on this
// keep n.h > 0 (conformance_scenes.cpp). Used only where Mesa would
// otherwise hit the defect, so that its degenerate path stays under test in
// every other scene.
constexpr GLfloat kShininessZeroWorkaround = 1e-9f;

bool hits_mesa_lit_exponent_defect(const Scene& scene) {
  for (const Light& light : scene.lights) {
    if (light.enabled && (light.spot() || (!light.directional() && light.attenuated())))
      return true;
  }
  return false;
}

void set_material(GLenum face, const Material& material, bool avoid_zero_shininess) {
  glMaterialfv(face, GL_AMBIENT, to_float(material.ambient).v);
  glMaterialfv(face, GL_DIFFUSE, to_float(material.diffuse).v);
  glMaterialfv(face, GL_SPECULAR, to_float(material.specular).v);
  glMaterialfv(face, GL_EMISSION, to_float(material.emission).v);
  const auto shininess = static_cast<GLfloat>(material.shininess);
  glMaterialf(face, GL_SHININESS,
              shininess == 0 && avoid_zero_shininess ? kShininessZeroWorkaround : shininess);
}

}  // namespace

LegacyRenderer::LegacyRenderer(EglPlatform platform)
    : context_(platform, GlProfile::compatibility) {}

// The very floats glint uploads into its buffers (renderer/mesh_cache.cpp).
const LegacyRenderer::Buffers& LegacyRenderer::buffers(const Shape& shape) {
  const std::string key = shape_cache_key(shape);
  if (auto found = meshes_.find(key); found != meshes_.end()) return found->second;
  const MeshData mesh = tessellate(shape);
  Buffers b;
  b.index_count = static_cast<int>(mesh.indices.size());
  const std::size_t positions = mesh.positions.size() * sizeof(float);
  const std::size_t normals = mesh.normals.size() * sizeof(float);
  b.normals_offset = positions;
  glGenBuffers(1, &b.vertices);
  glGenBuffers(1, &b.indices);
  glBindBuffer(GL_ARRAY_BUFFER, b.vertices);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions + normals), nullptr, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(positions), mesh.positions.data());
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(positions), static_cast<GLsizeiptr>(normals),
                  mesh.normals.data());
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  check("buffers");
  return meshes_.emplace(key, b).first->second;
}

void LegacyRenderer::draw_object(const Object& object, const glm::dmat4& view, bool avoid_zero_shininess) {
  const Buffers& mesh = buffers(object.shape);
  if (mesh.index_count == 0) return;
  glMatrixMode(GL_MODELVIEW);
  const glm::dmat4 modelview =
      view * model_matrix(object.transform);  // as glint forms it, in double
  glLoadMatrixd(glm::value_ptr(modelview));
  set_material(GL_FRONT, object.material, avoid_zero_shininess);
  set_material(GL_BACK, object.back_material, avoid_zero_shininess);
  // The current colour, what GL draws with GL_LIGHTING disabled (docs/SCENE.md, "Lighting off").
  glColor4fv(to_float(object.material.diffuse).v);
  glFrontFace(object.front_face == FrontFace::cw ? GL_CW : GL_CCW);
  glShadeModel(object.shade_model == ShadeModel::flat ? GL_FLAT : GL_SMOOTH);
  glBindBuffer(GL_ARRAY_BUFFER, mesh.vertices);
  glVertexPointer(3, GL_FLOAT, 0, nullptr);
  glNormalPointer(GL_FLOAT, 0, reinterpret_cast<const void*>(mesh.normals_offset));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.indices);
  glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
}

LegacyRenderer::~LegacyRenderer() {
  if (fbo_ == 0) return;
  try {
    context_.make_current();
  } catch (const Error&) {
    return;  // a destructor must not throw: without the context there is nothing to free
  }
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &color_rb_);
  glDeleteRenderbuffers(1, &depth_rb_);
  for (const auto& [key, mesh] : meshes_) {
    glDeleteBuffers(1, &mesh.vertices);
    glDeleteBuffers(1, &mesh.indices);
  }
}

std::string LegacyRenderer::description() {
  context_.make_current();
  const auto text = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s ? s : "?");
  };
  return text(GL_RENDERER) + ", " + text(GL_VERSION);
}

// A single-sample RGBA8 colour buffer and a 24-bit depth buffer: the formats
// of glint's own framebuffer for png output (renderer/framebuffer.cpp).
void LegacyRenderer::resize(int width, int height) {
  if (fbo_ != 0 && width == width_ && height == height_) return;
  if (fbo_ == 0) {
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(1, &color_rb_);
    glGenRenderbuffers(1, &depth_rb_);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, color_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("LegacyRenderer: framebuffer incomplete");
  width_ = width;
  height_ = height;
  check("resize");
}

std::vector<std::uint8_t> LegacyRenderer::render(const Scene& scene, RenderTimings* timings) {
  using Clock = std::chrono::steady_clock;
  const auto ms_since = [](Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
  };
  auto start = Clock::now();
  context_.make_current();  // glint's Renderer makes its own context current on each render
  resize(scene.width, scene.height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, scene.width, scene.height);
  const Float4 background = to_float(scene.background);
  glClearColor(background.v[0], background.v[1], background.v[2], background.v[3]);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  if (scene.lighting)
    glEnable(GL_LIGHTING);
  else
    glDisable(GL_LIGHTING);
  glEnable(GL_NORMALIZE);  // docs/LIGHTING.md: normals renormalized, as TW enables
  glDisable(GL_COLOR_MATERIAL);
  glFrontFace(GL_CCW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);

  glMatrixMode(GL_PROJECTION);
  const glm::dmat4 projection = projection_matrix(scene.camera, scene.width, scene.height);
  glLoadMatrixd(glm::value_ptr(projection));

  set_light_model(scene.light_model);
  const glm::dmat4 view = view_matrix(scene.camera);
  for (int i = 0; i < 8; ++i) {
    const GLenum id = GL_LIGHT0 + static_cast<GLenum>(i);
    const std::size_t index = static_cast<std::size_t>(i);
    if (index < scene.lights.size() && scene.lights[index].enabled)
      set_light(id, scene.lights[index], view);
    else
      glDisable(id);
  }
  const bool avoid_zero_shininess = hits_mesa_lit_exponent_defect(scene);
  for (const Object& object : scene.objects) draw_object(object, view, avoid_zero_shininess);
  glFinish();
  check("draw");
  if (timings) timings->render_ms = ms_since(start);
  start = Clock::now();

  const int w = scene.width, h = scene.height;
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  std::vector<std::uint8_t> bottom_up(row * static_cast<std::size_t>(h));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  check("glReadPixels");
  std::vector<std::uint8_t> top_down(bottom_up.size());
  for (int y = 0; y < h; ++y)
    std::memcpy(&top_down[static_cast<std::size_t>(y) * row],
                &bottom_up[static_cast<std::size_t>(h - 1 - y) * row], row);
  if (timings) timings->readback_ms = ms_since(start);
  return top_down;
}

}  // namespace glint::test
