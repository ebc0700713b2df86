// Shapes tessellated once per parameter set and kept in GPU buffers, least
// recently used evicted past a byte budget: a repeated request creates no
// buffer.
#pragma once

#include <cstdint>
#include <list>
#include <string>
#include <unordered_map>

#include "api/scene.h"
#include "renderer/gl.h"

namespace glint {

struct GpuMesh {
  GLuint vertex_array = 0, vertex_buffer = 0, index_buffer = 0;
  GLsizei index_count = 0;
  std::size_t bytes = 0;
};

// The shape's identity for caching: its kind and the parameters of that kind
// (a mesh by a hash of its arrays).
std::string shape_cache_key(const Shape& shape);

class MeshCache {
 public:
  explicit MeshCache(std::size_t byte_budget = 256u << 20) : budget_(byte_budget) {}
  ~MeshCache();
  MeshCache(const MeshCache&) = delete;
  MeshCache& operator=(const MeshCache&) = delete;

  const GpuMesh& get(const Shape& shape);  // tessellates and uploads on a miss
  std::uint64_t uploads() const { return uploads_; }

 private:
  using Entry = std::pair<std::string, GpuMesh>;
  void evict_to(std::size_t bytes);
  std::size_t budget_, bytes_ = 0;
  std::list<Entry> lru_;  // most recent first
  std::unordered_map<std::string, std::list<Entry>::iterator> meshes_;
  std::uint64_t uploads_ = 0;
};

}  // namespace glint
