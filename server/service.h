// What the HTTP handlers share: the settings, the worker pool, the image
// cache and the metrics. One per `glint serve` process.
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include "api/limits.h"
#include "server/image_cache.h"
#include "server/image_source.h"
#include "server/metrics.h"
#include "server/options.h"
#include "server/worker_pool.h"
#include "renderer/model_store.h"

namespace glint {

struct Service {
  explicit Service(ServeOptions serve_options)
      : options(std::move(serve_options)), cache(static_cast<std::size_t>(options.cache_bytes)) {}

  ServeOptions options;
  std::string web_root;  // absolute, symlinks resolved; empty: no web page
  std::unique_ptr<WorkerPool> pool;  // started once the port is bound
  ImageCache cache;
  RenderFlights flights;  // renders in flight by ETag (single-flight)
  Metrics metrics;
  // The model store (docs/MODELS.md); null if its folder cannot be made
  // (said on stderr; /v1/models answers 503).
  std::unique_ptr<ModelStore> models = open_model_store(options);
  static std::unique_ptr<ModelStore> open_model_store(const ServeOptions& options);
  // Held by the one import running (each may take --max-import-memory).
  std::timed_mutex importing;

  // The validator's limits: the flags, narrowed by what the GL reported.
  Limits limits() const;
  // The workers' renderer_identity() (server/etag.h), part of every ETag;
  // empty until a worker has said hello.
  std::string renderer_identity() const;
  GaugeSnapshot gauges() const;
};

}  // namespace glint
