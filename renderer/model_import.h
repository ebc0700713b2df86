// Model files -> one triangle mesh, by Assimp 5.2 (docs/MODELS.md).
//
// Untrusted bytes: call this only in a worker process (server/worker_main.cpp)
// or the CLI, never in the HTTP process. Assimp reads the one buffer given and
// nothing else: no file beside it (an OBJ's mtllib, a glTF's external buffer
// or image) is opened, so a file can never pull local files into a model.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "api/model_catalog.h"

namespace glint {

enum class ModelFormat { obj, ply, stl, off, gltf, glb };

std::string_view format_name(ModelFormat format);  // "obj", ..., "glb"
// "obj", "OBJ", ".obj", "model/obj", "model/stl", "model/gltf+json", ... ;
// nullopt for anything else.
std::optional<ModelFormat> format_from_name(std::string_view name);
// From the first bytes: "glTF" (GLB), "ply", "OFF", a JSON object (glTF),
// "solid" (ASCII STL), a binary STL's exact size, OBJ's v/f lines.
std::optional<ModelFormat> sniff_format(std::string_view bytes);
std::string format_names();  // "obj, ply, stl, off, gltf, glb"

struct ModelImportLimits {
  std::int64_t max_vertices = 4'000'000;
  std::int64_t max_triangles = 4'000'000;
};

// The imported model: every mesh of the file, node transforms applied,
// merged; positions and normals x,y,z per vertex (normals: the file's, or
// where a mesh has none area-weighted as for a scene's mesh), three indices
// per triangle.
struct ModelMesh {
  std::vector<float> positions, normals;
  std::vector<std::uint32_t> indices;
  std::int64_t vertex_count() const { return static_cast<std::int64_t>(positions.size() / 3); }
  std::int64_t triangle_count() const { return static_cast<std::int64_t>(indices.size() / 3); }
};

struct ModelImport {
  std::optional<ModelMesh> mesh;  // set exactly when code is empty
  ModelFormat format = ModelFormat::obj;
  std::string code;     // "unsupported_format", "invalid_model", "no_triangles", "too_many_vertices", ...
  std::string message;  // what is wrong, in words
};

// Never throws for any bytes (a crash inside Assimp is what the worker
// process is for). `format`: nullopt sniffs it.
ModelImport import_model(std::string_view bytes, std::optional<ModelFormat> format,
                         const ModelImportLimits& limits);

// The bounds of the positions; zero for none.
void mesh_bounds(const ModelMesh& mesh, glm::dvec3& bounds_min, glm::dvec3& bounds_max);

// A stored model's mesh by its id, or nullopt when it is not stored.
using ModelLoader = std::function<std::optional<ModelMesh>(const std::string& id)>;

}  // namespace glint
