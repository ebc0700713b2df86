// Shader programs, one per feature key, generated from one source
// (shaders/lighting.glsl + glint.vert/glint.frag) with #defines and compiled
// on first use: a scene computes only what it requires (like Mesa's
// ffvertex_prog.c state key and program cache). The same source also builds
// an uber-shader per shade model whose features are uniforms (the benchmark's
// baseline, RendererOptions::uber_shader).
#pragma once

#include <cstdint>
#include <string>

#include "api/limits.h"
#include "api/scene.h"
#include "renderer/gl.h"
#include "renderer/lru_cache.h"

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
  std::size_t bytes = 0;  // what the driver holds for it (program_bytes())
};

// A linked program's memory, estimated: its binary (GL_PROGRAM_BINARY_LENGTH,
// where the driver reports one) plus kProgramOverheadBytes for what no query
// reports (llvmpipe's JIT-compiled variants, the driver's objects).
inline constexpr std::size_t kProgramOverheadBytes = std::size_t{256} << 10;

// An uber program's feature uniforms, from the scene's own (specialized) key.
void set_feature_uniforms(const Program& program, const ProgramKey& features);

// Programs by key, least recently used evicted past a byte budget
// (renderer/lru_cache.h).
class ProgramCache {
 public:
  static constexpr std::size_t kDefaultBytes = std::size_t{32} << 20;

  explicit ProgramCache(std::size_t byte_budget = kDefaultBytes);
  ~ProgramCache();
  ProgramCache(const ProgramCache&) = delete;
  ProgramCache& operator=(const ProgramCache&) = delete;

  // Compiles on first use; throws glint::Error with the info log and key.
  // Valid until the next get().
  const Program& get(const ProgramKey& key);
  std::size_t size() const { return programs_.entries(); }
  std::size_t bytes() const { return programs_.bytes(); }
  std::uint64_t compilations() const { return compilations_; }

 private:
  LruCache<ProgramKey, Program, ProgramKeyHash> programs_;
  Program oversized_;  // one over the whole budget: kept until the next get()
  std::uint64_t compilations_ = 0;
};

}  // namespace glint
