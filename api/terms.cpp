#include "api/terms.h"

#include <algorithm>
#include <charconv>

#include "api/parse_internal.h"
#include "api/terms_parse.h"

namespace glint {

namespace {
constexpr std::string_view kLightPrefix = "light:";
constexpr int kNamedTerms = static_cast<int>(std::size(kTermNames));

// Zero colour, the alpha kept (a colour's alpha is never lit: only the
// material's diffuse alpha reaches the fragment).
void zero_rgb(Color& c) { c = Color(0, 0, 0, c.a); }
}  // namespace

std::optional<int> light_term_index(std::string_view name) {
  if (!name.starts_with(kLightPrefix)) return std::nullopt;
  const std::string_view digits = name.substr(kLightPrefix.size());
  if (digits.empty() || digits.size() > 3 || (digits.size() > 1 && digits[0] == '0') ||
      digits.find_first_not_of("0123456789") != std::string_view::npos)
    return std::nullopt;
  int n = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (error != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  return n;
}

std::optional<int> term_rank(std::string_view name) {
  for (int i = 0; i < kNamedTerms; ++i)
    if (kTermNames[i] == name) return i;
  if (const auto n = light_term_index(name)) return kNamedTerms + *n;
  return std::nullopt;
}

TermSelection term_selection(const std::vector<std::string>& terms) {
  TermSelection s;
  if (terms.empty()) return s;
  s = {false, false, false, false, false, 0};
  for (const std::string& term : terms) {
    if (term == "emission") s.emission = true;
    if (term == "globalAmbient") s.global_ambient = true;
    if (term == "ambient") s.ambient = true;
    if (term == "diffuse") s.diffuse = true;
    if (term == "specular") s.specular = true;
    if (const auto n = light_term_index(term); n && *n < 32) s.lights |= 1u << *n;
  }
  return s;
}

Scene select_terms(const Scene& scene) {
  if (scene.terms.empty()) return scene;
  const TermSelection s = term_selection(scene.terms);
  Scene out = scene;
  out.terms.clear();
  if (!s.global_ambient) zero_rgb(out.light_model.ambient);
  for (std::size_t i = 0; i < out.lights.size(); ++i) {
    Light& light = out.lights[i];
    if (!s.light_ambient(i)) zero_rgb(light.ambient);
    if (!s.light_diffuse(i)) zero_rgb(light.diffuse);
    if (!s.light_specular(i)) zero_rgb(light.specular);
  }
  if (!s.emission)
    for (Object& object : out.objects) {
      zero_rgb(object.material.emission);
      zero_rgb(object.back_material.emission);
    }
  return out;
}

namespace parsing {

template <class J>
std::vector<std::string> read_terms(Context& ctx, const std::string& pointer, const J& value,
                                    std::size_t light_count) {
  std::vector<std::string> terms;
  if (!expect_array(ctx, pointer, value)) return terms;
  if (value.empty()) {
    ctx.report(pointer, "wrong_length",
               "expected at least one term (leave \"terms\" out to draw every term), got []");
    return terms;
  }
  bool ok = true;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string at = child(pointer, i);
    if (ctx.full()) {
      ok = false;
      break;
    }
    if (!value[i].is_string()) {
      report_wrong_type(ctx, at, "string (a term)", value[i]);
      ok = false;
      continue;
    }
    const std::string name = value[i].template get<std::string>();
    const std::optional<int> rank = term_rank(name);
    if (!rank) {
      ctx.report(at, "invalid_value",
                 "expected one of \"emission\", \"globalAmbient\", \"ambient\", \"diffuse\", "
                 "\"specular\" or \"light:N\" (N a light's index), got " + json_quoted(name));
      ok = false;
      continue;
    }
    if (const auto n = light_term_index(name); n && static_cast<std::size_t>(*n) >= light_count) {
      ctx.report(at, "out_of_range",
                 "expected a light index below the number of lights (" +
                     std::to_string(light_count) + "), got " + json_quoted(name));
      ok = false;
      continue;
    }
    if (std::find(terms.begin(), terms.end(), name) != terms.end()) {
      ctx.report(at, "duplicate_term", "expected each term once, got " + json_quoted(name) + " again");
      ok = false;
      continue;
    }
    terms.push_back(name);
  }
  if (!ok) return {};
  // One order for the same set, so that equal selections give equal canonical text (ETag).
  std::sort(terms.begin(), terms.end(),
            [](const std::string& a, const std::string& b) { return *term_rank(a) < *term_rank(b); });
  return terms;
}

template std::vector<std::string> read_terms(Context&, const std::string&, const nlohmann::json&,
                                             std::size_t);
template std::vector<std::string> read_terms(Context&, const std::string&,
                                             const nlohmann::ordered_json&, std::size_t);

}  // namespace parsing
}  // namespace glint
