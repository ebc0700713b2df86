// The CLI's models: `glint render --model NAME=FILE` (the scene says
// "model": "NAME") and `glint models add FILE`. The CLI imports in its own
// process: the files are the user's own, on the user's machine (a server
// imports only in its workers, server/worker_main.cpp).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "api/model_catalog.h"
#include "api/scene.h"
#include "renderer/model_store.h"
#include "renderer/named_models.h"

namespace glint {

// NAME -> the imported file; an id "sha256:..." not given by name is looked
// up in the model store of `store_directory` (if it opens).
class CliModels : public ModelCatalog {
 public:
  explicit CliModels(std::string store_directory = ModelStore::default_directory());
  // Imports FILE as NAME; false (and the reason on stderr) if it cannot.
  bool add(const std::string& name, const std::string& path);
  std::optional<ModelInfo> find(const std::string& id) const override;
  Scene drawable(const Scene& scene) const;  // with_model_meshes over the names, then the store

 private:
  NamedModels named_;
  std::unique_ptr<ModelStore> store_;
};

// Reads and imports a file; the reason on stderr and nullopt on failure.
std::optional<std::pair<std::string, ModelImport>> import_file(const std::string& path);

// glint models add FILE [--model-dir DIR]: imports, stores, prints the id.
int run_models_command(int argc, char** argv);

}  // namespace glint
