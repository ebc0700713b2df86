// Shader programs, one per feature key, generated from one source
// (shaders/lighting.glsl + glint.vert/glint.frag) with #defines and compiled
// on first use: a scene computes only what it requires (like Mesa's
// ffvertex_prog.c state key and program cache). The same source also builds
// an uber-shader per shade model whose features are uniforms (the benchmark's
// baseline, RendererOptions::uber_shader).
#pragma once

#include <cstdint>
#include <list>
#include <string>
#include <unordered_map>

#include "api/limits.h"
#include "api/scene.h"
#include "renderer/gl.h"

namespace glint {

struct ProgramKey {
  ShadeModel shade_model = ShadeModel::smooth;
  // uber: one program for any scene of this shade model, every feature a
  // uniform (set per draw from the scene's own key); the fields below stay
  // at their defaults.
  bool uber = false;
  bool reflection_term = false;
  bool local_viewer = false;
  bool two_side = false;
  bool separate_specular = false;
  // Every material the draw uses has shininess 0: (n.h)^0 = 1, so no half
  // vector, reflection or pow (Mesa's key has the same bit).
  bool shininess_zero = false;
  int light_count = 0;  // enabled lights, compacted in order
  std::uint8_t positional_mask = 0, spot_mask = 0, attenuated_mask = 0;  // bit i: light i

  bool operator==(const ProgramKey&) const = default;
  std::string describe() const;  // "smooth lights=2 P.S ..." for logs and errors
};

struct ProgramKeyHash {
  std::size_t operator()(const ProgramKey& key) const;
};

// The key of one draw: the scene's light model and enabled lights, the object's shade model.
ProgramKey make_program_key(const Scene& scene, const Object& object);

// The uber program's key for a shade model.
ProgramKey uber_program_key(ShadeModel shade_model);

// The GLSL prelude for a key: version, the structural #defines, and each
// feature as a constant (specialized) or as a uniform (uber).
std::string program_prelude(const ProgramKey& key);

// Light slots in the program's arrays: the key's light count, or kMaxLights (uber).
int light_slots(const ProgramKey& key);

struct UniformLocations {
  GLint modelview, mvp, normal_matrix;
  GLint light_position, light_attenuation, spot_direction, spot_cos_cutoff, spot_exponent,
      half_vector, ambient_product, diffuse_product, specular_product;
  GLint scene_color, alpha, shininess;
  // uber programs only (-1 in specialized ones): the features as uniforms.
  GLint light_count, local_viewer, two_side, separate_specular, reflection_term;
  GLint positional, spot, attenuated, hoisted_half;
};

struct Program {
  GLuint id = 0;
  int light_slots = 0;  // stride of the per-side product arrays
  UniformLocations uniforms{};
};

// An uber program's feature uniforms, from the scene's own (specialized) key.
void set_feature_uniforms(const Program& program, const ProgramKey& features);

// Programs by key, least recently used evicted past `capacity`.
class ProgramCache {
 public:
  explicit ProgramCache(std::size_t capacity = 64) : capacity_(capacity) {}
  ~ProgramCache();
  ProgramCache(const ProgramCache&) = delete;
  ProgramCache& operator=(const ProgramCache&) = delete;

  // Compiles on first use; throws glint::Error with the info log and key.
  const Program& get(const ProgramKey& key);
  std::size_t size() const { return programs_.size(); }
  std::uint64_t compilations() const { return compilations_; }

 private:
  using Entry = std::pair<ProgramKey, Program>;
  std::size_t capacity_;
  std::list<Entry> lru_;  // most recent first
  std::unordered_map<ProgramKey, std::list<Entry>::iterator, ProgramKeyHash> programs_;
  std::uint64_t compilations_ = 0;
};

}  // namespace glint
