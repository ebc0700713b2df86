// Hostile scene bodies of a chosen size, for the parse-cost tests
// (tests/api/parse_cost_test.cpp) and benchmark (bench/parse_bench.cpp): each
// is what one request body can make the parser and validator do the most of
// per byte. Header-only so both can include it.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace glint::adversarial {

// Repeats `item(i)` inside `open` ... `close`, comma-separated, until the body
// would pass `bytes`.
template <class Item>
std::string repeated(std::string open, Item&& item, const std::string& close, std::size_t bytes) {
  std::string body = std::move(open);
  for (std::size_t i = 0;; ++i) {
    std::string next = (i == 0 ? "" : ",") + item(i);
    if (body.size() + next.size() + close.size() > bytes && i > 0) break;
    body += next;
  }
  return body + close;
}

// {"k0":0,"k1":0,...}: distinct unknown keys at the top level (an ordered
// object's insert is a linear search: quadratic in the key count).
inline std::string unknown_keys(std::size_t bytes) {
  return repeated("{", [](std::size_t i) { return "\"k" + std::to_string(i) + "\":0"; }, "}", bytes);
}

// Many named materials, then many objects naming one that is not there
// (each problem message used to list every name).
inline std::string missing_materials(std::size_t bytes) {
  std::string materials = repeated(
      "{\"materials\":{", [](std::size_t i) { return "\"m" + std::to_string(i) + "\":{}"; }, "},",
      bytes * 6 / 10);
  return repeated(std::move(materials) + "\"objects\":[",
                  [](std::size_t) { return std::string(R"({"shape":"cube","material":"nope"})"); },
                  "]}", bytes);
}

// The smallest valid object, as many as fit: every one expands into all its
// fields, its material and back material in the canonical form.
inline std::string many_cubes(std::size_t bytes) {
  return repeated("{\"objects\":[", [](std::size_t) { return std::string(R"({"shape":"cube"})"); },
                  "]}", bytes);
}

// Under detail "auto", squares lit per vertex by spotlights, each large on
// screen and each placed differently (so no two share a result): the most
// lighting work auto does per object.
inline std::string auto_squares(std::size_t bytes) {
  std::string lights = "\"lights\":[";
  for (int i = 0; i < 8; ++i)
    lights += std::string(i ? "," : "") + R"({"position":[0.5,0.5,1,1],"spotDirection":[0,0,-1],)" +
              R"("spotCutoff":)" + std::to_string(5 + i) + "}";
  lights += "],";
  return repeated("{\"detail\":\"auto\",\"shadeModel\":\"smooth\"," + lights + "\"objects\":[",
                  [](std::size_t i) {
                    return R"({"shape":"square","transform":[{"translate":[-0.)" +
                           std::to_string(i % 1000) + R"(,-0.5,)" + std::to_string(i / 1000 % 3) +
                           "]}]}";
                  },
                  "]}", bytes);
}

// One mesh whose every coordinate is the shortest number that canonical text
// writes longest ("0" -> "0.0").
inline std::string wide_mesh(std::size_t bytes) {
  std::string body = repeated("{\"objects\":[{\"shape\":\"mesh\",\"positions\":[",
                              [](std::size_t) { return std::string("0"); }, "", bytes - 8);
  while ((std::count(body.begin() + static_cast<std::ptrdiff_t>(body.find('[', 12)), body.end(), ',') + 1) % 9 != 0)
    body += ",0";
  return body + "]}]}";
}

// [[[[...]]]]: nesting as deep as the bytes allow.
inline std::string deep_arrays(std::size_t bytes) {
  return "{\"objects\":" + std::string(bytes / 2 - 8, '[') + std::string(bytes / 2 - 8, ']') + "}";
}

// {"k":0,"k":0,...}: one key, repeated.
inline std::string duplicate_keys(std::size_t bytes) {
  return repeated("{", [](std::size_t) { return std::string("\"k\":0"); }, "}", bytes);
}

// One unknown key as long as the body.
inline std::string long_key(std::size_t bytes) {
  return "{\"" + std::string(bytes - 8, 'k') + "\":0}";
}

// Many objects each naming a long unknown key: long echoes in every message.
inline std::string long_unknown_fields(std::size_t bytes) {
  const std::string key(200, 'x');
  return repeated("{\"objects\":[",
                  [&](std::size_t i) {
                    return R"({"shape":"cube",")" + key + std::to_string(i) + R"(":0})";
                  },
                  "]}", bytes);
}

// The two scenes issue 11 measured: 40,000 distinct unknown top-level keys
// (480 KB), and 20,000 named materials with 2,000 objects naming a missing
// one (328 KB).
inline std::string issue_40000_keys() {
  std::string body = "{";
  for (int i = 0; i < 40000; ++i) body += (i ? ",\"" : "\"") + std::string("unknown_") + std::to_string(i) + "\":0";
  return body + "}";
}
inline std::string issue_20000_materials() {
  std::string body = "{\"materials\":{";
  for (int i = 0; i < 20000; ++i) body += (i ? ",\"m" : "\"m") + std::to_string(i) + "\":{}";
  body += "},\"objects\":[";
  for (int i = 0; i < 2000; ++i) body += std::string(i ? "," : "") + R"({"shape":"cube","material":"missing"})";
  return body + "]}";
}

struct Body {
  const char* name;
  std::string (*make)(std::size_t bytes);
};

inline const std::vector<Body>& bodies() {
  static const std::vector<Body> all = {
      {"unknown_keys", unknown_keys},     {"missing_materials", missing_materials},
      {"many_cubes", many_cubes},         {"auto_squares", auto_squares},
      {"wide_mesh", wide_mesh},           {"deep_arrays", deep_arrays},
      {"duplicate_keys", duplicate_keys}, {"long_key", long_key},
      {"long_unknown_fields", long_unknown_fields},
  };
  return all;
}

}  // namespace glint::adversarial
