// Shader programs, one per feature key, generated from one source
// (shaders/lighting.glsl + glint.vert/glint.frag) with #defines and compiled
// on first use: a scene computes only what it requires (like Mesa's
// ffvertex_prog.c state key and program cache).
#pragma once

#include <cstdint>
#include <functional>
#include <list>
#include <string>
#include <unordered_map>

#include "api/scene.h"
#include "renderer/gl.h"

namespace glint {

struct ProgramKey {
  ShadeModel shade_model = ShadeModel::smooth;
  bool reflection_term = false;
  bool local_viewer = false;
  bool two_side = false;
  bool separate_specular = false;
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

// The GLSL prelude (version, #defines, constant per-light arrays) for a key.
std::string program_prelude(const ProgramKey& key);

struct UniformLocations {
  GLint modelview, mvp, normal_matrix;
  GLint light_position, light_attenuation, spot_direction, spot_cos_cutoff, spot_exponent,
      half_vector, ambient_product, diffuse_product, specular_product;
  GLint scene_color, alpha, shininess;
};

struct Program {
  GLuint id = 0;
  UniformLocations uniforms{};
};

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
