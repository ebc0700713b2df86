// Text -> JSON -> Scene. nlohmann throws for malformed text: parse_error for
// syntax and invalid UTF-8, out_of_range (406) for a number beyond double such
// as 1e400. Any of them becomes one malformed_json problem; a second, SAX pass
// finds where it happened, since out_of_range carries no position.
#include <string>

#include "api/parse.h"
#include "api/parse_internal.h"

namespace glint {
namespace {

using Json = nlohmann::ordered_json;

// Records the first parse error's byte offset and nlohmann's description.
class ErrorLocator : public nlohmann::json_sax<Json> {
 public:
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& error) override {
    position_ = position;
    what_ = error.what();
    return false;
  }
  std::size_t position() const { return position_; }
  const std::string& what() const { return what_; }

 private:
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

ParseResult malformed(std::string_view text, const std::string& fallback_what) {
  ErrorLocator locator;
  bool located = false;
  try {
    located = !Json::sax_parse(text, &locator);
  } catch (const std::exception&) {  // the locator never throws; be sure all the same
  }
  const std::string what = located ? locator.what() : fallback_what;
  const std::string where = located ? location_text(text, locator.position()) : "";
  ParseResult result;
  result.problems.push_back(
      {"", "malformed_json",
       "expected a JSON document, got malformed JSON " + where + ": " + detail_of(what)});
  return result;
}

}  // namespace

ParseResult parse_scene_text(std::string_view text, const Limits& limits) {
  Json document;
  try {
    document = Json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    return malformed(text, error.what());
  }
  return parse_scene(document, limits);
}

}  // namespace glint
