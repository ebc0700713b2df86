// Text -> JSON -> Scene. One SAX pass builds the ordered document: members
// are appended to the object's vector (ordered_map's own insert searches it
// linearly, quadratic in the key count), a hash set per open object past a
// few keys finds duplicates, and nesting and key length are capped, so time
// and memory are linear in the text. nlohmann reports malformed text --
// syntax, invalid UTF-8, a number beyond double such as 1e400 (out_of_range
// 406) -- to parse_error() with its position: one malformed_json problem.
#include <string>
#include <unordered_set>

#include "api/parse.h"
#include "api/parse_internal.h"

namespace glint {
namespace {

using Json = nlohmann::ordered_json;

// Up to this many keys an object is searched for a duplicate; past it a hash set is.
constexpr std::size_t kLinearKeySearch = 16;

class DocumentBuilder : public nlohmann::json_sax<Json> {
 public:
  explicit DocumentBuilder(parsing::Context& ctx) : ctx_(ctx) {}

  bool null() override { return put(nullptr); }
  bool boolean(bool value) override { return put(value); }
  bool number_integer(number_integer_t value) override { return put(value); }
  bool number_unsigned(number_unsigned_t value) override { return put(value); }
  bool number_float(number_float_t value, const string_t&) override { return put(value); }
  bool string(string_t& value) override { return put(std::move(value)); }
  bool binary(binary_t&) override { return put(nullptr); }  // not in JSON text
  bool start_object(std::size_t) override { return open(Json::object()); }
  bool start_array(std::size_t) override { return open(Json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& key) override {
    Level& level = open_.back();
    Members& members = level.value->get_ref<Json::object_t&>();
    if (key.size() > kMaxKeyBytes)
      ctx_.report(pointer(open_.size() - 1), "key_too_long",
                  "expected a key of at most " + std::to_string(kMaxKeyBytes) + " bytes, got " +
                      parsing::json_quoted(key));
    else if (seen(level, members, key))
      ctx_.report(parsing::child(pointer(open_.size() - 1), key), "duplicate_key",
                  "expected each key once in an object, got " + parsing::json_quoted(key) +
                      " again (JSON leaves which one counts undefined)");
    // Appended even when repeated: a document with problems is not validated.
    members.emplace_back(std::move(key), nullptr);
    return true;
  }

  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& error) override {
    malformed_ = true;
    position_ = position;
    what_ = error.what();
    return false;
  }

  bool malformed() const { return malformed_; }
  std::size_t position() const { return position_; }
  const std::string& what() const { return what_; }
  Json& document() { return root_; }

 private:
  using Members = Json::object_t::Container;  // ordered_map is a vector of pairs
  struct Level {
    Json* value;
    std::unordered_set<std::string> keys;  // filled once there are kLinearKeySearch keys
  };

  bool seen(Level& level, const Members& members, const std::string& key) {
    if (members.size() < kLinearKeySearch) {
      for (const auto& member : members)
        if (member.first == key) return true;
      return false;
    }
    if (level.keys.empty())
      for (const auto& member : members) level.keys.insert(member.first);
    return !level.keys.insert(key).second;
  }

  // Where the next value goes: the root, a new array element, or the member
  // key() just appended.
  Json* slot() {
    if (open_.empty()) return &root_;
    Json& parent = *open_.back().value;
    if (parent.is_array()) {
      auto& elements = parent.get_ref<Json::array_t&>();
      elements.emplace_back();
      return &elements.back();
    }
    return &static_cast<Members&>(parent.get_ref<Json::object_t&>()).back().second;
  }

  bool put(Json value) {
    *slot() = std::move(value);
    return true;
  }

  bool open(Json value) {
    Json* at = slot();
    if (open_.size() >= kMaxJsonDepth) {
      ctx_.report(pointer(open_.size()), "too_deep",
                  "expected arrays and objects nested at most " + std::to_string(kMaxJsonDepth) +
                      " deep, got deeper (the rest of the document is not read)");
      return false;
    }
    *at = std::move(value);
    open_.push_back({at, {}});
    return true;
  }

  bool close() {
    open_.pop_back();
    return true;
  }

  // The pointer of the value being read in the first `levels` open levels:
  // the last member or element of each.
  std::string pointer(std::size_t levels) const {
    std::string out;
    for (std::size_t i = 0; i < levels; ++i) {
      const Level& level = open_[i];
      if (level.value->is_array()) {
        const std::size_t size = level.value->size();
        if (size == 0) break;
        out = parsing::child(out, size - 1);
      } else {
        const auto& members = static_cast<const Members&>(level.value->get_ref<const Json::object_t&>());
        if (members.empty()) break;
        out = parsing::child(out, members.back().first);
      }
    }
    return out;
  }

  parsing::Context& ctx_;
  Json root_;
  std::vector<Level> open_;
  bool malformed_ = false;
  std::size_t position_ = 0;
  std::string what_;
};

// nlohmann's position counts the characters read, the offending one included.
std::string location_text(std::string_view text, std::size_t position) {
  const std::size_t read = std::min(position, text.size());
  const std::size_t offset = read == 0 ? 0 : read - 1;
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "at byte " + std::to_string(offset) + " (line " + std::to_string(line) + ", column " +
         std::to_string(column) + ")";
}

// "[json.exception.parse_error.101] parse error at line 2, column 11: syntax
// error ..." -> "syntax error ...": our message gives the place already.
std::string detail_of(std::string what) {
  const std::size_t bracket = what.find("] ");
  if (what.starts_with("[json.exception.") && bracket != std::string::npos)
    what.erase(0, bracket + 2);
  const std::size_t colon = what.find(": ");
  if (what.starts_with("parse error") && colon != std::string::npos) what.erase(0, colon + 2);
  return parsing::sanitize_utf8(what);
}

}  // namespace

JsonParseResult parse_json_text(std::string_view text) {
  JsonParseResult result;
  const Limits limits;
  parsing::Context ctx(limits, result.problems);
  DocumentBuilder builder(ctx);
  std::string fallback;
  try {
    Json::sax_parse(text, &builder);
  } catch (const std::exception& error) {  // nlohmann reports through parse_error(); be sure all the same
    fallback = error.what();
  }
  if (builder.malformed() || !fallback.empty()) {
    const std::string where = builder.malformed() ? location_text(text, builder.position()) : "";
    result.problems.assign(
        1, {"", "malformed_json",
            "expected a JSON document, got malformed JSON " + where + ": " +
                detail_of(builder.malformed() ? builder.what() : fallback)});
    return result;
  }
  if (result.problems.empty()) result.document = std::move(builder.document());
  return result;
}

ParseResult parse_scene_text(std::string_view text, const Limits& limits) {
  JsonParseResult json = parse_json_text(text);
  if (!json.document) return {std::nullopt, std::move(json.problems)};
  return parse_scene(*json.document, limits);
}

}  // namespace glint
