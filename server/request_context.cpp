#include "server/request_context.h"

namespace glint {

RequestContext& current_request() {
  thread_local RequestContext context;
  return context;
}

void send_problem(httplib::Response& res, ProblemDetails problem) {
  const RequestContext& context = current_request();
  if (problem.request_id.empty()) problem.request_id = context.id;
  if (problem.instance.empty()) problem.instance = context.path;
  if (problem.title.empty()) problem.title = reason_phrase(problem.status);
  res.status = problem.status;
  if (problem.retry_after_s) res.set_header("Retry-After", std::to_string(*problem.retry_after_s));
  res.set_header("Cache-Control", "no-store");
  res.set_content(to_json_text(problem), kProblemMime);
}

void close_after(httplib::Response& res) {
  res.set_header("Connection", "close");
  current_request().close_connection = true;
}

}  // namespace glint
