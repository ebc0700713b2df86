// libFuzzer target: the scene parser and validator on arbitrary bytes, as
// POST /v1/render's body reaches them (api/, no GL).
//
// Invariants, each a crash (a finding) when broken:
// - parse_scene_text never throws and never crashes (ASan, UBSan);
// - a result has a scene exactly when it has no problems, at most the problem
//   cap (100 and one too_many_problems), each with a code and a message;
// - an ok() scene's canonical text parses again, ok(), to the same canonical
//   text (so its ETag and cache key are well defined).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "api/canonical.h"
#include "api/parse.h"

namespace {

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "scene_fuzz: %s\n%s\n", what, detail.substr(0, 2000).c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const glint::ParseResult parsed = glint::parse_scene_text(text);
  if (parsed.ok() != parsed.scene.has_value()) finding("ok() and scene disagree", std::string(text));
  if (parsed.problems.size() > 101) finding("problems past the cap", std::to_string(parsed.problems.size()));
  for (const glint::Problem& problem : parsed.problems)
    if (problem.code.empty() || problem.message.empty()) finding("problem without code or message", problem.pointer);
  if (!parsed.ok()) return 0;

  const std::string canonical = glint::canonical_text(*parsed.scene);
  const glint::ParseResult again = glint::parse_scene_text(canonical);
  if (!again.ok()) finding("canonical text does not parse", glint::to_string(again.problems.front()) + "\n" + canonical);
  const std::string canonical_again = glint::canonical_text(*again.scene);
  if (canonical_again != canonical) finding("canonical text not a fixed point", canonical + "\n" + canonical_again);
  return 0;
}
