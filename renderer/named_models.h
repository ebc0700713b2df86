// Models named by whoever imports them in this process, not stored: the
// CLI's `--model NAME=FILE` (server/cli_models.h) and the golden model cases
// (tests/renderer/golden_test.cpp). A scene names one by NAME.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "api/model_catalog.h"
#include "renderer/model_import.h"

namespace glint {

class NamedModels : public ModelCatalog {
 public:
  // `imported` must hold a mesh (import_model() succeeded on `file_bytes`).
  void add(const std::string& name, std::string_view file_bytes, ModelImport imported);
  std::optional<ModelInfo> find(const std::string& name) const override;
  std::optional<ModelMesh> mesh(const std::string& name) const;

 private:
  std::map<std::string, std::pair<ModelInfo, ModelMesh>> named_;
};

// The format a file name's ending says ("x.obj": obj), or nullopt.
std::optional<ModelFormat> format_of_path(std::string_view path);

}  // namespace glint
