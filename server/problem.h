// RFC 9457 problem details: every error the service answers, whoever raised
// it (a handler, the validator, or cpp-httplib itself), is one of these, as
// application/problem+json.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "api/parse.h"

namespace glint {

inline constexpr const char* kProblemMime = "application/problem+json";

struct ProblemDetails {
  int status = 500;
  std::string code;    // stable snake_case, also the last part of `type`
  std::string title;   // short, the same for every occurrence of the code
  std::string detail;  // this occurrence
  std::vector<Problem> errors;  // every problem found in the request
  std::optional<int> retry_after_s;  // 503: sent as Retry-After too
  std::string request_id;
  std::string instance;  // the request's path
};

ProblemDetails make_problem(int status, std::string code, std::string title, std::string detail,
                            std::optional<int> retry_after_s = std::nullopt);

// The `type` URI of a code: "urn:glint:problem:<code>" (stable, not a link).
std::string problem_type(const std::string& code);

// A problem for a bare status (404 from cpp-httplib, 414, ...).
ProblemDetails problem_for_status(int status);

// The problem for a scene that did not parse: 400 for malformed JSON (with
// `line` and `column` members when the message carries them), else 422.
ProblemDetails problem_for_scene(const std::vector<Problem>& problems);

// The body. Never throws: invalid UTF-8 from the request is replaced
// (U+FFFD) rather than making nlohmann's dump() throw.
std::string to_json_text(const ProblemDetails& problem);

// 404 unknown_preset: the name (cut at 64 bytes) and every preset's.
ProblemDetails unknown_preset_problem(const std::string& name);

const char* reason_phrase(int status);

}  // namespace glint
