// Shapes tessellated once per parameter set and kept in GPU buffers, least
// recently used evicted past a byte budget (the buffers' bytes): a repeated
// request creates no buffer. A mesh larger than the whole budget is drawn
// and released at end_frame(), never kept.
#pragma once

#include <cstdint>
#include <list>
#include <string>

#include "api/scene.h"
#include "renderer/gl.h"
#include "renderer/lru_cache.h"
#include "renderer/model_import.h"

namespace glint {

struct GpuMesh {
  GLuint vertex_array = 0, vertex_buffer = 0, index_buffer = 0;
  GLsizei index_count = 0;
  std::size_t bytes = 0;
};

// The shape's identity for caching: its kind and the parameters of that kind
// (a mesh by a hash of its arrays, a model by its id: the id is the hash of
// its file, whose import is its mesh).
std::string shape_cache_key(const Shape& shape);

class MeshCache {
 public:
  static constexpr std::size_t kDefaultBytes = std::size_t{128} << 20;

  explicit MeshCache(std::size_t byte_budget = kDefaultBytes);
  ~MeshCache();
  MeshCache(const MeshCache&) = delete;
  MeshCache& operator=(const MeshCache&) = delete;

  // Tessellates and uploads on a miss. The mesh stays valid until the next
  // get() (GL defers the deletion of buffers a queued draw still reads).
  // A "model" shape is loaded through the model loader on a miss only (a
  // bundled model from the binary); one found nowhere throws glint::Error.
  const GpuMesh& get(const Shape& shape);
  void set_model_loader(ModelLoader loader) { load_model_ = std::move(loader); }
  const ModelLoader& model_loader() const { return load_model_; }
  std::uint64_t model_loads() const { return model_loads_; }
  void end_frame();  // releases the meshes too large to keep
  std::uint64_t uploads() const { return uploads_; }
  std::size_t bytes() const { return meshes_.bytes(); }
  std::size_t max_bytes() const { return meshes_.max_bytes(); }

 private:
  Shape load_model(const std::string& id);
  LruCache<std::string, GpuMesh> meshes_;
  std::list<GpuMesh> oversized_;  // drawn this frame, not kept
  std::uint64_t uploads_ = 0, model_loads_ = 0;
  ModelLoader load_model_;
};

}  // namespace glint
