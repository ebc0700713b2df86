// POST /v1/render and GET /v1/render?scene=...: parse and validate here, then
// answer from If-None-Match, the cache, a render in flight, or a render worker.
#include <string>

#include "api/canonical.h"
#include "api/parse.h"
#include "renderer/clock.h"
#include "server/etag.h"
#include "server/image_source.h"
#include "server/request_context.h"
#include "server/routes.h"

namespace glint {
namespace {

void send_image(httplib::Response& res, const std::string& etag, const CachedImage& image) {
  res.status = 200;
  res.set_header("ETag", etag);
  res.set_header("Cache-Control", "no-cache");  // revalidate: If-None-Match costs a parse, not a render
  res.set_header("X-Glint-Triangles", std::to_string(image.triangles));
  res.set_content(reinterpret_cast<const char*>(image.bytes.data()), image.bytes.size(), image.mime_type.c_str());
}

const char* cache_label(ImageSourceKind source) {
  switch (source) {
    case ImageSourceKind::cache: return "hit";
    case ImageSourceKind::joined: return "joined";
    case ImageSourceKind::render: break;
  }
  return "miss";
}

class RenderRoute {
 public:
  explicit RenderRoute(Service& service) : service_(service) {}

  void post(const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader) {
    if (std::optional<std::string> body =
            read_json_body(req, res, reader, static_cast<std::size_t>(service_.options.max_body)))
      respond(req, res, *body);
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
    std::string etag = image_etag(canonical, service_.renderer_identity());
    if (req.has_header("If-None-Match") && if_none_match_matches(req.get_header_value("If-None-Match"), etag)) {
      res.status = 304;
      res.set_header("ETag", etag);
      res.set_header("Cache-Control", "no-cache");
      return;
    }
    Clock::time_point deadline = context.start + std::chrono::milliseconds(service_.options.deadline_ms);
    SceneImage result = obtain_image(service_, etag, std::move(canonical), scene, deadline);
    context.cache = cache_label(result.source);
    record_timings(service_, context, result);
    if (!result.image) return send_problem(res, problem_for_outcome(result.outcome, service_.options.deadline_ms));
    send_image(res, etag, *result.image);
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
