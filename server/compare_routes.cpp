// POST /v1/compare: {"a": <scene>, "b": <scene> | "reference", "heatmap": false}
// -> the error metrics of b against a in 8-bit units (renderer/compare.h).
// Both scenes are validated here, rendered as two jobs of the worker pool (or
// found in the cache), decoded and compared in this process.
#include <future>
#include <string>

#include "api/canonical.h"
#include "api/parse.h"
#include "renderer/clock.h"
#include "renderer/compare.h"
#include "renderer/error.h"
#include "renderer/image_io.h"
#include "server/etag.h"
#include "server/image_source.h"
#include "server/request_context.h"
#include "server/routes.h"

namespace glint {
namespace {

using Json = nlohmann::ordered_json;

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  text.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t group = std::uint32_t{bytes[i]} << 16;
    if (i + 1 < bytes.size()) group |= std::uint32_t{bytes[i + 1]} << 8;
    if (i + 2 < bytes.size()) group |= bytes[i + 2];
    text += kAlphabet[group >> 18 & 63];
    text += kAlphabet[group >> 12 & 63];
    text += i + 1 < bytes.size() ? kAlphabet[group >> 6 & 63] : '=';
    text += i + 2 < bytes.size() ? kAlphabet[group & 63] : '=';
  }
  return text;
}

// A validated compare request: the two scenes and whether a heat map is wanted.
struct CompareRequest {
  std::optional<Scene> a, b;
  bool heatmap = false;
  std::vector<Problem> problems;
};

void parse_side(const Json& document, const char* side, const Limits& limits, std::optional<Scene>& scene,
                std::vector<Problem>& problems) {
  ParseResult parsed = parse_scene(document, limits);
  for (Problem& problem : parsed.problems) {
    problem.pointer = std::string("/") + side + problem.pointer;
    problems.push_back(std::move(problem));
  }
  scene = std::move(parsed.scene);
}

CompareRequest validate(const Json& body, const Limits& limits) {
  CompareRequest request;
  auto problem = [&](std::string pointer, std::string code, std::string message) {
    request.problems.push_back({std::move(pointer), std::move(code), std::move(message)});
  };
  if (!body.is_object()) {
    problem("", "wrong_type", "expected an object {\"a\": scene, \"b\": scene or \"reference\", \"heatmap\": bool}");
    return request;
  }
  for (const auto& item : body.items())
    if (item.key() != "a" && item.key() != "b" && item.key() != "heatmap")
      problem("/" + item.key(), "unknown_field", "unknown field \"" + item.key() + "\"; expected a, b, heatmap");
  if (!body.contains("a")) problem("/a", "missing_field", "a scene is required");
  else parse_side(body["a"], "a", limits, request.a, request.problems);
  if (!body.contains("b")) {
    problem("/b", "missing_field", "a scene, or \"reference\" for a rendered by the reference renderer, is required");
  } else if (body["b"].is_string()) {
    if (body["b"] != "reference") {
      problem("/b", "invalid_value", "expected a scene or \"reference\", got \"" + body["b"].get<std::string>() + "\"");
    } else if (request.a) {  // a as it was validated, drawn by the reference renderer
      request.b = *request.a;
      request.b->renderer = RendererKind::reference;
    }
  } else {
    parse_side(body["b"], "b", limits, request.b, request.problems);
  }
  if (body.contains("heatmap")) {
    if (body["heatmap"].is_boolean()) request.heatmap = body["heatmap"].get<bool>();
    else problem("/heatmap", "wrong_type", "expected true or false");
  }
  if (request.problems.empty() && request.a && request.b &&
      (request.a->width != request.b->width || request.a->height != request.b->height)) {
    std::string message = "a is " + std::to_string(request.a->width) + "x" + std::to_string(request.a->height) +
                          ", b is " + std::to_string(request.b->width) + "x" + std::to_string(request.b->height) +
                          "; both must be one size";
    if (request.a->width != request.b->width) problem("/b/width", "size_mismatch", message);
    if (request.a->height != request.b->height) problem("/b/height", "size_mismatch", message);
  }
  return request;
}

ProblemDetails problem_for_request(const std::vector<Problem>& problems) {
  if (problems.front().code == "size_mismatch") {
    ProblemDetails details = make_problem(422, "size_mismatch", "Images differ in size", problems.front().message);
    details.errors = problems;
    return details;
  }
  ProblemDetails details = problem_for_scene(problems);
  details.detail = std::to_string(problems.size()) + (problems.size() == 1 ? " problem" : " problems") +
                   " in the comparison; see errors (first: " + to_string(problems.front()) + ")";
  return details;
}

Json levels_array(const std::array<double, 4>& levels) { return Json(std::vector<double>(levels.begin(), levels.end())); }

Json metrics_json(const ImageComparison& comparison) {
  Json body;
  body["width"] = comparison.width;
  body["height"] = comparison.height;
  body["maxError"] = comparison.max_error;
  body["meanError"] = comparison.mean_error;
  body["rmse"] = comparison.rmse;
  body["psnr"] = comparison.psnr ? Json(*comparison.psnr) : Json(nullptr);
  body["fractionOver1"] = comparison.fraction_over_1;
  body["fractionOver2"] = comparison.fraction_over_2;
  body["fractionOver8"] = comparison.fraction_over_8;
  if (comparison.worst)
    body["worstPixel"] = {{"x", comparison.worst->x},
                          {"y", comparison.worst->y},
                          {"a", levels_array(comparison.worst->a)},
                          {"b", levels_array(comparison.worst->b)}};
  else
    body["worstPixel"] = nullptr;
  return body;
}

class CompareRoute {
 public:
  explicit CompareRoute(Service& service) : service_(service) {}

  void post(const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader) {
    std::optional<std::string> text =
        read_json_body(req, res, reader, static_cast<std::size_t>(service_.options.max_body));
    if (!text) return;
    RequestContext& context = current_request();
    Clock::time_point parse_start = Clock::now();
    const Json body = Json::parse(*text, nullptr, false);  // no exceptions: discarded when malformed
    if (body.is_discarded()) {
      // The scene parser words malformed JSON (offset, line, column) for any text.
      ParseResult malformed = parse_scene_text(*text);
      if (malformed.problems.empty()) malformed.problems.push_back({"", "malformed_json", "the body is not JSON"});
      return send_problem(res, problem_for_scene(malformed.problems));
    }
    CompareRequest request = validate(body, service_.limits());
    context.parse_ms = ms_since(parse_start);
    service_.metrics.parse.observe(context.parse_ms / 1000);
    if (!request.problems.empty()) return send_problem(res, problem_for_request(request.problems));

    Clock::time_point deadline = context.start + std::chrono::milliseconds(service_.options.deadline_ms);
    auto obtain = [this, deadline](const Scene& scene) {
      std::string canonical = canonical_text(scene);
      std::string etag = image_etag(canonical);
      return obtain_image(service_, etag, std::move(canonical), scene.format, deadline);
    };
    // Two jobs at once: b on a helper thread (it may be the slow reference render).
    std::future<SceneImage> b_job = std::async(std::launch::async, obtain, std::cref(*request.b));
    SceneImage a = obtain(*request.a);
    SceneImage b = b_job.get();
    record_timings(service_, context, a);
    record_timings(service_, context, b);
    bool both_cached = a.source == ImageSourceKind::cache && b.source == ImageSourceKind::cache;
    context.cache = both_cached ? "hit" : "miss";
    for (const SceneImage* side : {&a, &b})
      if (!side->image) return send_problem(res, problem_for_outcome(side->outcome, service_.options.deadline_ms));

    DecodedImage decoded_a = decode_image(a.image->bytes), decoded_b = decode_image(b.image->bytes);
    if (decoded_a.channels != decoded_b.channels) {
      std::string message = "a decodes to " + std::to_string(decoded_a.channels) + " channels, b to " +
                            std::to_string(decoded_b.channels) + "; use one format for both";
      return send_problem(res, problem_for_request({{"/b/format", "size_mismatch", message}}));
    }
    Json response = metrics_json(compare_images(decoded_a, decoded_b));
    response["a"] = {{"triangles", a.image->triangles}};
    response["b"] = {{"triangles", b.image->triangles}};
    if (request.heatmap) response["heatmap"] = base64(encode_image(error_heatmap(decoded_a, decoded_b)));
    res.status = 200;
    res.set_header("Cache-Control", "no-store");
    res.set_content(response.dump(), "application/json");
  }

 private:
  Service& service_;
};

}  // namespace

void install_compare_routes(httplib::Server& server, Service& service) {
  auto route = std::make_shared<CompareRoute>(service);
  server.Post("/v1/compare", [route](const httplib::Request& req, httplib::Response& res,
                                     const httplib::ContentReader& reader) { route->post(req, res, reader); });
}

}  // namespace glint
