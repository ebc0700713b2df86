// Random mutations of valid scene documents, for the tests that hold the
// validator and the renderers to "nothing crashes, every problem names its
// field" on input nobody wrote by hand (tests/api/parse_fuzz_test.cpp,
// tests/renderer/render_fuzz_test.cpp). Seeded: a failing seed replays.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/presets.h"
#include "tests/api/api_test_helpers.h"

namespace glint::test {

// The valid documents mutations start from: the hand-written examples and
// every preset.
inline std::vector<nlohmann::json> mutation_bases() {
  std::vector<nlohmann::json> bases;
  for (const std::string& text : example_scenes()) bases.push_back(nlohmann::json::parse(text));
  for (const PresetInfo& preset : list_presets()) bases.push_back(*preset_scene(preset.name));
  return bases;
}

class Mutator {
 public:
  explicit Mutator(std::uint32_t seed) : rng_(seed) {}

  // `document` with `count` mutations: a value replaced (by one of another
  // type, an extreme number, a hostile string), a member or element removed,
  // an unknown member added, or an array's element repeated.
  nlohmann::json mutate(nlohmann::json document, int count) {
    for (int i = 0; i < count; ++i) mutate_once(document);
    return document;
  }

  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

 private:
  using json = nlohmann::json;

  static void collect(const json& value, const json::json_pointer& at, std::vector<json::json_pointer>& out) {
    out.push_back(at);
    if (value.is_object())
      for (const auto& item : value.items()) collect(item.value(), at / item.key(), out);
    else if (value.is_array())
      for (std::size_t i = 0; i < value.size(); ++i) collect(value[i], at / i, out);
  }

  json random_value() {
    static const std::vector<json> kValues = {
        nullptr, true, false, 0, -1, 1, 0.5, -0.0, 7, 8, 9, 128, 129, 180, 181, 239, 240, 1024, 1025,
        4096, 4097, 2147483647, 2147483648.0, -2147483649.0, 4294967296.0, 1e15, 1e300, -1e300, 1e-300,
        5e-324, "", "auto", "fixed", "flat", "reference", "a/b~c", "\u00e9\u4e2d\U0001F600",
        std::string(5000, 'x'), json::array(), json::object(), json::array({1, 2}),
        json::array({1, 2, 3}), json::array({0.2, 0.3, 0.4, 1}), json::array({1, 2, 3, 0}),
        json::array({0, 0, 0, 0}), json::array({1e300, 1e300, 1e300, 1}),
        json::array({"1", "2", "3"}), json::object({{"x", 1}})};
    if (integer(0, 9) == 0) {  // deep nesting
      json deep = 1;
      for (int d = integer(1, 64); d > 0; --d) deep = json::array({deep});
      return deep;
    }
    return kValues[static_cast<std::size_t>(integer(0, static_cast<int>(kValues.size()) - 1))];
  }

  void mutate_once(json& document) {
    std::vector<json::json_pointer> nodes;
    collect(document, json::json_pointer(), nodes);
    const json::json_pointer at = nodes[static_cast<std::size_t>(integer(0, static_cast<int>(nodes.size()) - 1))];
    json& node = document[at];
    switch (integer(0, 4)) {
      case 0:
      case 1:
        node = random_value();
        break;
      case 2:  // remove a member or an element
        if (node.is_object() && !node.empty()) {
          auto it = node.begin();
          std::advance(it, integer(0, static_cast<int>(node.size()) - 1));
          node.erase(it);
        } else if (node.is_array() && !node.empty()) {
          node.erase(static_cast<std::size_t>(integer(0, static_cast<int>(node.size()) - 1)));
        }
        break;
      case 3:  // an unknown member, or a known one where it does not belong
        if (node.is_object()) node[integer(0, 1) ? "surprise" : "shininess"] = random_value();
        break;
      default:  // repeat an element (too many lights, objects, numbers)
        if (node.is_array() && !node.empty())
          for (int k = integer(1, 9); k > 0; --k) node.push_back(node[0]);
        break;
    }
  }

  std::mt19937 rng_;
};

// The seed's base at 48 x 48 (small, for renders; a mutation may change it)
// with one to three mutations: what the render and HTTP fuzz tests draw.
inline nlohmann::json small_mutated_scene(const std::vector<nlohmann::json>& bases, std::uint32_t seed,
                                          Mutator& mutator) {
  nlohmann::json base = bases[seed % bases.size()];
  base["width"] = base["height"] = 48;
  return mutator.mutate(std::move(base), mutator.integer(1, 3));
}

}  // namespace glint::test
