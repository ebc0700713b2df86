// The embedded presets: listed sorted by name, each a valid scene plus a
// title and description that preset_scene() strips.
#include "api/presets.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "api/embedded.h"
#include "api/parse.h"

namespace glint {
namespace {

TEST(Presets, ListedSortedWithoutExtension) {
  const std::vector<PresetInfo> presets = list_presets();
  ASSERT_FALSE(presets.empty());  // presets/*.json are embedded at build time
  EXPECT_EQ(presets.size(), embedded_preset_names().size());
  EXPECT_TRUE(std::is_sorted(presets.begin(), presets.end(),
                             [](const auto& a, const auto& b) { return a.name < b.name; }));
  for (const PresetInfo& preset : presets) {
    EXPECT_FALSE(preset.name.ends_with(".json")) << preset.name;
    EXPECT_FALSE(preset.title.empty()) << preset.name;
    EXPECT_FALSE(preset.description.empty()) << preset.name;
  }
}

TEST(Presets, EachIsAValidSceneWithoutTitleAndDescription) {
  for (const PresetInfo& preset : list_presets()) {
    const std::optional<nlohmann::json> scene = preset_scene(preset.name);
    ASSERT_TRUE(scene.has_value()) << preset.name;
    EXPECT_FALSE(scene->contains("title")) << preset.name;
    EXPECT_FALSE(scene->contains("description")) << preset.name;
    const ParseResult result = parse_scene(*scene);
    EXPECT_TRUE(result.ok()) << preset.name << ": "
                             << (result.ok() ? "" : to_string(result.problems[0]));
    // The file itself keeps them, so they were really there to strip.
    const auto file = nlohmann::json::parse(embedded_preset(preset.name + ".json"));
    EXPECT_EQ(file.at("title"), preset.title);
  }
}

TEST(Presets, UnknownNamesAreNullopt) {
  EXPECT_FALSE(preset_scene("no-such-preset").has_value());
  EXPECT_FALSE(preset_scene("").has_value());
  ASSERT_FALSE(list_presets().empty());
  EXPECT_FALSE(preset_scene(list_presets()[0].name + ".json").has_value());
}

}  // namespace
}  // namespace glint
