#include "renderer/bundled_meshes.h"

#include <map>

#include "api/bundled_models.h"

namespace glint {
namespace {

std::map<std::string, ModelMesh> import_bundled() {
  std::map<std::string, ModelMesh> meshes;
  for (const BundledModel& model : bundled_models()) {
    ModelImport imported = import_model(model.bytes, format_from_name(model.info.format), ModelImportLimits{});
    if (imported.mesh) meshes.emplace(model.info.id, std::move(*imported.mesh));
  }
  return meshes;
}

}  // namespace

std::optional<ModelMesh> bundled_mesh(const std::string& id) {
  if (find_bundled_model(id) == nullptr) return std::nullopt;  // no import for other ids
  static const std::map<std::string, ModelMesh> meshes = import_bundled();  // once, thread-safe
  const auto found = meshes.find(id);
  return found != meshes.end() ? std::optional<ModelMesh>(found->second) : std::nullopt;
}

}  // namespace glint
