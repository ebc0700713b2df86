#include "server/problem.h"

#include <regex>

#include <nlohmann/json.hpp>

#include "api/presets.h"

namespace glint {

const char* reason_phrase(int status) {
  switch (status) {
    case 400: return "Bad Request";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 408: return "Request Timeout";
    case 411: return "Length Required";
    case 413: return "Content Too Large";
    case 414: return "URI Too Long";
    case 415: return "Unsupported Media Type";
    case 416: return "Range Not Satisfiable";
    case 422: return "Unprocessable Content";
    case 431: return "Request Header Fields Too Large";
    case 500: return "Internal Server Error";
    case 503: return "Service Unavailable";
    default: return status >= 500 ? "Server Error" : "Client Error";
  }
}

ProblemDetails make_problem(int status, std::string code, std::string title, std::string detail,
                            std::optional<int> retry_after_s) {
  ProblemDetails problem;
  problem.status = status;
  problem.code = std::move(code);
  problem.title = std::move(title);
  problem.detail = std::move(detail);
  problem.retry_after_s = retry_after_s;
  return problem;
}

std::string problem_type(const std::string& code) { return "urn:glint:problem:" + code; }

ProblemDetails problem_for_status(int status) {
  ProblemDetails problem;
  problem.status = status;
  problem.title = reason_phrase(status);
  switch (status) {
    case 400: problem.code = "bad_request"; problem.detail = "the request could not be read as HTTP/1.1"; break;
    case 404: problem.code = "not_found"; problem.detail = "no resource at this path"; break;
    case 413: problem.code = "body_too_large"; problem.detail = "the request body is over the server's limit"; break;
    case 414: problem.code = "uri_too_long"; problem.detail = "the request target is over 8192 bytes"; break;
    case 416: problem.code = "range_not_satisfiable"; problem.detail = "the requested range is outside the resource"; break;
    case 500: problem.code = "internal_error"; problem.detail = "an internal fault; the server keeps serving"; break;
    default:
      problem.code = status >= 500 ? "server_error" : "client_error";
      problem.detail = problem.title;
  }
  return problem;
}

ProblemDetails problem_for_scene(const std::vector<Problem>& problems) {
  ProblemDetails problem;
  problem.errors = problems;
  bool malformed = problems.size() == 1 && problems.front().code == "malformed_json";
  if (malformed) {
    problem.status = 400;
    problem.code = "malformed_json";
    problem.title = "Malformed JSON";
    problem.detail = problems.front().message;
  } else {
    problem.status = 422;
    problem.code = "invalid_scene";
    problem.title = "Invalid scene";
    problem.detail = std::to_string(problems.size()) + (problems.size() == 1 ? " problem" : " problems") +
                     " in the scene; see errors";
    if (!problems.empty()) problem.detail += " (first: " + to_string(problems.front()) + ")";
  }
  return problem;
}

std::string to_json_text(const ProblemDetails& problem) {
  nlohmann::ordered_json body;
  body["type"] = problem_type(problem.code);
  body["title"] = problem.title;
  body["status"] = problem.status;
  body["detail"] = problem.detail;
  if (!problem.instance.empty()) body["instance"] = problem.instance;
  body["code"] = problem.code;
  if (!problem.request_id.empty()) body["requestId"] = problem.request_id;
  if (problem.code == "malformed_json" && !problem.errors.empty()) {
    static const std::regex kPosition(R"(line (\d+), column (\d+))");
    std::smatch match;
    if (std::regex_search(problem.errors.front().message, match, kPosition)) {
      body["line"] = std::stoll(match[1].str());
      body["column"] = std::stoll(match[2].str());
    }
  }
  if (problem.retry_after_s) body["retryAfter"] = *problem.retry_after_s;
  nlohmann::ordered_json errors = nlohmann::ordered_json::array();
  for (const Problem& item : problem.errors)
    errors.push_back({{"pointer", item.pointer}, {"code", item.code}, {"message", item.message}});
  body["errors"] = std::move(errors);
  return body.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

ProblemDetails unknown_preset_problem(const std::string& name) {
  std::string names;
  for (const PresetInfo& preset : list_presets()) names += (names.empty() ? "" : ", ") + preset.name;
  return make_problem(404, "unknown_preset", "Unknown preset",
                      "no preset named \"" + name.substr(0, 64) + (name.size() > 64 ? "…" : "") +
                          "\"; there are: " + names);
}

}  // namespace glint
