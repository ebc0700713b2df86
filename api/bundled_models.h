// The models glint ships (presets/models/: files the project builds itself,
// with their generators), embedded at build time like the presets, so a
// preset can name one with no upload, no flag and no store on any install or
// replica. A scene names one by its id, "sha256:<hex>" of the file, the id
// POST /v1/models gives for the same bytes. Each file `<name>.obj` has beside
// it `<name>.json`, the ModelInfo its import gives (what the store writes);
// tests/renderer/bundled_models_test.cpp imports every file and checks both.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "api/model_catalog.h"

namespace glint {

struct BundledModel {
  std::string name;         // "soccer-ball" (the file name without its ending)
  std::string file_name;    // "soccer-ball.obj"
  std::string_view bytes;   // the file, embedded
  ModelInfo info;           // from <name>.json: id, format, counts, bounds
};

// Every bundled model, sorted by name.
const std::vector<BundledModel>& bundled_models();
// The bundled model of that id, or null.
const BundledModel* find_bundled_model(std::string_view id);

}  // namespace glint
