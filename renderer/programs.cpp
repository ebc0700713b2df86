#include "renderer/programs.h"

#include <algorithm>
#include <sstream>
#include <string_view>
#include <vector>

#include "renderer/error.h"

namespace glint {

std::string_view embedded_shader(std::string_view name);  // generated (cmake/embed.cmake)

namespace {

bool bit(std::uint8_t mask, int i) { return (mask >> i) & 1u; }

std::string bool_array(const char* name, std::uint8_t mask, int count) {
  std::string text =
      "const bool " + std::string(name) + "[" + std::to_string(count) + "] = bool[](";
  for (int i = 0; i < count; ++i)
    text += std::string(i ? ", " : "") + (bit(mask, i) ? "true" : "false");
  return text + ");\n";
}

// Which lights take the hoisted half vector: directional ones, with an
// infinite viewer (the half vector is then constant: the seed's §4.4).
std::uint8_t hoisted_half_mask(const ProgramKey& key) {
  return static_cast<std::uint8_t>(key.local_viewer ? 0 : ~key.positional_mask);
}

GLuint compile_stage(GLenum stage, const std::string& source, const ProgramKey& key) {
  GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  glDeleteShader(shader);
  throw Error(std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
              " shader failed to compile for key [" + key.describe() + "]: " + log);
}

Program link_program(const ProgramKey& key) {
  const std::string common = program_prelude(key) + std::string(embedded_shader("lighting.glsl"));
  GLuint vertex =
      compile_stage(GL_VERTEX_SHADER, common + std::string(embedded_shader("glint.vert")), key);
  GLuint fragment =
      compile_stage(GL_FRAGMENT_SHADER, common + std::string(embedded_shader("glint.frag")), key);
  GLuint id = glCreateProgram();
  glAttachShader(id, vertex);
  glAttachShader(id, fragment);
  glLinkProgram(id);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(id, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[4096] = {};
    glGetProgramInfoLog(id, sizeof log, nullptr, log);
    glDeleteProgram(id);
    throw Error("program failed to link for key [" + key.describe() + "]: " + log);
  }
  auto at = [id](const char* name) { return glGetUniformLocation(id, name); };
  Program program;
  program.id = id;
  program.light_slots = light_slots(key);
  GLint binary_length = 0;
  glGetProgramiv(id, GL_PROGRAM_BINARY_LENGTH, &binary_length);
  program.bytes = static_cast<std::size_t>(std::max(binary_length, 0)) + kProgramOverheadBytes;
  program.uniforms = UniformLocations{at("u_modelview"),         at("u_mvp"),
                                      at("u_normal_matrix"),     at("u_light_position"),
                                      at("u_light_attenuation"), at("u_spot_direction"),
                                      at("u_spot_cos_cutoff"),   at("u_spot_exponent"),
                                      at("u_half_vector"),       at("u_ambient_product"),
                                      at("u_diffuse_product"),   at("u_specular_product"),
                                      at("u_scene_color"),       at("u_alpha"),
                                      at("u_shininess"),         at("u_light_count"),
                                      at("u_local_viewer"),      at("u_two_side"),
                                      at("u_separate_specular"), at("u_reflection_term"),
                                      at("u_positional"),        at("u_spot"),
                                      at("u_attenuated"),        at("u_hoisted_half")};
  return program;
}

}  // namespace

std::string ProgramKey::describe() const {
  static const char* kShade[] = {"flat", "smooth", "phong"};
  std::ostringstream out;
  if (uber) out << "uber ";
  out << kShade[static_cast<int>(shade_model)] << " lights=" << light_count;
  for (int i = 0; i < light_count; ++i)
    out << (i ? "," : ":") << (bit(positional_mask, i) ? "P" : "D")
        << (bit(spot_mask, i) ? "S" : "") << (bit(attenuated_mask, i) ? "A" : "");
  if (reflection_term) out << " reflection";
  if (local_viewer) out << " localViewer";
  if (two_side) out << " twoSide";
  if (separate_specular) out << " separateSpecular";
  if (shininess_zero) out << " shininess0";
  return out.str();
}

std::size_t ProgramKeyHash::operator()(const ProgramKey& key) const {
  std::size_t h = static_cast<std::size_t>(key.shade_model);
  for (std::size_t v :
       {std::size_t(key.uber), std::size_t(key.reflection_term), std::size_t(key.local_viewer),
        std::size_t(key.two_side), std::size_t(key.separate_specular),
        std::size_t(key.shininess_zero), std::size_t(key.light_count),
        std::size_t(key.positional_mask), std::size_t(key.spot_mask),
        std::size_t(key.attenuated_mask)})
    h = h * 31 + v;
  return h;
}

ProgramKey make_program_key(const Scene& scene, const Object& object) {
  ProgramKey key;
  // GL_LIGHTING disabled: one colour at every vertex and on both sides
  // (renderer.cpp's material_uniforms), so no light, side or shade model
  // changes anything: one program, lighting nothing.
  if (!scene.lighting) {
    key.shininess_zero = true;
    return key;
  }
  key.shade_model = object.shade_model;
  key.reflection_term = scene.light_model.specular_term == SpecularTerm::reflection;
  key.local_viewer = scene.light_model.local_viewer;
  key.two_side = scene.light_model.two_side;
  key.separate_specular = scene.light_model.color_control == ColorControl::separate_specular;
  // The back material is used only with two-sided lighting.
  key.shininess_zero = object.material.shininess == 0 &&
                       (!key.two_side || object.back_material.shininess == 0);
  for (const Light& light : scene.lights) {
    if (!light.enabled) continue;
    const auto slot = static_cast<std::uint8_t>(1u << key.light_count);
    // A directional light has no distance: no attenuation code (§2.14.1).
    if (!light.directional()) key.positional_mask |= slot;
    if (!light.directional() && light.attenuated()) key.attenuated_mask |= slot;
    if (light.spot()) key.spot_mask |= slot;
    ++key.light_count;
  }
  return key;
}

ProgramKey uber_program_key(ShadeModel shade_model) {
  ProgramKey key;
  key.shade_model = shade_model;
  key.uber = true;
  return key;
}

int light_slots(const ProgramKey& key) { return key.uber ? kMaxLights : key.light_count; }

std::string program_prelude(const ProgramKey& key) {
  const int slots = light_slots(key);
  std::string text = "#version 450 core\n";
  auto define = [&text](const std::string& name, const std::string& value) {
    text += "#define " + name + " " + value + "\n";
  };
  auto flag = [](bool value) { return std::string(value ? "true" : "false"); };
  // Structural: array sizes and the interface between the stages.
  define("NUM_LIGHTS", std::to_string(slots));
  define("PER_FRAGMENT", key.shade_model == ShadeModel::phong ? "1" : "0");
  define("FLAT", key.shade_model == ShadeModel::flat ? "1" : "0");
  define("BACK_VARYINGS", key.uber || key.two_side ? "1" : "0");
  if (key.uber) {
    // Every feature a uniform, every branch live.
    text +=
        "uniform int u_light_count;\n"
        "uniform bool u_local_viewer, u_two_side, u_separate_specular, u_reflection_term;\n"
        "uniform bool u_positional[NUM_LIGHTS], u_spot[NUM_LIGHTS], u_attenuated[NUM_LIGHTS],"
        " u_hoisted_half[NUM_LIGHTS];\n";
    define("LIGHT_COUNT", "u_light_count");
    define("LOCAL_VIEWER", "u_local_viewer");
    define("TWO_SIDE", "u_two_side");
    define("SEPARATE_SPECULAR", "u_separate_specular");
    define("REFLECTION_TERM", "u_reflection_term");
    define("SHININESS_ZERO", "false");  // power() takes x^0 = 1 at run time
    define("POSITIONAL(i)", "u_positional[i]");
    define("SPOT(i)", "u_spot[i]");
    define("ATTENUATED(i)", "u_attenuated[i]");
    define("HOISTED_HALF(i)", "u_hoisted_half[i]");
    return text;
  }
  // Every feature a constant: the loop unrolls and each `if` folds away.
  define("LIGHT_COUNT", std::to_string(slots));
  define("LOCAL_VIEWER", flag(key.local_viewer));
  define("TWO_SIDE", flag(key.two_side));
  define("SEPARATE_SPECULAR", flag(key.separate_specular));
  define("REFLECTION_TERM", flag(key.reflection_term));
  define("SHININESS_ZERO", flag(key.shininess_zero));
  if (slots > 0) {
    text += bool_array("kPositional", key.positional_mask, slots);
    text += bool_array("kSpot", key.spot_mask, slots);
    text += bool_array("kAttenuated", key.attenuated_mask, slots);
    text += bool_array("kHoistedHalf", hoisted_half_mask(key), slots);
    define("POSITIONAL(i)", "kPositional[i]");
    define("SPOT(i)", "kSpot[i]");
    define("ATTENUATED(i)", "kAttenuated[i]");
    define("HOISTED_HALF(i)", "kHoistedHalf[i]");
  }
  return text;
}

void set_feature_uniforms(const Program& program, const ProgramKey& features) {
  const UniformLocations& at = program.uniforms;
  if (at.light_count < 0) return;  // a specialized program: its features are constants
  auto set_bool = [](GLint location, bool value) {
    if (location >= 0) glUniform1i(location, value ? 1 : 0);
  };
  auto set_mask = [&features](GLint location, std::uint8_t mask) {
    if (location < 0 || features.light_count == 0) return;
    GLint values[kMaxLights] = {};
    for (int i = 0; i < features.light_count; ++i) values[i] = bit(mask, i);
    glUniform1iv(location, features.light_count, values);
  };
  glUniform1i(at.light_count, features.light_count);
  set_bool(at.local_viewer, features.local_viewer);
  set_bool(at.two_side, features.two_side);
  set_bool(at.separate_specular, features.separate_specular);
  set_bool(at.reflection_term, features.reflection_term);
  set_mask(at.positional, features.positional_mask);
  set_mask(at.spot, features.spot_mask);
  set_mask(at.attenuated, features.attenuated_mask);
  set_mask(at.hoisted_half, hoisted_half_mask(features));
}

ProgramCache::ProgramCache(std::size_t byte_budget)
    : programs_(byte_budget, [](Program& program) { glDeleteProgram(program.id); }) {}

const Program& ProgramCache::get(const ProgramKey& key) {
  if (oversized_.id != 0) glDeleteProgram(oversized_.id);
  oversized_ = {};
  if (const Program* found = programs_.find(key)) return *found;
  Program program = link_program(key);
  ++compilations_;
  if (program.bytes <= programs_.max_bytes()) return *programs_.insert(key, program, program.bytes);
  return oversized_ = program;
}

ProgramCache::~ProgramCache() {
  if (oversized_.id != 0) glDeleteProgram(oversized_.id);
}

}  // namespace glint
