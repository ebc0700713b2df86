// What the validator knows of a model file named by a scene ({"shape":
// "model", "model": "sha256:..."}): its counts and bounds, looked up in a
// catalog the caller supplies (Limits::models). api/ does no I/O: the server
// passes its on-disk store (renderer/model_store.h), the CLI the files it
// imported, a worker the same store; without a catalog every model is unknown.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace glint {

struct ModelInfo {
  std::string id;      // "sha256:<64 hex>" of the file's bytes (the CLI: its NAME)
  std::string format;  // obj, ply, stl, off, gltf, glb
  std::int64_t vertices = 0, triangles = 0;
  glm::dvec3 bounds_min{0}, bounds_max{0};  // of the imported positions, model space
  std::int64_t file_bytes = 0;

  friend bool operator==(const ModelInfo&, const ModelInfo&) = default;
};

class ModelCatalog {
 public:
  virtual ~ModelCatalog() = default;
  // The model's description, or nullopt for an id it does not hold. Must be
  // safe to call from several threads at once.
  virtual std::optional<ModelInfo> find(const std::string& id) const = 0;
};

// fit: the steps that centre the bounds at the origin and scale them into
// the unit sphere (the half-diagonal becomes 1); appended to an object's
// transform they act first, in model space. Empty bounds: none.
glm::dmat4 fit_matrix(const glm::dvec3& bounds_min, const glm::dvec3& bounds_max);

// A ModelInfo from its JSON ({"id","format","vertices","triangles","bounds",
// "fileBytes"}, renderer/model_store.h's info_json), or nullopt if any is
// missing or of the wrong type.
std::optional<ModelInfo> info_from_json(const nlohmann::json& json);

}  // namespace glint
