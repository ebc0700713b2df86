// Internal to api/: the validator's building blocks, shared by parse*.cpp,
// canonical.cpp and schema.cpp. Readers are templates over the JSON type
// (nlohmann::json, or ordered_json so that problems come in document order)
// and are instantiated for both in parse_values.cpp.
#pragma once

#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "api/limits.h"
#include "api/parse.h"
#include "api/schema.h"

namespace glint::parsing {

// More than this many problems in one document end with one too_many_problems.
inline constexpr std::size_t kMaxProblems = 100;

// Collects problems: the first kMaxProblems, then one too_many_problems;
// every later one is only counted. Callers whose message costs more than a
// bounded echo (a list of the user's names, suggestions) test full() first
// and report without a message, so that a body of a million mistakes costs
// a million counts and a hundred messages.
class Context {
 public:
  Context(const Limits& limits, std::vector<Problem>& problems)
      : limits_(limits), problems_(problems) {}
  void report(const std::string& pointer, std::string_view code, std::string message);
  bool full() const { return problems_.size() >= kMaxProblems; }
  std::size_t count() const { return reported_; }  // every report, listed or not
  const Limits& limits() const { return limits_; }

 private:
  const Limits& limits_;
  std::vector<Problem>& problems_;
  std::size_t reported_ = 0;
};

// RFC 6901: "~" is written "~0" and "/" "~1"; invalid UTF-8 is replaced.
std::string child(const std::string& pointer, std::string_view key);
std::string child(const std::string& pointer, std::size_t index);

// Replaces each invalid UTF-8 sequence with U+FFFD, so messages can be echoed.
std::string sanitize_utf8(std::string_view text);
// "\"text\"", escaped and sanitized; text over kMaxQuotedBytes is cut on a
// UTF-8 boundary: "\"abc…\" (4096 bytes)".
inline constexpr std::size_t kMaxQuotedBytes = 200;
std::string json_quoted(std::string_view text);
std::string number_text(double x);               // 90, 0.25, 1e+300
std::string type_text(ValueType type);           // "color ([r,g,b], [r,g,b,a] or a gray number)"
std::string range_text(const FieldSpec& spec, const Limits& limits);  // "in [0, 90] or 180"

// "string \"abc\"", "number 1.5", "array [1,2,...]": what the user wrote, bounded in length.
template <class J>
std::string describe(const J& value);

template <class J>
bool expect_object(Context& ctx, const std::string& pointer, const J& value);
template <class J>
bool expect_array(Context& ctx, const std::string& pointer, const J& value);

template <class J>
void report_wrong_type(Context& ctx, const std::string& pointer, std::string_view expected,
                       const J& value);

// Each reader validates value against spec and stores it in out only if valid.
template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                bool& out);
template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                int& out);
template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                double& out);
template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                glm::dvec3& out);
template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                glm::dvec4& out);  // a color or exactly 4 numbers, as spec.type says
template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                std::array<int, 2>& out);
template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                std::vector<double>& out);
template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                std::vector<std::uint32_t>& out);
template <class J>
bool read_enum(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
               int& index);
template <class J, class E>
requires std::is_enum_v<E>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                E& out) {
  int index = 0;
  if (!read_enum(ctx, pointer, spec, value, index)) return false;
  out = static_cast<E>(index);
  return true;
}

// A fixed-length array of finite numbers (transform steps); "got" names the length.
template <class J>
bool read_numbers(Context& ctx, const std::string& pointer, const J& value, std::size_t length,
                  double* out);

void report_unknown_field(Context& ctx, const std::string& pointer, std::string_view key,
                          const std::vector<std::string_view>& allowed);
// "\"a\", \"b\"": each name quoted (json_quoted), comma-separated.
std::string join_quoted(std::span<const std::string_view> names);
// " (did you mean \"width\"?)" when text is a near miss (a small
// case-insensitive edit distance) of one of names, the nearest, else "": for
// field names, enum values and material names alike.
std::string did_you_mean(std::string_view text, std::span<const std::string_view> names);

template <class T>
const Field<T>* find_field(std::span<const Field<T>> fields, std::string_view key) {
  for (const Field<T>& field : fields)
    if (field.spec.name == key) return &field;
  return nullptr;
}

template <class T>
std::vector<std::string_view> field_names(std::span<const Field<T>> fields) {
  std::vector<std::string_view> names;
  for (const Field<T>& field : fields) names.push_back(field.spec.name);
  return names;
}

template <class T, class J>
void read_member(Context& ctx, const std::string& pointer, const Field<T>& field, const J& value,
                 T& out) {
  std::visit(
      [&](auto member) {
        if constexpr (!std::is_same_v<decltype(member), std::monostate>)
          read_value(ctx, pointer, field.spec, value, out.*member);
      },
      field.member);
}

// Reads every key of a JSON object (already known to be one) in document
// order: unknown keys are reported, custom fields go to custom(field, value,
// pointer), the rest into out. Returns the keys present.
template <class T, class J, class Custom>
std::vector<std::string_view> read_fields(Context& ctx, const std::string& pointer, const J& object,
                                          std::span<const Field<T>> fields, T& out,
                                          Custom&& custom) {
  std::vector<std::string_view> present;
  for (const auto& item : object.items()) {
    const std::string item_pointer = child(pointer, item.key());
    const Field<T>* field = find_field(fields, item.key());
    if (field == nullptr) {
      report_unknown_field(ctx, item_pointer, item.key(), field_names(fields));
      continue;
    }
    present.push_back(field->spec.name);
    if (field->spec.custom)
      custom(*field, item.value(), item_pointer);
    else
      read_member(ctx, item_pointer, *field, item.value(), out);
  }
  return present;
}

// read_fields for lights and materials, whose one custom field is the color
// shorthand: it is read into color rather than applied, so that the caller can
// let explicit colours win whatever the key order.
template <class T, class J>
std::vector<std::string_view> read_fields_and_color(Context& ctx, const std::string& pointer,
                                                    const J& object,
                                                    std::span<const Field<T>> fields, T& out,
                                                    std::optional<glm::dvec4>& color) {
  return read_fields(ctx, pointer, object, fields, out,
                     [&](const Field<T>& field, const J& item, const std::string& item_pointer) {
                       glm::dvec4 c;
                       if (read_value(ctx, item_pointer, field.spec, item, c)) color = c;
                     });
}

inline bool contains(const std::vector<std::string_view>& names, std::string_view name) {
  for (std::string_view n : names)
    if (n == name) return true;
  return false;
}

// parse_object.cpp: objects, their shapes, transforms and materials.
struct ObjectDefaults {
  ShadeModel shade_model = ShadeModel::smooth;                 // the scene's
  const std::map<std::string, Material>* materials = nullptr;  // /materials by name
};
template <class J>
std::map<std::string, Material> read_materials(Context& ctx, const std::string& pointer,
                                               const J& value);
template <class J>
std::vector<Object> read_objects(Context& ctx, const std::string& pointer, const J& value,
                                 const ObjectDefaults& defaults);

// Writing (canonical.cpp): the model's values as JSON, as canonical_json and the schema's
// defaults write them. -0 is written 0 so equal scenes give equal text.
nlohmann::json value_json(bool value);
nlohmann::json value_json(int value);
nlohmann::json value_json(double value);
nlohmann::json value_json(const glm::dvec3& value);
nlohmann::json value_json(const glm::dvec4& value);
nlohmann::json value_json(const std::array<int, 2>& value);
nlohmann::json value_json(const std::vector<double>& value);
nlohmann::json value_json(const std::vector<std::uint32_t>& value);
template <class E>
requires std::is_enum_v<E> nlohmann::json value_json(E value) {
  return std::string(enum_names<E>()[static_cast<std::size_t>(value)]);
}

template <class T>
nlohmann::json member_json(const Field<T>& field, const T& object) {
  return std::visit(
      [&](auto member) -> nlohmann::json {
        if constexpr (std::is_same_v<decltype(member), std::monostate>)
          return nullptr;
        else
          return value_json(object.*member);
      },
      field.member);
}

// Whether the canonical form leaves the field out: its spec says so
// (FieldSpec::canonical_omits_default) and the object holds T{}'s value.
template <class T>
bool omitted_from_canonical(const Field<T>& field, const T& object) {
  if (!field.spec.canonical_omits_default) return false;
  static const T defaults{};
  return std::visit(
      [&](auto member) {
        if constexpr (std::is_same_v<decltype(member), std::monostate>)
          return false;
        else
          return object.*member == defaults.*member;
      },
      field.member);
}

// Every non-custom field of object, by name (less those the canonical form omits).
template <class T>
nlohmann::json fields_json(std::span<const Field<T>> fields, const T& object) {
  nlohmann::json out = nlohmann::json::object();
  for (const Field<T>& field : fields)
    if (!field.spec.custom && !omitted_from_canonical(field, object))
      out[std::string(field.spec.name)] = member_json(field, object);
  return out;
}

}  // namespace glint::parsing
