// docs/SCENE.md's field tables are generated from the parser's own tables
// (parameter_table(), the field specs and the shape specs of api/schema.h),
// so the documentation cannot drift from what the validator accepts. Each
// table sits between two markers,
//   <!-- BEGIN GENERATED: <block> ... -->  and  <!-- END GENERATED: <block> -->,
// and this test fails unless the committed text between them is exactly what
// the tables give today. After changing a field, regenerate in place:
//   GLINT_UPDATE_DOCS=1 build/tests/api_tests --gtest_filter='Docs*'
// then read the diff of docs/SCENE.md.
//
// Also here: every problem code the validator can report is in SCENE.md's
// problem table, and no link in the project's Markdown leaves the repository.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "api/classic_materials.h"
#include "api/schema.h"
#include "tests/api/api_test_helpers.h"

namespace glint {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSource = GLINT_SOURCE_DIR;
const fs::path kSceneDoc = kSource / "docs" / "SCENE.md";
constexpr const char* kRegenerate =
    "GLINT_UPDATE_DOCS=1 build/tests/api_tests --gtest_filter='Docs*'";

// ------------------------------------------------------------ formatting

// 4096, not 4096.0; 0.2, not 0.20000000000000001.
std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  return json(v).dump();
}

std::string value_text(const json& v) {
  if (v.is_number()) return number(v.get<double>());
  if (v.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? "," : "") + value_text(v[i]);
    return out + "]";
  }
  return v.dump();  // strings quoted, booleans as they are
}

std::string code(const std::string& text) { return "`" + text + "`"; }

// A table cell: no raw '|' or newline.
std::string cell(std::string text) {
  for (std::size_t at = 0; (at = text.find('|', at)) != std::string::npos; at += 2)
    text.replace(at, 1, "\\|");
  for (char& c : text)
    if (c == '\n') c = ' ';
  return text;
}

std::string allowed(const json& row) {
  if (row.contains("enum")) {
    std::string out;
    for (const json& v : row["enum"]) out += (out.empty() ? "" : ", ") + code(value_text(v));
    return out;
  }
  const bool has_min = row.contains("min"), has_max = row.contains("max");
  std::string out;
  if (has_min && has_max) {
    out = std::string(row.value("exclusiveMin", false) ? "(" : "[") + number(row["min"]) + ", " +
          number(row["max"]) + (row.value("exclusiveMax", false) ? ")" : "]");
  } else if (has_min) {
    out = std::string(row.value("exclusiveMin", false) ? "> " : "≥ ") + number(row["min"]);
  } else if (has_max) {
    out = std::string(row.value("exclusiveMax", false) ? "< " : "≤ ") + number(row["max"]);
  }
  if (row.contains("alsoAllowed"))
    for (const json& v : row["alsoAllowed"]) out += " or exactly " + value_text(v);
  if (!out.empty()) return out;
  const std::string type = row.value("type", "");
  if (type == "boolean") return "`true`, `false`";
  if (type == "color") return "any finite";
  if (type == "string") return "a stored model's id";  // the one free string: a model's id
  return "any finite";
}

std::string default_text(const json& row) {
  if (!row.contains("default")) return "—";
  std::string out = code(value_text(row["default"]));
  if (row.contains("defaultOthers"))
    out = "light 0: " + out + "; lights 1–7: " + code(value_text(row["defaultOthers"]));
  return out;
}

std::string last_segment(const std::string& pointer) {
  return pointer.substr(pointer.rfind('/') + 1);
}

const char* nested_type(ValueType type) {
  switch (type) {
    case ValueType::object: return "object";
    case ValueType::array: return "array";
    case ValueType::map: return "object (name → material)";
    default: return "value";
  }
}

// The nested (hand-parsed) members of an object: described, their fields in
// their own tables.
template <class T>
void nested_rows(std::ostringstream& out, std::span<const Field<T>> fields) {
  for (const Field<T>& field : fields) {
    const FieldSpec& spec = field.spec;
    if (!spec.custom || spec.type == ValueType::color || spec.name == "shape") continue;
    out << "| " << code(std::string(spec.name)) << " | " << nested_type(spec.type)
        << " | see below | | | " << cell(std::string(spec.description)) << " |\n";
  }
}

// The leaf rows of parameter_table() directly under `prefix` (no shape's).
std::string field_table(const json& table, const std::string& prefix,
                        void (*nested)(std::ostringstream&) = nullptr) {
  std::ostringstream out;
  out << "| field | type | default | allowed | GL | meaning |\n|---|---|---|---|---|---|\n";
  for (const json& row : table) {
    const std::string pointer = row["pointer"];
    if (row.contains("shapeType") || pointer.rfind(prefix, 0) != 0 ||
        pointer.find('/', prefix.size()) != std::string::npos)
      continue;
    out << "| " << code(last_segment(pointer)) << " | " << row.value("type", "") << " | "
        << cell(default_text(row)) << " | " << cell(allowed(row)) << " | "
        << (row.contains("glName") ? code(row["glName"]) : "") << " | "
        << cell(row.value("description", "")) << " |\n";
  }
  if (nested) nested(out);
  return out.str();
}

std::string shapes_table(const json& table) {
  std::ostringstream out;
  out << "| shape | like | parameter | type | default | allowed | meaning |\n"
         "|---|---|---|---|---|---|---|\n";
  for (const ShapeSpec& spec : shape_specs()) {
    const std::string name(enum_names<ShapeKind>()[static_cast<std::size_t>(spec.kind)]);
    bool first = true;
    for (const json& row : table) {
      if (row.value("shapeType", "") != name) continue;
      out << "| " << (first ? code(name) : "") << " | " << (first ? std::string(spec.like) : "")
          << " | " << code(last_segment(row["pointer"])) << " | " << row.value("type", "") << " | "
          << cell(default_text(row)) << " | " << cell(allowed(row)) << " | "
          << cell(row.value("description", "")) << " |\n";
      first = false;
    }
    if (first) out << "| " << code(name) << " | " << spec.like << " | — | | | | no parameters |\n";
  }
  return out.str();
}

std::string steps_table() {
  std::ostringstream out;
  out << "| step | numbers | GL | meaning |\n|---|---|---|---|\n";
  for (const TransformStepSpec& spec : transform_step_specs()) {
    std::string count = std::to_string(spec.length);
    if (spec.kind == TransformStep::Kind::scale) count = "3, or 1 number for all three";
    out << "| " << code("{\"" + std::string(spec.name) + "\": …}") << " | " << count << " | "
        << code(std::string(spec.gl_name)) << " | " << cell(std::string(spec.description))
        << " |\n";
  }
  return out.str();
}

std::string rgb_text(const Color& c) {
  return number(c.r) + ", " + number(c.g) + ", " + number(c.b);
}

// api/classic_materials.cpp's table: alpha 1 and emission black throughout.
std::string classic_materials_table() {
  std::ostringstream out;
  out << "| name | ambient | diffuse | specular | shininess | source |\n"
         "|---|---|---|---|---|---|\n";
  for (const ClassicMaterial& entry : classic_materials()) {
    const Material& m = entry.material;
    out << "| " << code(std::string(entry.name)) << " | " << rgb_text(m.ambient) << " | "
        << rgb_text(m.diffuse) << " | " << rgb_text(m.specular) << " | " << number(m.shininess)
        << " | " << entry.source << " |\n";
  }
  return out.str();
}

// Every generated block of SCENE.md, by name, as the tables give it now.
std::map<std::string, std::string> generated_blocks() {
  const json table = parameter_table();
  return {
      {"scene", field_table(table, "/",
                            [](std::ostringstream& out) { nested_rows(out, scene_fields()); })},
      {"camera", field_table(table, "/camera/")},
      {"lightModel", field_table(table, "/lightModel/")},
      {"light", field_table(table, "/lights/*/")},
      {"material", field_table(table, "/materials/*/")},
      {"object", field_table(table, "/objects/*/",
                             [](std::ostringstream& out) { nested_rows(out, object_fields()); })},
      {"shapes", shapes_table(table)},
      {"transform", steps_table()},
      {"classicMaterials", classic_materials_table()},
  };
}

std::string begin_marker(const std::string& block) {
  return "<!-- BEGIN GENERATED: " + block + " (tests/api/docs_test.cpp; regenerate: " +
         kRegenerate + ") -->\n";
}
std::string end_marker(const std::string& block) {
  return "<!-- END GENERATED: " + block + " -->";
}

struct Span {
  std::size_t begin = std::string::npos, end = std::string::npos;  // the text between
};

Span block_span(const std::string& doc, const std::string& block) {
  const std::string begin = begin_marker(block);
  Span span;
  const std::size_t at = doc.find(begin);
  if (at == std::string::npos) return span;
  const std::size_t end = doc.find(end_marker(block), at);
  if (end == std::string::npos) return span;
  return {at + begin.size(), end};
}

TEST(DocsScene, FieldTablesAreTheParsersOwn) {
  std::string doc = test::read_text(kSceneDoc);
  ASSERT_FALSE(doc.empty()) << kSceneDoc;
  const bool update = std::getenv("GLINT_UPDATE_DOCS") != nullptr;
  for (const auto& [block, text] : generated_blocks()) {
    const Span span = block_span(doc, block);
    ASSERT_NE(span.begin, std::string::npos)
        << "docs/SCENE.md lacks the markers of block \"" << block << "\":\n"
        << begin_marker(block) << end_marker(block);
    const std::string committed = doc.substr(span.begin, span.end - span.begin);
    if (update) {
      doc.replace(span.begin, span.end - span.begin, text);
      continue;
    }
    EXPECT_EQ(committed, text) << "docs/SCENE.md block \"" << block
                               << "\" is not what the parser's tables give; run\n  "
                               << kRegenerate << "\nand read the diff";
  }
  if (update) {
    std::ofstream(kSceneDoc, std::ios::binary) << doc;
    std::printf("[ updated  ] %s\n", kSceneDoc.c_str());
  }
}

// Every leaf the schema knows is in a generated table: the blocks above
// cover every pointer prefix parameter_table() has (a new nested object
// would need a block of its own).
TEST(DocsScene, EveryParameterHasATable) {
  const std::set<std::string> covered = {"/",           "/camera/",  "/lightModel/",
                                         "/lights/*/",  "/materials/*/",
                                         "/objects/*/material/", "/objects/*/backMaterial/",
                                         "/objects/*/", "/objects/*/transform/*/"};
  for (const json& row : parameter_table()) {
    const std::string pointer = row["pointer"];
    const std::string prefix = pointer.substr(0, pointer.rfind('/') + 1);
    EXPECT_TRUE(covered.count(prefix)) << pointer << " has no table in docs/SCENE.md";
  }
}

// The codes the validator reports (api/*.cpp, by the calls that report
// them) each have a row in SCENE.md's problem table: "| `code` |".
TEST(DocsScene, EveryProblemCodeIsDocumented) {
  static const std::regex kReport(R"re((?:report\([^;]*?,\s*|bad\(|\{"",\s*)"([a-z]+(?:_[a-z]+)+)")re");
  std::set<std::string> codes;
  for (const auto& entry : fs::directory_iterator(kSource / "api")) {
    if (entry.path().extension() != ".cpp") continue;
    const std::string text = test::read_text(entry.path());
    for (std::sregex_iterator it(text.begin(), text.end(), kReport), end; it != end; ++it)
      codes.insert((*it)[1]);
  }
  EXPECT_GE(codes.size(), 15u) << "the pattern no longer finds the validator's codes";
  const std::string doc = test::read_text(kSceneDoc);
  for (const std::string& c : codes)
    EXPECT_NE(doc.find("| `" + c + "` |"), std::string::npos)
        << "problem code " << c << " is not in docs/SCENE.md's problem table";
}

// No Markdown file of the project links outside it (a clone must hold every
// document it names), and every relative link names a file that exists.
TEST(DocsLinks, EveryRelativeLinkResolvesInsideTheRepository) {
  std::vector<fs::path> files = {kSource / "README.md", kSource / "tests" / "golden" / "README.md"};
  for (const auto& entry : fs::directory_iterator(kSource / "docs"))
    if (entry.path().extension() == ".md") files.push_back(entry.path());
  static const std::regex kLink(R"re(\]\(([^)\s]+)\))re");
  const fs::path root = fs::weakly_canonical(kSource);
  int links = 0;
  for (const fs::path& file : files) {
    if (!fs::exists(file)) continue;
    const std::string text = test::read_text(file);
    for (std::sregex_iterator it(text.begin(), text.end(), kLink), end; it != end; ++it) {
      std::string target = (*it)[1];
      if (target.rfind("http://", 0) == 0 || target.rfind("https://", 0) == 0 ||
          target.rfind("mailto:", 0) == 0 || target[0] == '#')
        continue;
      target = target.substr(0, target.find('#'));
      const fs::path resolved = fs::weakly_canonical(file.parent_path() / target);
      ++links;
      const std::string rel = fs::relative(resolved, root).string();
      EXPECT_TRUE(rel.rfind("..", 0) != 0) << file << " links outside the repository: " << target;
      EXPECT_TRUE(fs::exists(resolved)) << file << " links to a missing file: " << target;
    }
  }
  EXPECT_GT(links, 10);
}

}  // namespace
}  // namespace glint
