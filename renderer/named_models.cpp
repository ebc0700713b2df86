#include "renderer/named_models.h"

#include "renderer/model_store.h"

namespace glint {

void NamedModels::add(const std::string& name, std::string_view file_bytes, ModelImport imported) {
  ModelInfo info = describe_model(name, file_bytes, imported.format, *imported.mesh);
  named_[name] = {std::move(info), std::move(*imported.mesh)};
}

std::optional<ModelInfo> NamedModels::find(const std::string& name) const {
  const auto found = named_.find(name);
  return found != named_.end() ? std::optional<ModelInfo>(found->second.first) : std::nullopt;
}

std::optional<ModelMesh> NamedModels::mesh(const std::string& name) const {
  const auto found = named_.find(name);
  return found != named_.end() ? std::optional<ModelMesh>(found->second.second) : std::nullopt;
}

std::optional<ModelFormat> format_of_path(std::string_view path) {
  const std::size_t dot = path.rfind('.');
  return dot == std::string_view::npos ? std::nullopt : format_from_name(path.substr(dot));
}

}  // namespace glint
