#include "server/cli_models.h"

#include <fstream>
#include <iostream>
#include <iterator>
#include <string_view>

#include "renderer/error.h"

namespace glint {
namespace {

constexpr const char* kModelsUsage =
    "usage: glint models add FILE [--model-dir DIR]\n"
    "Imports a model file (OBJ, PLY, STL, OFF, glTF 2 .gltf/.glb; docs/MODELS.md) into the model\n"
    "store (default: $XDG_CACHE_HOME/glint/models, else ~/.cache/glint/models, else\n"
    "/tmp/glint-models) and prints its id, the one POST /v1/models gives for the same bytes.\n";

}  // namespace

std::optional<std::pair<std::string, ModelImport>> import_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "glint: cannot read " << path << '\n';
    return std::nullopt;
  }
  std::string bytes(std::istreambuf_iterator<char>(in), {});
  ModelImport imported = import_model(bytes, format_of_path(path), ModelImportLimits{});
  if (!imported.mesh) {
    std::cerr << "glint: " << path << ": " << imported.code << ": " << imported.message << '\n';
    return std::nullopt;
  }
  return std::make_pair(std::move(bytes), std::move(imported));
}

CliModels::CliModels(std::string store_directory) {
  try {
    store_ = std::make_unique<ModelStore>(std::move(store_directory));
  } catch (const Error&) {  // no store: only the names given
  }
}

bool CliModels::add(const std::string& name, const std::string& path) {
  auto file = import_file(path);
  if (!file) return false;
  named_.add(name, file->first, std::move(file->second));
  return true;
}

std::optional<ModelInfo> CliModels::find(const std::string& id) const {
  if (std::optional<ModelInfo> named = named_.find(id)) return named;
  return store_ ? store_->find(id) : std::nullopt;
}

Scene CliModels::drawable(const Scene& scene) const {
  return with_model_meshes(scene, [&](const std::string& id) -> std::optional<ModelMesh> {
    if (std::optional<ModelMesh> named = named_.mesh(id)) return named;
    return store_ ? store_->load_mesh(id) : std::nullopt;
  });
}

int run_models_command(int argc, char** argv) {
  std::string file, directory = ModelStore::default_directory();
  const std::string_view verb = argc > 2 ? argv[2] : "";
  if (verb == "-h" || verb == "--help") {
    std::cout << kModelsUsage;
    return 0;
  }
  for (int i = 3; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--model-dir" && i + 1 < argc) {
      directory = argv[++i];
    } else if (file.empty() && !arg.starts_with("-")) {
      file = arg;
    } else {
      std::cerr << "glint: unexpected argument '" << arg << "'\n" << kModelsUsage;
      return 2;
    }
  }
  if (verb != "add" || file.empty()) {
    std::cerr << kModelsUsage;
    return 2;
  }
  auto imported = import_file(file);
  if (!imported) return 1;
  try {
    ModelStore store(directory);
    const ModelInfo info = store.put(imported->first, imported->second.format, *imported->second.mesh);
    store.evict(info.id);
    std::cout << info.id << '\n';
    std::cerr << "glint: " << file << ": " << info.format << ", " << info.vertices << " vertices, " << info.triangles
              << " triangles, stored in " << store.directory() << '\n';
  } catch (const Error& error) {
    std::cerr << "glint: " << error.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace glint
