// POST /v1/render and GET /v1/render?scene=...: parse and validate here, then
// answer from If-None-Match, the cache, a render in flight, or a render worker.
#include <string>

#include "api/canonical.h"
#include "api/parse.h"
#include "api/presets.h"
#include "renderer/clock.h"
#include "server/etag.h"
#include "server/image_source.h"
#include "server/request_context.h"
#include "server/routes.h"

namespace glint {
namespace {

// The image goes to the socket from the cache's own bytes, held alive by the
// provider until the response is written: no copy into the response (a
// 1024^2 PNG is ~200 KB, a fresh allocation and its page faults per answer).
void send_image(httplib::Response& res, const std::string& etag, std::shared_ptr<const CachedImage> image) {
  res.status = 200;
  res.set_header("ETag", etag);
  res.set_header("Cache-Control", "no-cache");  // revalidate: If-None-Match costs a parse, not a render
  res.set_header("X-Glint-Triangles", std::to_string(image->triangles));
  const std::size_t size = image->bytes.size();
  const std::string mime = image->mime_type;
  res.set_content_provider(size, mime.c_str(), [image = std::move(image)](std::size_t offset, std::size_t length,
                                                                         httplib::DataSink& sink) {
    return sink.write(reinterpret_cast<const char*>(image->bytes.data()) + offset, length);
  });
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

  // ?scene=<JSON>, or ?preset=NAME (for <img src>), each with optional
  // &width= and &height= overriding the scene's.
  void get(const httplib::Request& req, httplib::Response& res) {
    const bool scene = req.has_param("scene"), preset = req.has_param("preset");
    if (scene == preset) {
      send_problem(res, make_problem(400, scene ? "conflicting_parameters" : "missing_scene", "Bad Request",
                         "GET /v1/render needs one of ?scene=<URL-encoded scene JSON> or ?preset=NAME (with "
                         "optional &width=&height=); or POST the scene as application/json"));
      return;
    }
    // The scene's text: the parameter's, or the preset's (made once).
    const std::string* text = nullptr;
    std::string scene_text;
    if (preset) {
      const std::string name = req.get_param_value("preset");
      text = preset_scene_text(name);
      if (text == nullptr) return send_problem(res, unknown_preset_problem(name));
    } else {
      scene_text = req.get_param_value("scene");
      text = &scene_text;
    }
    if (!req.has_param("width") && !req.has_param("height")) return respond(req, res, *text);
    JsonParseResult parsed = parse_json_text(*text);
    if (!parsed.document) return send_problem(res, problem_for_scene(parsed.problems));
    // Not an object: the validator reports it, with the overrides left out.
    if (!parsed.document->is_object()) return respond(req, res, *text);
    nlohmann::ordered_json document = std::move(*parsed.document);
    for (const char* size : {"width", "height"}) {
      if (!req.has_param(size)) continue;
      const std::string text = req.get_param_value(size);
      nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
      // Anything but a number goes to the validator as a string, which names the field.
      document[size] = value.is_number() ? nlohmann::ordered_json(value) : nlohmann::ordered_json(text.substr(0, 64));
    }
    respond(req, res, document.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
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
    const std::string etag = image_etag(canonical_text(scene), service_.renderer_identity());
    if (req.has_header("If-None-Match") && if_none_match_matches(req.get_header_value("If-None-Match"), etag)) {
      res.status = 304;
      res.set_header("ETag", etag);
      res.set_header("Cache-Control", "no-cache");
      return;
    }
    Clock::time_point deadline = context.start + std::chrono::milliseconds(service_.options.deadline_ms);
    SceneImage result = obtain_image(service_, etag, scene, deadline);
    context.cache = cache_label(result.source);
    record_timings(service_, context, result);
    if (!result.image) return send_problem(res, problem_for_outcome(result.outcome, service_.options.deadline_ms));
    send_image(res, etag, std::move(result.image));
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
