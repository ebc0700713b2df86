#include "renderer/mesh_cache.h"

#include <cstring>
#include <sstream>

#include "renderer/shapes.h"

namespace glint {
namespace {

// FNV-1a over raw bytes: a mesh's arrays are keyed by content.
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h = 1469598103934665603ull) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  return h;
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
  check_gl("MeshCache upload");
  return mesh;
}

void release(const GpuMesh& mesh) {
  glDeleteVertexArrays(1, &mesh.vertex_array);
  glDeleteBuffers(1, &mesh.vertex_buffer);
  glDeleteBuffers(1, &mesh.index_buffer);
}

}  // namespace

std::string shape_cache_key(const Shape& s) {
  std::ostringstream key;
  key.precision(17);
  key << static_cast<int>(s.kind) << ':' << s.radius << ',' << s.size << ',' << s.base << ',' << s.height
      << ',' << s.inner_radius << ',' << s.outer_radius << ',' << s.slices << ',' << s.stacks << ','
      << s.sides << ',' << s.rings << ',' << s.loops << ',' << s.subdivisions[0] << ','
      << s.subdivisions[1];
  if (s.kind == ShapeKind::mesh) {
    std::uint64_t h = fnv1a(s.positions.data(), s.positions.size() * sizeof(double));
    h = fnv1a(s.normals.data(), s.normals.size() * sizeof(double), h);
    h = fnv1a(s.indices.data(), s.indices.size() * sizeof(std::uint32_t), h);
    key << ":mesh:" << s.positions.size() << ',' << s.normals.size() << ',' << s.indices.size() << ','
        << std::hex << h;
  }
  return key.str();
}

const GpuMesh& MeshCache::get(const Shape& shape) {
  std::string key = shape_cache_key(shape);
  if (auto found = meshes_.find(key); found != meshes_.end()) {
    lru_.splice(lru_.begin(), lru_, found->second);
    return found->second->second;
  }
  GpuMesh mesh = upload(tessellate(shape));
  ++uploads_;
  evict_to(budget_ > mesh.bytes ? budget_ - mesh.bytes : 0);
  bytes_ += mesh.bytes;
  lru_.emplace_front(key, mesh);
  meshes_[std::move(key)] = lru_.begin();
  return lru_.front().second;
}

void MeshCache::evict_to(std::size_t bytes) {
  while (bytes_ > bytes && !lru_.empty()) {
    release(lru_.back().second);
    bytes_ -= lru_.back().second.bytes;
    meshes_.erase(lru_.back().first);
    lru_.pop_back();
  }
}

MeshCache::~MeshCache() {
  for (const Entry& entry : lru_) release(entry.second);
}

}  // namespace glint
