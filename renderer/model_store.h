// The content-addressed model store (docs/MODELS.md): a directory that every
// worker and every replica may share. Per model, named by the SHA-256 of the
// file's bytes:
//
//   <hex>.orig  the file as uploaded
//   <hex>.mesh  the imported mesh (ModelMesh, little-endian binary below),
//               so a render never runs Assimp again
//   <hex>.json  its ModelInfo; written last, so its presence means complete
//
// Every file is written to a temporary name and renamed: a reader sees a
// whole file or none, and two processes storing the same bytes write the
// same content (a late copy is harmless). The .json's mtime is the model's
// last use: find() and load_mesh() touch it, evict() removes the least
// recently used models until the store's bytes fit its budget.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/model_catalog.h"
#include "api/scene.h"
#include "renderer/model_import.h"

namespace glint {

class ModelStore : public ModelCatalog {
 public:
  static constexpr std::int64_t kDefaultMaxBytes = std::int64_t{1} << 30;  // 1 GiB

  // Creates the directory (and its parents) if needed; throws glint::Error
  // if it cannot.
  explicit ModelStore(std::string directory, std::int64_t max_bytes = kDefaultMaxBytes);

  // $XDG_CACHE_HOME/glint/models, else $HOME/.cache/glint/models, else /tmp/glint-models.
  static std::string default_directory();
  static std::string id_of(std::string_view file_bytes);  // "sha256:<64 lowercase hex>"
  static bool valid_id(std::string_view id);

  const std::string& directory() const { return directory_; }
  std::int64_t max_bytes() const { return max_bytes_; }

  std::optional<ModelInfo> find(const std::string& id) const override;  // touches it
  std::vector<ModelInfo> list() const;  // most recently used first
  bool remove(const std::string& id);   // false: it was not there
  // Writes the model (throws glint::Error on an I/O failure) and returns its info.
  ModelInfo put(std::string_view file_bytes, ModelFormat format, const ModelMesh& mesh);
  std::optional<ModelMesh> load_mesh(const std::string& id) const;  // touches it
  // Removes least recently used models, never `keep`, until bytes() <= max_bytes().
  // Returns how many were removed.
  int evict(const std::string& keep = {});
  std::int64_t bytes() const;  // of every complete model's three files

 private:
  std::string path(const std::string& id, std::string_view extension) const;
  std::string directory_;
  std::int64_t max_bytes_;
};

// Each "model" object of the scene becomes the "mesh" the stored model is,
// with fit's matrix appended to its transform (acting first, in model space);
// the rest is unchanged. `load` returns a model's mesh or nullopt; an id it
// does not find is a bundled model's (renderer/bundled_meshes.h), else throws
// glint::Error (the model was removed after validation). `load` may be empty.
Scene with_model_meshes(const Scene& scene, const ModelLoader& load);

// The GL renderer's way: each "model" object stays a model (the renderer's
// mesh cache loads it by its id, only when its buffers are not already
// there: Renderer::set_model_loader) and gets fit's matrix from the
// catalog's bounds, the same matrix with_model_meshes() appends (and fit
// false: it is applied). An id neither the catalog (null: none) nor the
// bundled models (api/bundled_models.h) have throws glint::Error.
Scene with_model_fits(const Scene& scene, const ModelCatalog* catalog);

// The stored model as the scene's "mesh" shape that draws it.
Shape model_mesh_shape(const ModelMesh& mesh);

ModelInfo describe_model(const std::string& id, std::string_view file_bytes, ModelFormat format,
                         const ModelMesh& mesh);
nlohmann::json info_json(const ModelInfo& info);  // {"id","format","vertices","triangles","bounds",...}
// info_from_json, its inverse: api/model_catalog.h

}  // namespace glint
