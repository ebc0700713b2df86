#include "renderer/renderer.h"

#include <algorithm>
#include <chrono>
#include <string>

#include "api/lighting.h"
#include "api/parse.h"
#include "api/presets.h"
#include "api/terms.h"
#include "renderer/clock.h"
#include "renderer/egl_context.h"
#include "renderer/error.h"
#include "renderer/framebuffer.h"
#include "renderer/gl.h"
#include "renderer/mesh_cache.h"
#include "renderer/model_store.h"
#include "renderer/programs.h"
#include "api/detail.h"
#include "renderer/reference_renderer.h"

namespace glint {

void check_gl(const char* where) {
  GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", error);
    throw Error(std::string(where) + ": GL error " + code);
  }
}

namespace {

std::string gl_string(GLenum name) {
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text ? text : "";
}

glm::mat4 to_float(const glm::dmat4& m) { return glm::mat4(m); }

// Per-draw uniforms that depend on the material: the products of material
// and light colours, per side (0 front, 1 back), as Mesa forms them.
struct MaterialUniforms {
  std::vector<glm::vec3> ambient, diffuse, specular;  // [side * slots + i], unused slots zero
  glm::vec3 scene_color[2];
  float alpha[2], shininess[2];
};

// A product as a float the shader can sum and scale without reaching Inf
// (Inf x 0 is NaN, and GLSL leaves clamp(NaN) undefined): within +-1e30,
// which saturates a colour as surely as anything larger.
glm::vec3 drawable(const glm::dvec3& product) { return glm::clamp(product, -1e30, 1e30); }

// `slots`: the program's light slots (the light count, or 8 for an uber program).
MaterialUniforms material_uniforms(const Scene& scene, const std::vector<EyeLight>& lights,
                                   const Object& object, int slots) {
  MaterialUniforms u;
  const auto size = static_cast<std::size_t>(2 * slots);
  u.ambient.assign(size, glm::vec3(0));
  u.diffuse.assign(size, glm::vec3(0));
  u.specular.assign(size, glm::vec3(0));
  const Material* sides[2] = {&object.material, &object.back_material};
  for (int side = 0; side < 2; ++side) {
    const Material& m = *sides[side];
    for (std::size_t i = 0; i < lights.size(); ++i) {
      const EyeLight& light = lights[i];
      const std::size_t slot = static_cast<std::size_t>(side * slots) + i;
      u.ambient[slot] = drawable(glm::dvec3(m.ambient) * glm::dvec3(light.ambient));
      u.diffuse[slot] = drawable(glm::dvec3(m.diffuse) * glm::dvec3(light.diffuse));
      u.specular[slot] = drawable(glm::dvec3(m.specular) * glm::dvec3(light.specular));
    }
    u.scene_color[side] =
        drawable(glm::dvec3(m.emission) + glm::dvec3(m.ambient) * glm::dvec3(scene.light_model.ambient));
    u.alpha[side] = static_cast<float>(m.diffuse.a);
    u.shininess[side] = static_cast<float>(m.shininess);
    // GL_LIGHTING disabled: the current colour, the front material's diffuse
    // (as glColor4fv(diffuse) would set it), on both sides; no emission, no
    // ambient (there are no lights: the products stay zero). The shader clamps it.
    if (!scene.lighting) {
      u.scene_color[side] = drawable(glm::dvec3(object.material.diffuse));
      u.alpha[side] = static_cast<float>(object.material.diffuse.a);
    }
  }
  return u;
}

// The scene's lights as uniform arrays (eye space, float).
struct LightUniforms {
  std::vector<glm::vec3> position, attenuation, spot_direction, half_vector;
  std::vector<float> spot_cos_cutoff, spot_exponent;
};

// A float holds up to 3.4e38, and the shader's lengths need room above the
// light's distance: a light farther than 1e30 is drawn at 1e30 in its
// direction, with its attenuation worked out in double at its true distance
// (over a scene of ordinary size it varies by 1e-30 of itself). Its
// directions are then the true ones to 1e-30.
constexpr double kFarthestLight = 1e30;

LightUniforms light_uniforms(const std::vector<EyeLight>& lights) {
  LightUniforms u;
  for (const EyeLight& light : lights) {
    glm::dvec3 position = light.positional ? light.position : light.direction;
    glm::dvec3 attenuation = light.attenuation;
    if (const double distance = length_of(position); light.positional && distance > kFarthestLight) {
      position *= kFarthestLight / distance;
      attenuation = {attenuation_denominator(light.attenuation, distance), 0, 0};
    }
    u.position.emplace_back(position);
    u.attenuation.emplace_back(attenuation);
    u.spot_direction.emplace_back(light.spot_direction);
    u.half_vector.emplace_back(normalized(light.direction + glm::dvec3(0, 0, 1)));  // infinite viewer
    u.spot_cos_cutoff.push_back(static_cast<float>(light.spot_cos_cutoff));
    u.spot_exponent.push_back(static_cast<float>(light.spot_exponent));
  }
  return u;
}

void set_vec3s(GLint location, const std::vector<glm::vec3>& values) {
  if (location >= 0 && !values.empty())
    glUniform3fv(location, static_cast<GLsizei>(values.size()), &values[0].x);
}
void set_floats(GLint location, const float* values, std::size_t count) {
  if (location >= 0 && count > 0) glUniform1fv(location, static_cast<GLsizei>(count), values);
}

void set_light_uniforms(const UniformLocations& at, const LightUniforms& u) {
  set_vec3s(at.light_position, u.position);
  set_vec3s(at.light_attenuation, u.attenuation);
  set_vec3s(at.spot_direction, u.spot_direction);
  set_vec3s(at.half_vector, u.half_vector);
  set_floats(at.spot_cos_cutoff, u.spot_cos_cutoff.data(), u.spot_cos_cutoff.size());
  set_floats(at.spot_exponent, u.spot_exponent.data(), u.spot_exponent.size());
}

void set_material_uniforms(const UniformLocations& at, const MaterialUniforms& u) {
  set_vec3s(at.ambient_product, u.ambient);
  set_vec3s(at.diffuse_product, u.diffuse);
  set_vec3s(at.specular_product, u.specular);
  if (at.scene_color >= 0) glUniform3fv(at.scene_color, 2, &u.scene_color[0].x);
  set_floats(at.alpha, u.alpha, 2);
  set_floats(at.shininess, u.shininess, 2);
}

void set_transform_uniforms(const UniformLocations& at, const glm::dmat4& projection,
                            const glm::dmat4& modelview) {
  const glm::mat4 mv = to_float(modelview);
  const glm::mat4 mvp = to_float(projection * modelview);
  // Normals go to eye space by the inverse transpose (§2.11.3), formed in double.
  const glm::mat3 normal_matrix(glm::transpose(glm::inverse(glm::dmat3(modelview))));
  glUniformMatrix4fv(at.modelview, 1, GL_FALSE, &mv[0][0]);
  glUniformMatrix4fv(at.mvp, 1, GL_FALSE, &mvp[0][0]);
  glUniformMatrix3fv(at.normal_matrix, 1, GL_FALSE, &normal_matrix[0][0]);
}

// Reads the (resolved) colour buffer into the image's own vector, top row
// first as drawn (glClipControl's upper-left origin, set with the context):
// one allocation per image and no flip. A fresh multi-MB vector is fresh
// pages from the kernel (glibc trims and re-maps large blocks): measured at
// ~20 ms of page faults for a 1024x1024 readback that takes 0.4 ms into
// resident memory (docs/PERFORMANCE.md).
template <typename T>
std::vector<T> read_pixels(const Framebuffer& fb, GLenum type) {
  const int w = fb.spec.width, h = fb.spec.height;
  std::vector<T> pixels(static_cast<std::size_t>(w) * h * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fb.read_fbo());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, type, pixels.data());
  check_gl("glReadPixels");
  return pixels;
}

}  // namespace

struct Renderer::Impl {
  EglContext context;
  GlInfo info;
  ProgramCache programs;
  MeshCache meshes;
  FramebufferCache framebuffers;
  bool uber_shader;

  explicit Impl(const RendererOptions& options)
      : context(platform_from_environment(options.platform), GlProfile::core),
        uber_shader(options.uber_shader) {
    info.egl_platform = context.platform_name();
    info.egl_vendor = context.egl_vendor();
    info.egl_version = context.egl_version();
    info.gl_vendor = gl_string(GL_VENDOR);
    info.gl_renderer = gl_string(GL_RENDERER);
    info.gl_version = gl_string(GL_VERSION);
    info.glsl_version = gl_string(GL_SHADING_LANGUAGE_VERSION);
    glGetIntegerv(GL_MAX_SAMPLES, &info.max_samples);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &info.max_renderbuffer_size);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, info.max_viewport_dims);
    check_gl("Renderer: querying limits");
    // Window y runs down (GL 4.5 §13.7, ARB_clip_control): the image's top
    // row is the framebuffer's first, so glReadPixels returns it top row
    // first with no flip (a pass over the image: ~0.2 ms at 512², ~1 ms at
    // 1024² here). Facing is defined so that it is unchanged: front faces
    // and gl_FrontFacing are what they were.
    glClipControl(GL_UPPER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    check_gl("Renderer: glClipControl");
  }

  void draw_objects(const Scene& scene, RenderStats& stats) {
    const std::vector<EyeLight> lights = scene.lighting ? eye_lights(scene) : std::vector<EyeLight>{};
    const LightUniforms light_values = light_uniforms(lights);
    const glm::dmat4 view = view_matrix(scene.camera);
    const glm::dmat4 projection = projection_matrix(scene.camera, scene.width, scene.height);
    for (const Object& object : scene.objects) {
      const ProgramKey features = make_program_key(scene, object);
      const Program& program =
          programs.get(uber_shader ? uber_program_key(features.shade_model) : features);
      glUseProgram(program.id);
      // gl_FrontFacing follows it, and with it the side two-sided lighting picks.
      glFrontFace(object.front_face == FrontFace::cw ? GL_CW : GL_CCW);
      set_feature_uniforms(program, features);  // uber only
      set_transform_uniforms(program.uniforms, projection, view * model_matrix(object.transform));
      set_light_uniforms(program.uniforms, light_values);
      set_material_uniforms(program.uniforms,
                            material_uniforms(scene, lights, object, program.light_slots));
      const GpuMesh& mesh = meshes.get(object.shape);
      glBindVertexArray(mesh.vertex_array);
      glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
      stats.triangles += mesh.index_count / 3;
    }
    glBindVertexArray(0);
    check_gl("Renderer: draw");
  }

  Image render(const Scene& scene, RenderStats& stats) {
    auto start = Clock::now();
    context.make_current();  // another context (a test's) may have been made current
    const Framebuffer& fb = framebuffers.get({scene.width, scene.height, scene.samples, scene.format});
    glBindFramebuffer(GL_FRAMEBUFFER, fb.draw_fbo);
    glViewport(0, 0, scene.width, scene.height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    const glm::vec4 background(scene.background);
    glClearColor(background.r, background.g, background.b, background.a);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_objects(scene, stats);
    glFinish();
    stats.timings.render_ms = ms_since(start);

    start = Clock::now();
    if (fb.resolve_fbo) {
      glBlitNamedFramebuffer(fb.draw_fbo, fb.resolve_fbo, 0, 0, scene.width, scene.height, 0, 0,
                             scene.width, scene.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    Image image;
    image.width = scene.width;
    image.height = scene.height;
    image.format = scene.format;
    switch (scene.format) {
      case ImageFormat::png: image.rgba8 = read_pixels<std::uint8_t>(fb, GL_UNSIGNED_BYTE); break;
      case ImageFormat::png16: image.rgba16 = read_pixels<std::uint16_t>(fb, GL_UNSIGNED_SHORT); break;
      case ImageFormat::exr: image.rgba32f = read_pixels<float>(fb, GL_FLOAT); break;
    }
    stats.timings.readback_ms = ms_since(start);
    // What is too large to keep goes now, not at the next request.
    framebuffers.end_frame();
    meshes.end_frame();
    return image;
  }
};

namespace {

// The scenes warm_up() draws, at the default size, samples 1, PNG. A key
// is the scene's lights and light model with one object's shade model, so
// every scene in every shade model covers every key the scene can have.
std::vector<Scene> warm_up_scenes() {
  std::vector<Scene> scenes;
  Scene one_light;  // GL_LIGHT0's default: white, directional from +z
  one_light.objects.emplace_back();
  one_light.objects.back().shape = default_shape(ShapeKind::sphere);
  Scene point_light = one_light;
  point_light.lights.front().position = glm::dvec4(2, 2, 2, 1);
  std::vector<Scene> bases = {one_light, point_light};
  for (const PresetInfo& preset : list_presets()) {
    ParseResult parsed = parse_scene(*preset_scene(preset.name));
    if (parsed.scene) bases.push_back(std::move(*parsed.scene));
  }
  const Scene defaults;
  for (Scene scene : bases) {
    scene.width = defaults.width;
    scene.height = defaults.height;
    scene.samples = 1;
    scene.format = ImageFormat::png;
    scene.renderer = RendererKind::gl;  // what is warmed is GL's programs and meshes
    for (ShadeModel shade : {ShadeModel::flat, ShadeModel::smooth, ShadeModel::phong}) {
      for (Object& object : scene.objects) object.shade_model = shade;
      scenes.push_back(scene);
    }
  }
  return scenes;
}

}  // namespace

Renderer::Renderer(const RendererOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

const GlInfo& Renderer::info() const { return impl_->info; }

Limits Renderer::gl_limits() const {
  Limits limits;
  const int size = std::min({impl_->info.max_renderbuffer_size, impl_->info.max_viewport_dims[0],
                             impl_->info.max_viewport_dims[1]});
  limits.max_width = std::min(limits.max_width, size);
  limits.max_height = std::min(limits.max_height, size);
  // A GPU may report 32 or more: the server's limit (8) still caps it, as
  // every sample is colour and depth memory per pixel.
  limits.max_samples = std::min(limits.max_samples, impl_->info.max_samples);
  return limits;
}

Image Renderer::render(const Scene& scene, RenderStats* stats, Clock::time_point deadline) {
  // Only the chosen terms (api/terms.h): the scene with the others' colours
  // zero, so the shader's products (and the reference's light_point()) hold
  // just those contributions.
  if (!scene.terms.empty()) return render(select_terms(scene), stats, deadline);
  // A model whose fit is still to apply (a scene not through
  // with_model_fits(): a preset's bundled model, as warm_up() draws it) gets
  // it from the bundled models' bounds; any other throws glint::Error, never
  // a bad draw.
  if (std::any_of(scene.objects.begin(), scene.objects.end(),
                  [](const Object& object) { return object.shape.kind == ShapeKind::model && object.shape.fit; }))
    return render(with_model_fits(scene, nullptr), stats, deadline);
  RenderStats local;
  RenderStats& out = stats ? *stats : local;
  out = {};
  if (scene.renderer == RendererKind::reference) {
    // The exact CPU ray caster: no GL, the same Image.
    const auto start = Clock::now();
    const bool models = std::any_of(scene.objects.begin(), scene.objects.end(),
                                    [](const Object& object) { return object.shape.kind == ShapeKind::model; });
    Image image = render_reference(models ? with_model_meshes(scene, impl_->meshes.model_loader()) : scene,
                                   {.deadline = deadline});
    out.timings.render_ms = ms_since(start);
    return image;
  }
  // detail "auto" (api/detail.h): counts from the projected size. Only
  // a scene that asks for it pays for the copy.
  return any_automatic(scene) ? impl_->render(resolve_detail(scene), out) : impl_->render(scene, out);
}

WarmUpStats Renderer::warm_up() {
  const auto start = Clock::now();
  const std::uint64_t compiled_before = impl_->programs.compilations();
  WarmUpStats stats;
  for (const Scene& scene : warm_up_scenes()) {
    render(scene);  // as a request would be drawn: detail "auto" resolved
    ++stats.scenes;
  }
  stats.programs = static_cast<int>(impl_->programs.compilations() - compiled_before);
  stats.elapsed_ms = ms_since(start);
  return stats;
}

void Renderer::set_model_loader(ModelLoader loader) { impl_->meshes.set_model_loader(std::move(loader)); }

CacheStats Renderer::cache_stats() const {
  CacheStats stats;
  stats.program_compilations = impl_->programs.compilations();
  stats.programs = impl_->programs.size();
  stats.mesh_uploads = impl_->meshes.uploads();
  stats.model_loads = impl_->meshes.model_loads();
  stats.framebuffer_creations = impl_->framebuffers.creations();
  return stats;
}

}  // namespace glint
