// What /v1/render and /v1/compare share: reading a JSON request body, and a
// scene's encoded image from the cache or a render worker. Identical renders
// asked for at once are one render (single-flight): the first request renders,
// the others wait for its image.
#pragma once

#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <httplib.h>

#include "api/scene.h"
#include "server/image_cache.h"
#include "server/problem.h"
#include "server/worker_pool.h"

namespace glint {

struct Service;
struct RequestContext;

// application/json, or any +json type, parameters (charset) allowed.
bool is_json_media_type(std::string value);

// The body of a POST that must be JSON, at most `limit` bytes (chunked
// bodies included). nullopt: the problem (415, 413, 400) has been sent.
std::optional<std::string> read_json_body(const httplib::Request& req, httplib::Response& res,
                                          const httplib::ContentReader& reader, std::size_t limit);

// How a scene's image was obtained.
enum class ImageSourceKind { cache, render, joined };

struct SceneImage {
  std::shared_ptr<const CachedImage> image;  // set exactly when outcome.status is ok
  RenderOutcome outcome;  // status, error and timings (zero on a cache hit); outcome.image is empty
  ImageSourceKind source = ImageSourceKind::render;
};

// Renders in flight by ETag, so that concurrent identical misses share one render.
class RenderFlights {
 public:
  // The flight to wait for; or an invalid future, and `lead` is set: the
  // render is this caller's, and it must call land() with the result.
  std::shared_future<SceneImage> join(const std::string& key, std::shared_ptr<std::promise<SceneImage>>& lead);
  void land(const std::string& key, const std::shared_ptr<std::promise<SceneImage>>& lead, const SceneImage& result);

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_future<SceneImage>> flights_;
};

// Why a reference render of the scene is refused before any work: its
// estimated cost (renderer/reference_renderer.h) over the server's budget
// (--max-reference-cost). Empty when it is not a reference render or fits.
std::string reference_cost_refusal(const Scene& scene, double budget);

// Why a GL render of the scene is refused before any work: its render target
// (render_target_bytes()) over the server's --max-framebuffer-bytes. Empty
// when it fits.
std::string framebuffer_refusal(const Scene& scene, std::int64_t budget);

// The image of a validated scene whose ETag is given:
// from the cache, from a render of the same ETag already in flight, or
// rendered by a worker (and then cached). A reference render over the cost
// budget is refused first (outcome too_costly), whether cached or not, so the
// same request always gets the same answer. Never throws.
SceneImage obtain_image(Service& service, const std::string& etag, const Scene& scene, Clock::time_point deadline);

// The problem+json for a render that failed (503 queue full, deadline or
// shutdown; 500 worker crash or render failure; 422 too costly).
ProblemDetails problem_for_outcome(const RenderOutcome& outcome, int deadline_ms);

// Adds the outcome's step timings to the request's Server-Timing and, for a
// render of its own, to the latency histograms.
void record_timings(Service& service, RequestContext& context, const SceneImage& result);

}  // namespace glint
