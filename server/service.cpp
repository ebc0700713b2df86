#include "server/service.h"

#include <algorithm>
#include <chrono>

#include <iostream>

#include "server/etag.h"

namespace glint {

Limits Service::limits() const {
  Limits limits;
  limits.max_pixels = options.max_pixels;
  limits.max_triangles = options.max_triangles;
  limits.max_objects = options.max_objects;
  limits.default_png_compression = options.png_compression;
  limits.models = models.get();
  if (const std::optional<Limits> gl_limits = pool ? pool->gl_limits() : std::nullopt) {
    const Limits& gl = *gl_limits;
    limits.max_width = std::min(limits.max_width, gl.max_width);
    limits.max_height = std::min(limits.max_height, gl.max_height);
    limits.max_pixels = std::min(limits.max_pixels, gl.max_pixels);
    limits.max_samples = std::min(limits.max_samples, gl.max_samples);
  }
  return limits;
}

std::unique_ptr<ModelStore> Service::open_model_store(const ServeOptions& options) {
  const std::string directory = options.model_dir.empty() ? ModelStore::default_directory() : options.model_dir;
  try {
    return std::make_unique<ModelStore>(directory, options.model_store_bytes);
  } catch (const std::exception& error) {
    std::cerr << "glint serve: " << error.what() << "; POST /v1/models will answer 503\n";
    return nullptr;
  }
}

std::string Service::renderer_identity() const {
  // A request that comes before the first worker's hello waits for it (at
  // most 10 s, a worker's start), rather than take an ETag without the
  // identity that would change once the hello came.
  const std::optional<protocol::Hello> hello =
      pool ? pool->wait_hello(Clock::now() + std::chrono::seconds(10)) : std::nullopt;
  return hello ? glint::renderer_identity(hello->gl) : std::string();
}

GaugeSnapshot Service::gauges() const {
  GaugeSnapshot gauges;
  if (pool) {
    gauges.queue_depth = pool->queue_depth();
    gauges.queue_capacity = pool->queue_capacity();
    gauges.renders_in_flight = pool->in_flight();
    gauges.worker_restarts = pool->restarts();
    for (const WorkerStatus& worker : pool->workers()) {
      ++gauges.workers;
      gauges.workers_ready += worker.ready ? 1 : 0;
    }
  }
  gauges.cache_hits = cache.hits();
  gauges.cache_misses = cache.misses();
  gauges.cache_bytes = cache.bytes();
  gauges.cache_entries = cache.entries();
  gauges.cache_max_bytes = cache.max_bytes();
  return gauges;
}

}  // namespace glint
