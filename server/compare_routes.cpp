// POST /v1/compare: {"a": <scene>, "b": <scene> | "reference", "heatmap": false}
// -> the error metrics of b against a in 8-bit units (renderer/compare.h).
// Both scenes are validated here (with the scene validator's helpers),
// rendered as two jobs of the worker pool (or found in the cache), and
// compared in this process strip by strip as they are decoded, so that no
// decoded image is ever held whole.
#include <array>
#include <future>
#include <span>
#include <string>

#include "api/canonical.h"
#include "api/parse.h"
#include "api/parse_internal.h"
#include "api/schema.h"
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

// Appends bytes to text as base64 (RFC 4648), in place: the heat map goes
// straight into the response body.
void append_base64(const std::vector<std::uint8_t>& bytes, std::string& text) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  text.reserve(text.size() + (bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t group = std::uint32_t{bytes[i]} << 16;
    if (i + 1 < bytes.size()) group |= std::uint32_t{bytes[i + 1]} << 8;
    if (i + 2 < bytes.size()) group |= bytes[i + 2];
    text += kAlphabet[group >> 18 & 63];
    text += kAlphabet[group >> 12 & 63];
    text += i + 1 < bytes.size() ? kAlphabet[group >> 6 & 63] : '=';
    text += i + 2 < bytes.size() ? kAlphabet[group & 63] : '=';
  }
}

// The request's one plain field; "a" and "b" are read by hand (custom).
struct CompareOptions {
  bool heatmap = false;
};

// The keys of a compare request, read by the scene validator's own helpers
// (api/parse_internal.h): unknown keys, wrong types and the problem cap are
// reported exactly as in a scene.
constexpr std::array<Field<CompareOptions>, 3> kCompareFields = {{
    {{.name = "a", .type = ValueType::object, .description = "the scene", .custom = true}},
    {{.name = "b",
      .type = ValueType::object,
      .description = "a second scene, or \"reference\" for a drawn by the reference renderer",
      .custom = true}},
    {{.name = "heatmap", .type = ValueType::boolean, .description = "also answer the error heat map"},
     &CompareOptions::heatmap},
}};

// A validated compare request: the two scenes and whether a heat map is wanted.
struct CompareRequest {
  std::optional<Scene> a, b;
  bool heatmap = false;
  std::vector<Problem> problems;
};

// One side's scene, its problems reported under its pointer ("/a/width").
std::optional<Scene> read_side(parsing::Context& ctx, const std::string& pointer, const Json& value) {
  ParseResult parsed = parse_scene(value, ctx.limits());
  for (Problem& problem : parsed.problems) ctx.report(pointer + problem.pointer, problem.code, std::move(problem.message));
  return std::move(parsed.scene);
}

void check_sizes(parsing::Context& ctx, const Scene& a, const Scene& b) {
  if (a.width == b.width && a.height == b.height) return;
  const std::string message = "expected b of a's size " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                              ", got " + std::to_string(b.width) + "x" + std::to_string(b.height);
  if (a.width != b.width) ctx.report("/b/width", "size_mismatch", message);
  if (a.height != b.height) ctx.report("/b/height", "size_mismatch", message);
}

CompareRequest validate(const Json& body, const Limits& limits) {
  CompareRequest request;
  parsing::Context ctx(limits, request.problems);
  if (!parsing::expect_object(ctx, "", body)) return request;
  CompareOptions options;
  bool b_is_reference = false;
  const std::vector<std::string_view> present = parsing::read_fields(
      ctx, "", body, std::span<const Field<CompareOptions>>(kCompareFields), options,
      [&](const Field<CompareOptions>& field, const Json& value, const std::string& pointer) {
        if (field.spec.name == "a") {
          request.a = read_side(ctx, pointer, value);
        } else if (value.is_object()) {
          request.b = read_side(ctx, pointer, value);
        } else if (value == "reference") {
          b_is_reference = true;
        } else if (value.is_string()) {
          ctx.report(pointer, "invalid_value",
                     "expected a scene or \"reference\", got " + parsing::describe(value));
        } else {
          parsing::report_wrong_type(ctx, pointer, "a scene (object) or \"reference\"", value);
        }
      });
  request.heatmap = options.heatmap;
  if (!parsing::contains(present, "a"))
    ctx.report("/a", "missing_field", "expected a scene (required), got nothing");
  if (!parsing::contains(present, "b"))
    ctx.report("/b", "missing_field", "expected a scene or \"reference\" (required), got nothing");
  if (b_is_reference && request.a) {  // a as it was validated, drawn by the reference renderer
    request.b = *request.a;
    request.b->renderer = RendererKind::reference;
  }
  if (request.problems.empty() && request.a && request.b) check_sizes(ctx, *request.a, *request.b);
  return request;
}

// 422 size_mismatch where that is the one kind of problem, else as a
// scene's problems (invalid_scene, or malformed_json).
ProblemDetails problem_for_request(const std::vector<Problem>& problems) {
  const std::string& code = problems.front().code;
  if (code == "size_mismatch") {
    ProblemDetails details = make_problem(422, code, "Images differ in size", problems.front().message);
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
    // The scene's own text parser: linear in the body, malformed JSON worded
    // with its line and column, duplicate keys, long keys and deep nesting refused.
    JsonParseResult parsed = parse_json_text(*text);
    if (!parsed.document) return send_problem(res, problem_for_scene(parsed.problems));
    CompareRequest request = validate(*parsed.document, service_.limits());
    context.parse_ms = ms_since(parse_start);
    service_.metrics.parse.observe(context.parse_ms / 1000);
    if (!request.problems.empty()) return send_problem(res, problem_for_request(request.problems));

    Clock::time_point deadline = context.start + std::chrono::milliseconds(service_.options.deadline_ms);
    auto obtain = [this, deadline](const Scene& scene) {
      return obtain_image(service_, image_etag(canonical_text(scene), service_.renderer_identity()), scene, deadline);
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

    EncodedComparison comparison = compare_encoded(a.image->bytes, b.image->bytes, request.heatmap);
    Json response = metrics_json(comparison.metrics);
    response["a"] = {{"triangles", a.image->triangles}};
    response["b"] = {{"triangles", b.image->triangles}};
    std::string answer = response.dump();
    if (request.heatmap) {  // appended in place: the heat map's base64 is the bulk of the body
      answer.pop_back();    // the object's closing brace
      answer += ",\"heatmap\":\"";
      append_base64(comparison.heatmap_png, answer);
      answer += "\"}";
      comparison.heatmap_png = {};
    }
    res.status = 200;
    res.set_header("Cache-Control", "no-store");
    res.set_header("Content-Type", "application/json");
    res.body = std::move(answer);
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
