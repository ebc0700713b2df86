#include "api/bundled_models.h"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace glint {

std::string_view embedded_model(std::string_view name);  // api/CMakeLists.txt generates these
std::vector<std::string_view> embedded_model_names();

namespace {

constexpr std::string_view kInfoEnding = ".json";

std::vector<BundledModel> read_models() {
  std::vector<BundledModel> models;
  for (std::string_view file : embedded_model_names()) {
    if (!file.ends_with(kInfoEnding)) continue;
    const std::string name(file.substr(0, file.size() - kInfoEnding.size()));
    std::optional<ModelInfo> info = info_from_json(nlohmann::json::parse(embedded_model(file), nullptr, false));
    // A model without a readable description, or without its file, is not
    // bundled (tests/renderer/bundled_models_test.cpp keeps every one whole).
    if (!info) continue;
    const std::string file_name = name + "." + info->format;
    const std::vector<std::string_view> names = embedded_model_names();
    if (std::find(names.begin(), names.end(), file_name) == names.end()) continue;
    models.push_back({name, file_name, embedded_model(file_name), std::move(*info)});
  }
  std::sort(models.begin(), models.end(), [](const BundledModel& a, const BundledModel& b) { return a.name < b.name; });
  return models;
}

}  // namespace

const std::vector<BundledModel>& bundled_models() {
  static const std::vector<BundledModel> models = read_models();  // embedded: read once
  return models;
}

const BundledModel* find_bundled_model(std::string_view id) {
  for (const BundledModel& model : bundled_models())
    if (model.info.id == id) return &model;
  return nullptr;
}

}  // namespace glint
