#include "server/image_source.h"

#include <cctype>
#include <cmath>

#include "renderer/clock.h"
#include "renderer/image_io.h"
#include "renderer/reference_renderer.h"
#include "server/request_context.h"
#include "server/service.h"

namespace glint {

bool is_json_media_type(std::string value) {
  value = value.substr(0, value.find(';'));
  while (!value.empty() && value.back() == ' ') value.pop_back();
  for (char& c : value) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return value == "application/json" || (value.rfind("application/", 0) == 0 && value.size() > 5 &&
                                          value.compare(value.size() - 5, 5, "+json") == 0);
}

std::optional<std::string> read_json_body(const httplib::Request& req, httplib::Response& res,
                                          const httplib::ContentReader& reader, std::size_t limit) {
  std::string type = req.get_header_value("Content-Type");
  if (!is_json_media_type(type)) {
    // curl -d sends application/x-www-form-urlencoded unless told otherwise.
    const std::string found = type.empty() ? std::string("no Content-Type header")
                                           : "Content-Type \"" + type.substr(0, 100) + (type.size() > 100 ? "…" : "") + "\"";
    std::string message = "expected the header Content-Type: application/json, got " + found;
    if (type.rfind("application/x-www-form-urlencoded", 0) == 0 || type.empty())
      message += " (curl -d sends application/x-www-form-urlencoded: add -H 'Content-Type: application/json', "
                 "or use curl --json)";
    send_problem(res, make_problem(415, "unsupported_media_type", "Unsupported Media Type", message));
    res.set_header("Accept-Post", "application/json");
    close_after(res);  // the body is left unread
    return std::nullopt;
  }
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
    return std::nullopt;
  }
  if (!read) {
    send_problem(res, make_problem(400, "unreadable_body", "Bad Request", "the request body could not be read"));
    close_after(res);
    return std::nullopt;
  }
  return body;
}

std::shared_future<SceneImage> RenderFlights::join(const std::string& key,
                                                   std::shared_ptr<std::promise<SceneImage>>& lead) {
  std::lock_guard lock(mutex_);
  if (auto it = flights_.find(key); it != flights_.end()) return it->second;
  lead = std::make_shared<std::promise<SceneImage>>();
  flights_.emplace(key, lead->get_future().share());
  return {};
}

void RenderFlights::land(const std::string& key, const std::shared_ptr<std::promise<SceneImage>>& lead,
                         const SceneImage& result) {
  std::lock_guard lock(mutex_);
  flights_.erase(key);  // later requests find the cache (or render again after a failure)
  lead->set_value(result);
}

std::string reference_cost_refusal(const Scene& scene, double budget) {
  if (scene.renderer != RendererKind::reference) return {};
  const ReferenceCost cost = estimate_reference_cost(scene);
  if (cost.units() <= budget) return {};
  const auto millions = [](double units) { return std::to_string(static_cast<long long>(std::ceil(units / 1e6))); };
  return "a reference render of this scene is estimated at " + millions(cost.units()) +
         "M work units (width x height x 64 sub-samples = " + millions(cost.rays) + "M rays, x " +
         std::to_string(static_cast<long long>(std::ceil(cost.per_ray))) +
         " per ray for its objects and lights), over this server's budget of " + millions(budget) +
         "M (--max-reference-cost); reduce width and height, the number of objects or triangles, "
         "or the lights, or use \"renderer\": \"gl\"";
}

std::string framebuffer_refusal(const Scene& scene, std::int64_t budget) {
  const std::size_t bytes = render_target_bytes(scene);
  if (bytes <= static_cast<std::size_t>(budget)) return {};
  const auto mib = [](double value) { return std::to_string(static_cast<long long>(std::ceil(value / (1 << 20)))); };
  return "a " + std::to_string(scene.width) + "x" + std::to_string(scene.height) + " render with samples " +
         std::to_string(scene.samples) + " needs a " + mib(static_cast<double>(bytes)) +
         " MiB render target (colour and depth per sample), over this server's limit of " +
         mib(static_cast<double>(budget)) + " MiB (--max-framebuffer-bytes); reduce samples, width and height, "
         "or use format png rather than png16 or exr";
}

SceneImage obtain_image(Service& service, const std::string& etag, const Scene& scene, Clock::time_point deadline) {
  SceneImage result;
  if (std::string refusal = framebuffer_refusal(scene, service.options.max_framebuffer_bytes); !refusal.empty()) {
    result.outcome.status = RenderOutcome::Status::too_large;
    result.outcome.error = std::move(refusal);
    return result;
  }
  if (std::string refusal = reference_cost_refusal(scene, static_cast<double>(service.options.max_reference_cost));
      !refusal.empty()) {
    result.outcome.status = RenderOutcome::Status::too_costly;
    result.outcome.error = std::move(refusal);
    return result;
  }
  const ImageFormat format = scene.format;
  const auto cached = [&](bool counted) {
    result.image = service.cache.find(etag, counted);
    if (result.image) result.source = ImageSourceKind::cache;
    return result.image != nullptr;
  };
  if (cached(true)) return result;
  std::shared_ptr<std::promise<SceneImage>> lead;
  std::shared_future<SceneImage> flight = service.flights.join(etag, lead);
  if (!lead) {
    Clock::time_point waiting = Clock::now();
    if (flight.wait_until(deadline) != std::future_status::ready) {
      result.outcome.status = RenderOutcome::Status::deadline_exceeded;
      result.outcome.error = "the same scene's render, in flight for another request, did not finish in time";
      result.source = ImageSourceKind::joined;
      return result;
    }
    result = flight.get();
    result.source = ImageSourceKind::joined;
    // This request spent its time waiting, not rendering: count it as queue.
    result.outcome.queue_ms = ms_since(waiting);
    result.outcome.render_ms = result.outcome.readback_ms = result.outcome.encode_ms = 0;
    return result;
  }
  // A flight may have landed between the lookup above and join(): it cached
  // its image before it left, so look again before rendering it twice (the
  // request stays counted as the miss it first was).
  if (cached(false)) {
    service.flights.land(etag, lead, result);
    return result;
  }
  try {
    RenderOutcome outcome = service.pool->render(scene, deadline);
    if (outcome.status == RenderOutcome::Status::ok) {
      auto image = std::make_shared<CachedImage>();
      image->bytes = std::move(outcome.image);
      image->mime_type = std::string(mime_type(format));
      image->triangles = outcome.triangles;
      service.cache.insert(etag, image);
      result.image = std::move(image);
    }
    outcome.image.clear();
    result.outcome = std::move(outcome);
  } catch (const std::exception& error) {  // never leave the followers waiting
    result.outcome.status = RenderOutcome::Status::render_failed;
    result.outcome.error = error.what();
  }
  service.flights.land(etag, lead, result);
  return result;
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
    case Status::too_costly: {
      ProblemDetails problem = make_problem(422, "reference_too_costly", "Reference render too costly", outcome.error);
      problem.errors.push_back({"/renderer", "reference_too_costly", outcome.error});
      return problem;
    }
    case Status::too_large: {
      ProblemDetails problem = make_problem(422, "framebuffer_too_large", "Render target too large", outcome.error);
      problem.errors.push_back({"/samples", "framebuffer_too_large", outcome.error});
      return problem;
    }
    case Status::worker_crashed:
      return make_problem(500, "worker_crashed", "Render worker crashed",
                          outcome.error + "; the worker was replaced and the server keeps serving");
    case Status::render_failed:
    case Status::ok:
      break;
  }
  return make_problem(500, "render_failed", "Render failed", outcome.error);
}

void record_timings(Service& service, RequestContext& context, const SceneImage& result) {
  const RenderOutcome& outcome = result.outcome;
  context.queue_ms += outcome.queue_ms;
  context.render_ms += outcome.render_ms;
  context.readback_ms += outcome.readback_ms;
  context.encode_ms += outcome.encode_ms;
  if (result.source != ImageSourceKind::render) return;
  service.metrics.queue.observe(outcome.queue_ms / 1000);
  if (outcome.status != RenderOutcome::Status::ok) return;
  service.metrics.render.observe(outcome.render_ms / 1000);
  service.metrics.readback.observe(outcome.readback_ms / 1000);
  service.metrics.encode.observe(outcome.encode_ms / 1000);
}

}  // namespace glint
