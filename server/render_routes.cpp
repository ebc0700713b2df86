// POST /v1/render and GET /v1/render?scene=...: parse and validate here, then
// answer from If-None-Match, the cache, or a render worker.
#include <cstdio>
#include <string>

#include "api/canonical.h"
#include "api/parse.h"
#include "renderer/image_io.h"
#include "server/etag.h"
#include "server/request_context.h"
#include "server/routes.h"

namespace glint {
namespace {

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// application/json, or any +json type, parameters (charset) allowed.
bool is_json_media_type(std::string value) {
  value = value.substr(0, value.find(';'));
  while (!value.empty() && value.back() == ' ') value.pop_back();
  for (char& c : value) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return value == "application/json" || (value.rfind("application/", 0) == 0 && value.size() > 5 &&
                                          value.compare(value.size() - 5, 5, "+json") == 0);
}

void send_image(httplib::Response& res, const std::string& etag, const CachedImage& image) {
  res.status = 200;
  res.set_header("ETag", etag);
  res.set_header("Cache-Control", "no-cache");  // revalidate: If-None-Match costs a parse, not a render
  res.set_header("X-Glint-Triangles", std::to_string(image.triangles));
  res.set_content(reinterpret_cast<const char*>(image.bytes.data()), image.bytes.size(), image.mime_type.c_str());
}

ProblemDetails problem_for_outcome(const RenderOutcome& outcome, int deadline_ms) {
  using Status = RenderOutcome::Status;
  switch (outcome.status) {
    case Status::queue_full:
      return make_problem(503, "queue_full", "Render queue full", outcome.error + "; retry shortly", 1);
    case Status::deadline_exceeded:
      return make_problem(503, "deadline_exceeded", "Render deadline exceeded",
              outcome.error + " (" + std::to_string(deadline_ms) + " ms)", 1);
    case Status::shutting_down:
      return make_problem(503, "shutting_down", "Shutting down", outcome.error, 1);
    case Status::worker_crashed:
      return make_problem(500, "worker_crashed", "Render worker crashed",
              outcome.error + "; the worker was replaced and the server keeps serving");
    case Status::render_failed:
    case Status::ok:
      break;
  }
  return make_problem(500, "render_failed", "Render failed", outcome.error);
}

class RenderRoute {
 public:
  explicit RenderRoute(Service& service) : service_(service) {}

  void post(const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader) {
    std::string type = req.get_header_value("Content-Type");
    if (!is_json_media_type(type)) {
      send_problem(res, make_problem(415, "unsupported_media_type", "Unsupported Media Type",
                         "a scene is application/json; got " + (type.empty() ? std::string("no Content-Type") : "\"" + type + "\"")));
      res.set_header("Accept-Post", "application/json");
      close_after(res);  // the body is left unread
      return;
    }
    const auto limit = static_cast<std::size_t>(service_.options.max_body);
    std::string body;
    bool too_large = false;
    bool read = reader([&](const char* data, std::size_t length) {
      if (body.size() + length > limit) return !(too_large = true);
      body.append(data, length);
      return true;
    });
    if (too_large || res.status == 413) {
      send_problem(res, make_problem(413, "body_too_large", "Content Too Large",
                         "the body is over the limit of " + std::to_string(limit) + " bytes"));
      close_after(res);
      return;
    }
    if (!read) {
      send_problem(res, make_problem(400, "unreadable_body", "Bad Request", "the request body could not be read"));
      close_after(res);
      return;
    }
    respond(req, res, body);
  }

  void get(const httplib::Request& req, httplib::Response& res) {
    if (!req.has_param("scene")) {
      send_problem(res, make_problem(400, "missing_scene", "Bad Request",
                         "GET /v1/render needs ?scene=<URL-encoded scene JSON>; or POST the scene as application/json"));
      return;
    }
    respond(req, res, req.get_param_value("scene"));
  }

 private:
  void respond(const httplib::Request& req, httplib::Response& res, const std::string& text) {
    RequestContext& context = current_request();
    Clock::time_point parse_start = Clock::now();
    ParseResult parsed = parse_scene_text(text, service_.limits());
    context.parse_ms = ms_since(parse_start);
    service_.metrics.parse.observe(context.parse_ms / 1000);
    if (!parsed.ok()) return send_problem(res, problem_for_scene(parsed.problems));

    const Scene& scene = *parsed.scene;
    std::string canonical = canonical_text(scene);
    std::string etag = image_etag(canonical, service_.png_compression);
    if (req.has_header("If-None-Match") && if_none_match_matches(req.get_header_value("If-None-Match"), etag)) {
      res.status = 304;
      res.set_header("ETag", etag);
      res.set_header("Cache-Control", "no-cache");
      return;
    }
    if (std::shared_ptr<const CachedImage> cached = service_.cache.find(etag)) {
      context.cache = "hit";
      return send_image(res, etag, *cached);
    }
    context.cache = "miss";
    Clock::time_point deadline = context.start + std::chrono::milliseconds(service_.options.deadline_ms);
    RenderOutcome outcome = service_.pool->render(std::move(canonical), service_.png_compression, deadline);
    record_timings(context, outcome);
    if (outcome.status != RenderOutcome::Status::ok)
      return send_problem(res, problem_for_outcome(outcome, service_.options.deadline_ms));

    auto image = std::make_shared<CachedImage>();
    image->bytes = std::move(outcome.image);
    image->mime_type = std::string(mime_type(scene.format));
    image->triangles = outcome.triangles;
    service_.cache.insert(etag, image);
    send_image(res, etag, *image);
  }

  void record_timings(RequestContext& context, const RenderOutcome& outcome) {
    context.queue_ms = outcome.queue_ms;
    context.render_ms = outcome.render_ms;
    context.readback_ms = outcome.readback_ms;
    context.encode_ms = outcome.encode_ms;
    service_.metrics.queue.observe(outcome.queue_ms / 1000);
    if (outcome.status != RenderOutcome::Status::ok) return;
    service_.metrics.render.observe(outcome.render_ms / 1000);
    service_.metrics.readback.observe(outcome.readback_ms / 1000);
    service_.metrics.encode.observe(outcome.encode_ms / 1000);
  }

  Service& service_;
};

}  // namespace

void install_render_routes(httplib::Server& server, Service& service) {
  auto route = std::make_shared<RenderRoute>(service);
  server.Post("/v1/render", [route](const httplib::Request& req, httplib::Response& res,
                                    const httplib::ContentReader& reader) { route->post(req, res, reader); });
  server.Get("/v1/render", [route](const httplib::Request& req, httplib::Response& res) { route->get(req, res); });
}

}  // namespace glint
