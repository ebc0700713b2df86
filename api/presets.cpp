// The presets embedded from presets/*.json (api/embedded.h). Each file is a
// scene plus "title" and "description", which are not scene keys.
#include "api/presets.h"

#include <algorithm>

#include "api/embedded.h"

namespace glint {
namespace {

constexpr std::string_view kExtension = ".json";

std::optional<std::string_view> file_of(std::string_view name) {
  for (std::string_view file : embedded_preset_names())
    if (file.size() == name.size() + kExtension.size() && file.starts_with(name) &&
        file.ends_with(kExtension))
      return file;
  return std::nullopt;
}

std::string text_member(const nlohmann::json& document, const char* key) {
  const auto found = document.find(key);
  return found != document.end() && found->is_string() ? found->get<std::string>() : "";
}

std::vector<PresetInfo> read_presets() {
  std::vector<PresetInfo> presets;
  for (std::string_view file : embedded_preset_names()) {
    if (!file.ends_with(kExtension)) continue;
    const std::string name(file.substr(0, file.size() - kExtension.size()));
    // A preset that is not valid JSON is listed with empty texts; the tests
    // (tests/api/presets_test.cpp) keep every preset valid.
    const auto document = nlohmann::json::parse(embedded_preset(file), nullptr, false);
    presets.push_back({name, text_member(document, "title"), text_member(document, "description")});
  }
  std::sort(presets.begin(), presets.end(),
            [](const PresetInfo& a, const PresetInfo& b) { return a.name < b.name; });
  return presets;
}

}  // namespace

const std::vector<PresetInfo>& list_presets() {
  static const std::vector<PresetInfo> presets = read_presets();  // embedded: read once
  return presets;
}

const std::string* preset_scene_text(std::string_view name) {
  static const std::vector<std::pair<std::string, std::string>> texts = [] {  // embedded: made once
    std::vector<std::pair<std::string, std::string>> out;
    for (const PresetInfo& preset : list_presets())
      if (std::optional<nlohmann::json> scene = preset_scene(preset.name)) out.emplace_back(preset.name, scene->dump());
    return out;
  }();
  const auto found = std::find_if(texts.begin(), texts.end(), [&](const auto& text) { return text.first == name; });
  return found != texts.end() ? &found->second : nullptr;
}

std::optional<nlohmann::json> preset_scene(std::string_view name) {
  const std::optional<std::string_view> file = file_of(name);
  if (!file) return std::nullopt;
  auto document = nlohmann::json::parse(embedded_preset(*file), nullptr, false);
  if (document.is_discarded() || !document.is_object()) return std::nullopt;
  document.erase("title");
  document.erase("description");
  return document;
}

}  // namespace glint
