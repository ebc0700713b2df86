// The read-only routes: presets, info, health, readiness, metrics, OpenAPI.
#include <nlohmann/json.hpp>

#include "api/presets.h"
#include "server/cli_render.h"
#include "server/openapi.h"
#include "server/request_context.h"
#include "server/routes.h"
#include "server/text.h"
#include "server/version.h"

namespace glint {
namespace {

using Json = nlohmann::ordered_json;

// `glint info --json`'s document (server/cli_render.h), plus this server's
// body limit, version and workers.
Json service_info(const Service& service) {
  Limits limits = service.limits();
  std::optional<protocol::Hello> hello = service.pool->hello();
  Json info(info_json(hello ? hello->gl : GlInfo{}, limits));  // nlohmann::json to ordered
  if (!hello) info["egl"] = info["gl"] = nullptr;  // no worker has come up yet
  info["limits"]["maxBodyBytes"] = service.options.max_body;
  info["version"] = kVersion;
  Json workers = Json::array();
  for (const WorkerStatus& worker : service.pool->workers())
    workers.push_back({{"pid", worker.pid}, {"ready", worker.ready}, {"busy", worker.busy}, {"renders", worker.renders}});
  info["server"] = {{"workers", workers},
                    {"workerRestarts", service.pool->restarts()},
                    {"queueCapacity", service.pool->queue_capacity()},
                    {"deadlineMs", service.options.deadline_ms},
                    {"cacheMaxBytes", service.options.cache_bytes}};
  return info;
}

}  // namespace

void install_info_routes(httplib::Server& server, Service& service) {
  server.Get("/v1/presets", [](const httplib::Request&, httplib::Response& res) {
    Json presets = Json::array();
    for (const PresetInfo& preset : list_presets())
      presets.push_back({{"name", preset.name},
                         {"title", preset.title},
                         {"description", preset.description},
                         {"href", "/v1/presets/" + preset.name}});
    send_json(res, 200, presets);
  });

  server.Get("/v1/presets/([^/]+)", [](const httplib::Request& req, httplib::Response& res) {
    std::string name = req.matches[1];
    if (std::optional<nlohmann::json> scene = preset_scene(name)) {
      res.set_content(scene->dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n", "application/json");
      return;
    }
    send_problem(res, unknown_preset_problem(name));
  });

  server.Get("/v1/info", [&service](const httplib::Request&, httplib::Response& res) {
    send_json(res, 200, service_info(service));
  });

  server.Get("/healthz", [](const httplib::Request&, httplib::Response& res) {
    send_json(res, 200, Json{{"status", "ok"}});
  });

  server.Get("/readyz", [&service](const httplib::Request&, httplib::Response& res) {
    GaugeSnapshot gauges = service.gauges();
    if (service.pool->ready()) {
      send_json(res, 200, Json{{"status", "ready"}, {"workers", gauges.workers}, {"workersReady", gauges.workers_ready}});
      return;
    }
    send_problem(res, make_problem(503, "not_ready", "Not ready",
                                   std::to_string(gauges.workers_ready) + " of " +
                                       counted(gauges.workers, "render worker") + " ready",
                                   1));
  });

  server.Get("/metrics", [&service](const httplib::Request&, httplib::Response& res) {
    std::string text = service.metrics.prometheus_text(service.gauges());
    res.set_content(text, "text/plain; version=0.0.4; charset=utf-8");
  });

  server.Get("/openapi.json", [&service](const httplib::Request&, httplib::Response& res) {
    send_json(res, 200, openapi_document(service.limits(), service.options.max_body), "application/json");
  });
}

}  // namespace glint
