// POST /v1/explain: {"scene": <scene>, "x": X, "y": Y} -> every term of the
// lighting equation at pixel (x, y) (top-left origin), computed in double by
// the reference path (renderer/explain.h), beside the 8-bit value of the
// scene's GL image there: rendered by a worker of the pool (or found in the
// cache, under the deadline) as /v1/render would, and decoded here.
#include <array>
#include <span>
#include <string>

#include "api/canonical.h"
#include "api/parse.h"
#include "api/parse_internal.h"
#include "api/schema.h"
#include "renderer/clock.h"
#include "renderer/explain.h"
#include "renderer/image_io.h"
#include "renderer/reference_renderer.h"
#include "server/etag.h"
#include "server/explain_json.h"
#include "server/image_source.h"
#include "server/request_context.h"
#include "server/routes.h"

namespace glint {
namespace {

using Json = nlohmann::ordered_json;

struct ExplainOptions {
  int x = -1, y = -1;
};

// Read by the scene validator's own helpers: unknown keys, wrong types and
// the problem cap are reported exactly as in a scene.
constexpr std::array<Field<ExplainOptions>, 3> kExplainFields = {{
    {{.name = "scene", .type = ValueType::object, .description = "the scene", .custom = true}},
    {{.name = "x", .type = ValueType::integer, .description = "the pixel's column, 0 at the left", .min = 0},
     &ExplainOptions::x},
    {{.name = "y", .type = ValueType::integer, .description = "the pixel's row, 0 at the top", .min = 0},
     &ExplainOptions::y},
}};

struct ExplainRequest {
  std::optional<Scene> scene;
  int x = -1, y = -1;
  std::vector<Problem> problems;
};

void check_inside(parsing::Context& ctx, const char* pointer, int value, int size, const char* dimension) {
  if (value < size) return;
  ctx.report(pointer, "out_of_range",
             "expected a pixel inside the image: below the scene's " + std::string(dimension) + " (" +
                 std::to_string(size) + "), got " + std::to_string(value));
}

ExplainRequest validate(const Json& body, const Limits& limits) {
  ExplainRequest request;
  parsing::Context ctx(limits, request.problems);
  if (!parsing::expect_object(ctx, "", body)) return request;
  ExplainOptions options;
  const std::vector<std::string_view> present = parsing::read_fields(
      ctx, "", body, std::span<const Field<ExplainOptions>>(kExplainFields), options,
      [&](const Field<ExplainOptions>&, const Json& value, const std::string& pointer) {
        ParseResult parsed = parse_scene(value, ctx.limits());
        for (Problem& problem : parsed.problems)
          ctx.report(pointer + problem.pointer, problem.code, std::move(problem.message));
        request.scene = std::move(parsed.scene);
      });
  for (const char* name : {"scene", "x", "y"})
    if (!parsing::contains(present, name))
      ctx.report(std::string("/") + name, "missing_field",
                 std::string("expected ") + (name[0] == 's' ? "a scene" : "a pixel coordinate") +
                     " (required), got nothing");
  request.x = options.x;
  request.y = options.y;
  if (request.problems.empty() && request.scene) {
    check_inside(ctx, "/x", request.x, request.scene->width, "width");
    check_inside(ctx, "/y", request.y, request.scene->height, "height");
  }
  return request;
}

ProblemDetails problem_for_request(const std::vector<Problem>& problems) {
  ProblemDetails details = problem_for_scene(problems);
  details.detail = std::to_string(problems.size()) + (problems.size() == 1 ? " problem" : " problems") +
                   " in the explain request; see errors (first: " + to_string(problems.front()) + ")";
  return details;
}

// The explanation's own cost: one ray, and the bounding volumes of the
// scene's triangle objects (as a reference render builds them). Held to the
// reference renderer's budget like a render.
std::string explain_cost_refusal(const Scene& scene, double budget) {
  const ReferenceCost cost = estimate_reference_cost(scene, 1);
  if (cost.setup + cost.per_ray <= budget) return {};
  return "explaining a pixel of this scene is estimated at " +
         std::to_string(static_cast<long long>(std::ceil((cost.setup + cost.per_ray) / 1e6))) +
         "M work units (the triangle objects' bounding volumes), over this server's budget of " +
         std::to_string(static_cast<long long>(std::ceil(budget / 1e6))) + "M (--max-reference-cost)";
}

class ExplainRoute {
 public:
  explicit ExplainRoute(Service& service) : service_(service) {}

  void post(const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader) {
    std::optional<std::string> text =
        read_json_body(req, res, reader, static_cast<std::size_t>(service_.options.max_body));
    if (!text) return;
    RequestContext& context = current_request();
    const Clock::time_point parse_start = Clock::now();
    JsonParseResult parsed = parse_json_text(*text);
    if (!parsed.document) return send_problem(res, problem_for_scene(parsed.problems));
    ExplainRequest request = validate(*parsed.document, service_.limits());
    context.parse_ms = ms_since(parse_start);
    service_.metrics.parse.observe(context.parse_ms / 1000);
    if (!request.problems.empty()) return send_problem(res, problem_for_request(request.problems));
    const Scene& scene = *request.scene;
    if (std::string refusal = explain_cost_refusal(scene, static_cast<double>(service_.options.max_reference_cost));
        !refusal.empty())
      return send_problem(res, make_problem(422, "reference_too_costly", "Explanation too costly", refusal));

    // The GL image first, through the pool (its deadline, its queue), then the explanation here.
    const Scene gl = gl_scene_for_explain(scene);
    const Clock::time_point deadline = context.start + std::chrono::milliseconds(service_.options.deadline_ms);
    SceneImage image = obtain_image(service_, image_etag(canonical_text(gl), service_.renderer_identity()), gl, deadline);
    record_timings(service_, context, image);
    context.cache = image.source == ImageSourceKind::cache ? "hit" : "miss";
    if (!image.image) return send_problem(res, problem_for_outcome(image.outcome, service_.options.deadline_ms));
    const DecodedImage decoded = decode_image(image.image->bytes);
    std::array<int, 4> pixel{0, 0, 0, 255};
    const std::size_t at = (static_cast<std::size_t>(request.y) * static_cast<std::size_t>(decoded.width) +
                            static_cast<std::size_t>(request.x)) * static_cast<std::size_t>(decoded.channels);
    for (int k = 0; k < decoded.channels && k < 4; ++k)
      pixel[static_cast<std::size_t>(k)] = static_cast<int>(std::lround(decoded.pixels[at + static_cast<std::size_t>(k)] * 255));

    const PixelExplanation explanation = explain_pixel(scene, request.x, request.y);
    res.status = 200;
    res.set_header("Cache-Control", "no-store");
    res.set_header("Content-Type", "application/json");
    res.body = explain_json(scene, explanation, pixel).dump();
  }

 private:
  Service& service_;
};

}  // namespace

void install_explain_routes(httplib::Server& server, Service& service) {
  auto route = std::make_shared<ExplainRoute>(service);
  server.Post("/v1/explain", [route](const httplib::Request& req, httplib::Response& res,
                                     const httplib::ContentReader& reader) { route->post(req, res, reader); });
}

}  // namespace glint
