// JSON -> Scene: parsing and validation of the contract (docs/SCENE.md).
//
// The user's mistakes are values, not exceptions: parse_scene returns either
// a fully-defaulted Scene or every problem found, each naming its field by
// JSON Pointer (RFC 6901).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/limits.h"
#include "api/scene.h"

namespace glint {

struct Problem {
  std::string pointer;  // "/lights/2/spotCutoff"; "" for the whole document
  std::string code;     // stable snake_case: out_of_range, unknown_field, wrong_type, ...
  std::string message;  // "expected 0..90 or 180, got 120"
};

struct ParseResult {
  std::optional<Scene> scene;     // set exactly when problems is empty
  std::vector<Problem> problems;  // every problem, in document order
  bool ok() const { return problems.empty(); }
};

// Validates and defaults a parsed JSON document. Problems come in the
// document's key order: an ordered_json keeps the order the text had, a json
// sorts keys (nlohmann's std::map).
ParseResult parse_scene(const nlohmann::json& document, const Limits& limits = {});
ParseResult parse_scene(const nlohmann::ordered_json& document, const Limits& limits = {});

// Text -> an ordered_json, in time and memory linear in the text (a SAX
// handler appends members; nlohmann's own ordered parse is quadratic in an
// object's key count). Malformed JSON, numbers beyond double (1e400)
// included, is one problem with code "malformed_json" whose message gives
// the byte offset, line and column. A well-formed document is refused, with
// every such problem found (up to the problem cap), for a key given twice in
// one object ("duplicate_key", at the second one's pointer), a key longer
// than kMaxKeyBytes ("key_too_long", at its object's pointer) or nesting
// deeper than kMaxJsonDepth ("too_deep", at the first value past it; parsing
// stops there). Never throws for any input.
struct JsonParseResult {
  std::optional<nlohmann::ordered_json> document;  // set exactly when problems is empty
  std::vector<Problem> problems;
};
JsonParseResult parse_json_text(std::string_view text);

// parse_json_text, then parse_scene. Never throws for any input.
ParseResult parse_scene_text(std::string_view text, const Limits& limits = {});

// The scene an empty document gives under `limits`: Scene{} but for
// pngCompression, which is the server's default level.
Scene default_scene(const Limits& limits);

// "/lights/2/spotCutoff: out_of_range: expected 0..90 or 180, got 120"
std::string to_string(const Problem& problem);

}  // namespace glint
