// The validator's leaf readers: one JSON value against one FieldSpec, with
// messages of the form "expected X, got Y" that echo the input safely.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "api/parse_internal.h"

namespace glint::parsing {
namespace {

constexpr std::size_t kMaxEchoChars = 60;   // of a value quoted back in a message

template <class J>
std::string dump_safely(const J& value) {  // raw invalid UTF-8 would throw type_error 316
  return value.dump(-1, ' ', false, J::error_handler_t::replace);
}

// The longest prefix of at most `bytes` (< text.size()) bytes that ends on a UTF-8 boundary.
std::string_view utf8_prefix(std::string_view text, std::size_t bytes) {
  while (bytes > 0 && (static_cast<unsigned char>(text[bytes]) & 0xC0) == 0x80) --bytes;
  return text.substr(0, bytes);
}

std::string truncated(std::string text) {
  if (text.size() <= kMaxEchoChars) return text;
  return std::string(utf8_prefix(text, kMaxEchoChars)) + "...";
}

// A bounded rendering of a value, without dump()'s unbounded recursion into
// deeply nested input.
template <class J>
void preview(const J& value, std::string& out) {
  if (out.size() > kMaxEchoChars) return;
  if (!value.is_structured()) {
    out += dump_safely(value);
    return;
  }
  out += value.is_array() ? '[' : '{';
  bool first = true;
  for (const auto& item : value.items()) {
    if (out.size() > kMaxEchoChars) return;
    if (!first) out += ',';
    first = false;
    if (value.is_object()) out += dump_safely(J(item.key())) + ":";
    preview(item.value(), out);
  }
  out += value.is_array() ? ']' : '}';
}

template <class J>
std::string echo(const J& value) {
  std::string text;
  preview(value, text);
  return truncated(std::move(text));
}

// Length of the valid UTF-8 sequence starting at text[i], or 0.
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = lead >= 0xF0 && lead <= 0xF4 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC2 ? 2 : 0;
  if (length == 0 || lead > 0xF4 || i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  if (lead == 0xE0 && byte(i + 1) < 0xA0) return 0;   // overlong
  if (lead == 0xED && byte(i + 1) >= 0xA0) return 0;  // surrogate
  if (lead == 0xF0 && byte(i + 1) < 0x90) return 0;   // overlong
  if (lead == 0xF4 && byte(i + 1) >= 0x90) return 0;  // beyond U+10FFFF
  return length;
}

bool in_range(const FieldSpec& spec, const Limits& limits, double x) {
  const double max = field_max(spec, limits);
  const bool above_min = spec.min_exclusive ? x > spec.min : x >= spec.min;
  const bool below_max = spec.max_exclusive ? x < max : x <= max;
  return (above_min && below_max) || (spec.or_180 && x == 180);
}

// Optimal string alignment distance, case-insensitive: an adjacent
// transposition ("widht") counts as one edit.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  const auto lower = [](char c) { return std::tolower(static_cast<unsigned char>(c)); };
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

template <class J>
bool read_finite(Context& ctx, const std::string& pointer, const J& value, double& out) {
  if (!value.is_number()) {
    report_wrong_type(ctx, pointer, "number", value);
    return false;
  }
  out = value.template get<double>();
  if (std::isfinite(out)) return true;
  ctx.report(pointer, "not_finite", "expected a finite number, got " + describe(value));
  return false;
}

// An integer-valued JSON number, checked as a number before any conversion
// (get<int> on 4294967297 wraps to 1).
template <class J>
bool read_integral(Context& ctx, const std::string& pointer, const J& value, double& out) {
  if (!value.is_number() || (value.is_number_float() && std::floor(value.template get<double>()) !=
                                                            value.template get<double>())) {
    report_wrong_type(ctx, pointer, "integer", value);
    return false;
  }
  out = value.template get<double>();  // exact within any range we accept
  return true;
}

template <class J>
bool check_range(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                 double x) {
  if (in_range(spec, ctx.limits(), x)) return true;
  ctx.report(pointer, "out_of_range",
             "expected " + type_text(spec.type) + " " + range_text(spec, ctx.limits()) + ", got " +
                 echo(value));
  return false;
}

template <class J>
bool read_vector(Context& ctx, const std::string& pointer, const J& value, std::size_t length,
                 double* out) {
  if (!value.is_array()) {
    report_wrong_type(ctx, pointer, "array of " + std::to_string(length) + " numbers", value);
    return false;
  }
  if (value.size() != length) {
    ctx.report(pointer, "wrong_length",
               "expected " + std::to_string(length) + " numbers, got " +
                   std::to_string(value.size()) + ": " + echo(value));
    return false;
  }
  bool ok = true;
  for (std::size_t i = 0; i < length; ++i)
    ok &= read_finite(ctx, child(pointer, i), value[i], out[i]);
  return ok;
}

template <class J>
bool read_color(Context& ctx, const std::string& pointer, const J& value, glm::dvec4& out) {
  glm::dvec4 color(0, 0, 0, 1);
  if (value.is_number()) {
    if (!read_finite(ctx, pointer, value, color.r)) return false;
    out = {color.r, color.r, color.r, 1};
    return true;
  }
  if (!value.is_array()) {
    report_wrong_type(ctx, pointer, type_text(ValueType::color), value);
    return false;
  }
  const std::size_t length = value.size() == 3 ? 3 : 4;
  if (value.size() != 3 && value.size() != 4) {
    ctx.report(pointer, "wrong_length",
               "expected a color of 3 or 4 numbers, got " + std::to_string(value.size()) + ": " +
                   echo(value));
    return false;
  }
  if (!read_vector(ctx, pointer, value, length, &color[0])) return false;
  out = color;
  return true;
}

}  // namespace

void Context::report(const std::string& pointer, std::string_view code, std::string message) {
  ++reported_;
  if (problems_.size() > kMaxProblems) return;
  if (problems_.size() == kMaxProblems) {
    problems_.push_back({"", "too_many_problems",
                         "expected at most " + std::to_string(kMaxProblems) +
                             " problems, got more; the rest are not listed"});
    return;
  }
  problems_.push_back({pointer, std::string(code), std::move(message)});
}

std::string child(const std::string& pointer, std::string_view key) {
  std::string out = pointer + "/";
  for (char c : sanitize_utf8(key)) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string child(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

std::string sanitize_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = utf8_length(text, i);
    if (length == 0) {
      out += "\xEF\xBF\xBD";  // U+FFFD
      ++i;
      continue;
    }
    out.append(text.substr(i, length));
    i += length;
  }
  return out;
}

std::string json_quoted(std::string_view text) {
  if (text.size() <= kMaxQuotedBytes) return dump_safely(nlohmann::json(sanitize_utf8(text)));
  return dump_safely(nlohmann::json(sanitize_utf8(utf8_prefix(text, kMaxQuotedBytes)) + "\xE2\x80\xA6")) + " (" +
         std::to_string(text.size()) + " bytes)";
}

std::string number_text(double x) {
  if (std::isfinite(x) && x == std::floor(x) && std::abs(x) < 1e15)
    return std::to_string(static_cast<long long>(x));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", x);
  return buffer;
}

std::string type_text(ValueType type) {
  switch (type) {
    case ValueType::boolean:
      return "boolean";
    case ValueType::integer:
      return "integer";
    case ValueType::number:
      return "number";
    case ValueType::string:
      return "string";
    case ValueType::color:
      return "color ([r,g,b], [r,g,b,a] or a gray number)";
    case ValueType::vec3:
      return "array of 3 numbers";
    case ValueType::vec4:
      return "array of 4 numbers";
    case ValueType::int_pair:
      return "array of 2 integers";
    case ValueType::number_array:
      return "array of numbers";
    case ValueType::index_array:
      return "array of integers";
    case ValueType::object:
      return "object";
    case ValueType::array:
      return "array";
    case ValueType::map:
      return "object";
  }
  return "value";
}

std::string range_text(const FieldSpec& spec, const Limits& limits) {
  const double max = field_max(spec, limits);
  const bool has_min = std::isfinite(spec.min), has_max = std::isfinite(max);
  std::string text;
  if (has_min && has_max)
    text = std::string("in ") + (spec.min_exclusive ? "(" : "[") + number_text(spec.min) + ", " +
           number_text(max) + (spec.max_exclusive ? ")" : "]");
  else if (has_min)
    text = (spec.min_exclusive ? "> " : ">= ") + number_text(spec.min);
  else if (has_max)
    text = (spec.max_exclusive ? "< " : "<= ") + number_text(max);
  if (spec.or_180) text += " or exactly 180";
  if (spec.max_limit != LimitRef::none) text += " (this server's limit)";
  return text;
}

template <class J>
std::string describe(const J& value) {
  if (value.is_null()) return "null";
  return std::string(value.type_name()) + " " + echo(value);
}

template <class J>
void report_wrong_type(Context& ctx, const std::string& pointer, std::string_view expected,
                       const J& value) {
  ctx.report(pointer, "wrong_type",
             "expected " + std::string(expected) + ", got " + describe(value));
}

template <class J>
bool expect_object(Context& ctx, const std::string& pointer, const J& value) {
  if (value.is_object()) return true;
  report_wrong_type(ctx, pointer, "object", value);
  return false;
}

template <class J>
bool expect_array(Context& ctx, const std::string& pointer, const J& value) {
  if (value.is_array()) return true;
  report_wrong_type(ctx, pointer, "array", value);
  return false;
}

std::string join_quoted(std::span<const std::string_view> names) {
  std::string text;
  for (std::string_view name : names) text += (text.empty() ? "" : ", ") + json_quoted(name);
  return text;
}

void report_unknown_field(Context& ctx, const std::string& pointer, std::string_view key,
                          const std::vector<std::string_view>& allowed) {
  if (ctx.full()) return ctx.report(pointer, "unknown_field", {});  // counted, not listed
  ctx.report(pointer, "unknown_field",
             "expected one of " + join_quoted(allowed) + ", got " + json_quoted(key) +
                 did_you_mean(key, allowed));
}

std::string did_you_mean(std::string_view text, std::span<const std::string_view> names) {
  std::string_view best;
  std::size_t best_distance = 0;
  for (std::string_view name : names) {
    if (text.size() >= 2 * name.size() + 2) continue;  // bounds the edit distance's cost
    const std::size_t distance = edit_distance(text, name);
    if (distance <= std::max<std::size_t>(1, name.size() / 4) && (best.empty() || distance < best_distance))
      best = name, best_distance = distance;  // the nearest; the first of equals
  }
  return best.empty() ? std::string() : " (did you mean " + json_quoted(best) + "?)";
}

template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec&, const J& value,
                bool& out) {
  if (!value.is_boolean()) {
    report_wrong_type(ctx, pointer, "boolean", value);
    return false;
  }
  out = value.template get<bool>();
  return true;
}

template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                int& out) {
  double x = 0;
  if (!read_integral(ctx, pointer, value, x) || !check_range(ctx, pointer, spec, value, x))
    return false;
  const auto n = static_cast<long long>(x);  // in range: the bounds are small
  if (spec.power_of_two && (n & (n - 1)) != 0) {
    ctx.report(pointer, "invalid_value",
               "expected a power of two " + range_text(spec, ctx.limits()) + ", got " +
                   dump_safely(value));
    return false;
  }
  out = static_cast<int>(n);
  return true;
}

template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                double& out) {
  double x = 0;
  if (!read_finite(ctx, pointer, value, x) || !check_range(ctx, pointer, spec, value, x))
    return false;
  out = x;
  return true;
}

template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec&, const J& value,
                glm::dvec3& out) {
  glm::dvec3 v;
  if (!read_vector(ctx, pointer, value, 3, &v[0])) return false;
  out = v;
  return true;
}

template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                glm::dvec4& out) {
  if (spec.type == ValueType::color) return read_color(ctx, pointer, value, out);
  glm::dvec4 v;
  if (!read_vector(ctx, pointer, value, 4, &v[0])) return false;
  out = v;
  return true;
}

template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                std::array<int, 2>& out) {
  if (!value.is_array() || value.size() != 2) {
    report_wrong_type(ctx, pointer, type_text(spec.type), value);
    return false;
  }
  FieldSpec element = spec;
  element.type = ValueType::integer;
  std::array<int, 2> pair = out;
  const bool ok = read_value(ctx, child(pointer, std::size_t{0}), element, value[0], pair[0]) &
                  read_value(ctx, child(pointer, std::size_t{1}), element, value[1], pair[1]);
  if (ok) out = pair;
  return ok;
}

template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                std::vector<double>& out) {
  if (!value.is_array()) {
    report_wrong_type(ctx, pointer, type_text(spec.type), value);
    return false;
  }
  std::vector<double> numbers(value.size());
  bool ok = true;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const J& element = value[i];
    if (element.is_number() && std::isfinite(numbers[i] = element.template get<double>()))
      continue;  // the common case, without building a pointer (meshes are large)
    ok &= read_finite(ctx, child(pointer, i), element, numbers[i]);
  }
  if (ok) out = std::move(numbers);
  return ok;
}

template <class J>
bool read_value(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
                std::vector<std::uint32_t>& out) {
  if (!value.is_array()) {
    report_wrong_type(ctx, pointer, type_text(spec.type), value);
    return false;
  }
  const FieldSpec index_spec{.type = ValueType::integer, .min = 0, .max = kMaxIndex};
  std::vector<std::uint32_t> indices(value.size());
  bool ok = true;
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (value[i].is_number_unsigned() && value[i].template get<std::uint64_t>() <= kMaxIndex) {
      indices[i] = static_cast<std::uint32_t>(value[i].template get<std::uint64_t>());
      continue;  // the common case, without building a pointer
    }
    double x = 0;
    const std::string element = child(pointer, i);
    const bool valid = read_integral(ctx, element, value[i], x) &&
                       check_range(ctx, element, index_spec, value[i], x);
    if (valid) indices[i] = static_cast<std::uint32_t>(x);
    ok &= valid;
  }
  if (ok) out = std::move(indices);
  return ok;
}

template <class J>
bool read_enum(Context& ctx, const std::string& pointer, const FieldSpec& spec, const J& value,
               int& index) {
  if (!value.is_string()) {
    report_wrong_type(ctx, pointer, "string", value);
    return false;
  }
  const auto& text = value.template get_ref<const typename J::string_t&>();
  const auto found = std::find(spec.enum_values.begin(), spec.enum_values.end(), text);
  if (found != spec.enum_values.end()) {
    index = static_cast<int>(found - spec.enum_values.begin());
    return true;
  }
  ctx.report(pointer, "invalid_value",
             "expected one of " + join_quoted(spec.enum_values) +
                 ", got " + json_quoted(text) + did_you_mean(text, spec.enum_values));
  return false;
}

template <class J>
bool read_numbers(Context& ctx, const std::string& pointer, const J& value, std::size_t length,
                  double* out) {
  return read_vector(ctx, pointer, value, length, out);
}

#define GLINT_INSTANTIATE_READERS(J)                                                              \
  template std::string describe<J>(const J&);                                                     \
  template void report_wrong_type<J>(Context&, const std::string&, std::string_view, const J&);   \
  template bool expect_object<J>(Context&, const std::string&, const J&);                         \
  template bool expect_array<J>(Context&, const std::string&, const J&);                          \
  template bool read_value<J>(Context&, const std::string&, const FieldSpec&, const J&, bool&);   \
  template bool read_value<J>(Context&, const std::string&, const FieldSpec&, const J&, int&);    \
  template bool read_value<J>(Context&, const std::string&, const FieldSpec&, const J&, double&); \
  template bool read_value<J>(Context&, const std::string&, const FieldSpec&, const J&,           \
                              glm::dvec3&);                                                       \
  template bool read_value<J>(Context&, const std::string&, const FieldSpec&, const J&,           \
                              glm::dvec4&);                                                       \
  template bool read_value<J>(Context&, const std::string&, const FieldSpec&, const J&,           \
                              std::array<int, 2>&);                                               \
  template bool read_value<J>(Context&, const std::string&, const FieldSpec&, const J&,           \
                              std::vector<double>&);                                              \
  template bool read_value<J>(Context&, const std::string&, const FieldSpec&, const J&,           \
                              std::vector<std::uint32_t>&);                                       \
  template bool read_enum<J>(Context&, const std::string&, const FieldSpec&, const J&, int&);     \
  template bool read_numbers<J>(Context&, const std::string&, const J&, std::size_t, double*);

GLINT_INSTANTIATE_READERS(nlohmann::json)
GLINT_INSTANTIATE_READERS(nlohmann::ordered_json)

}  // namespace glint::parsing
