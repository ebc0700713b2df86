#include "renderer/mesh_cache.h"

#include <cstring>
#include <sstream>

#include "renderer/bundled_meshes.h"
#include "renderer/error.h"
#include "renderer/model_store.h"
#include "renderer/sha256.h"
#include "renderer/shapes.h"

namespace glint {
namespace {

void release(const GpuMesh& mesh) {
  glDeleteVertexArrays(1, &mesh.vertex_array);
  glDeleteBuffers(1, &mesh.vertex_buffer);
  glDeleteBuffers(1, &mesh.index_buffer);
}

GpuMesh upload(const MeshData& data) {
  GpuMesh mesh;
  const std::size_t vertices = data.vertex_count();
  std::vector<float> interleaved(vertices * 6);
  for (std::size_t v = 0; v < vertices; ++v) {
    std::memcpy(&interleaved[v * 6], &data.positions[v * 3], 3 * sizeof(float));
    std::memcpy(&interleaved[v * 6 + 3], &data.normals[v * 3], 3 * sizeof(float));
  }
  glCreateVertexArrays(1, &mesh.vertex_array);
  glCreateBuffers(1, &mesh.vertex_buffer);
  glCreateBuffers(1, &mesh.index_buffer);
  glNamedBufferStorage(mesh.vertex_buffer, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
                       interleaved.data(), 0);
  glNamedBufferStorage(mesh.index_buffer, static_cast<GLsizeiptr>(data.indices.size() * sizeof(std::uint32_t)),
                       data.indices.data(), 0);
  const GLuint va = mesh.vertex_array;
  glVertexArrayVertexBuffer(va, 0, mesh.vertex_buffer, 0, 6 * sizeof(float));
  glVertexArrayElementBuffer(va, mesh.index_buffer);
  for (GLuint attribute : {0u, 1u}) {  // 0: a_position, 1: a_normal
    glEnableVertexArrayAttrib(va, attribute);
    glVertexArrayAttribFormat(va, attribute, 3, GL_FLOAT, GL_FALSE, attribute * 3 * sizeof(float));
    glVertexArrayAttribBinding(va, attribute, 0);
  }
  mesh.index_count = static_cast<GLsizei>(data.indices.size());
  mesh.bytes = interleaved.size() * sizeof(float) + data.indices.size() * sizeof(std::uint32_t);
  try {
    check_gl("MeshCache upload");
  } catch (...) {  // out of memory: nothing half-made is left behind
    release(mesh);
    throw;
  }
  return mesh;
}

}  // namespace

std::string shape_cache_key(const Shape& s) {
  std::ostringstream key;
  key.precision(17);
  key << static_cast<int>(s.kind) << ':' << s.radius << ',' << s.size << ',' << s.base << ',' << s.height
      << ',' << s.inner_radius << ',' << s.outer_radius << ',' << s.slices << ',' << s.stacks << ','
      << s.sides << ',' << s.rings << ',' << s.loops << ',' << s.subdivisions[0] << ','
      << s.subdivisions[1];
  if (s.kind == ShapeKind::model) key << ":model:" << s.model;
  if (s.kind == ShapeKind::mesh) {
    // SHA-256 of the arrays with their lengths: a collision, which would draw
    // one scene's geometry under another's ETag, cannot be built on purpose
    // (64-bit FNV's could).
    Sha256 hash;
    for (std::size_t count : {s.positions.size(), s.normals.size(), s.indices.size()})
      hash.update(&count, sizeof count);
    hash.update(s.positions.data(), s.positions.size() * sizeof(double));
    hash.update(s.normals.data(), s.normals.size() * sizeof(double));
    hash.update(s.indices.data(), s.indices.size() * sizeof(std::uint32_t));
    const Sha256Digest digest = hash.digest();
    key << ":mesh:" << to_hex(digest.data(), digest.size());
  }
  return key.str();
}

Shape MeshCache::load_model(const std::string& id) {
  std::optional<ModelMesh> mesh = load_model_ ? load_model_(id) : std::nullopt;
  if (!mesh) mesh = bundled_mesh(id);  // built in (api/bundled_models.h)
  if (!mesh) throw Error("the model " + id + " is not stored (removed or evicted, or no model store)");
  ++model_loads_;
  return model_mesh_shape(*mesh);
}

MeshCache::MeshCache(std::size_t byte_budget) : meshes_(byte_budget, [](GpuMesh& mesh) { release(mesh); }) {}

const GpuMesh& MeshCache::get(const Shape& shape) {
  std::string key = shape_cache_key(shape);
  if (const GpuMesh* found = meshes_.find(key)) return *found;
  GpuMesh mesh = upload(tessellate(shape.kind == ShapeKind::model ? load_model(shape.model) : shape));
  ++uploads_;
  if (mesh.bytes <= meshes_.max_bytes()) return *meshes_.insert(key, mesh, mesh.bytes);
  return oversized_.emplace_back(mesh);
}

void MeshCache::end_frame() {
  for (const GpuMesh& mesh : oversized_) release(mesh);
  oversized_.clear();
}

MeshCache::~MeshCache() { end_frame(); }

}  // namespace glint
