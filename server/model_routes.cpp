// /v1/models: upload, list, describe and delete model files (docs/MODELS.md).
// The HTTP process never parses a model: it hashes the bytes, answers a file
// it already stores, and sends a new one to a worker (server/worker_main.cpp),
// which imports it with Assimp and writes it to the shared store.
#include <algorithm>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "api/bundled_models.h"
#include "renderer/model_import.h"
#include "renderer/model_store.h"
#include "server/image_source.h"
#include "server/request_context.h"
#include "server/routes.h"

namespace glint {
namespace {

using Json = nlohmann::json;

bool store_ready(const Service& service, httplib::Response& res) {
  if (service.models) return true;
  send_problem(res, make_problem(503, "model_store_unavailable", "Model store unavailable",
                                 "the server's model directory could not be made (see its log and --model-dir)"));
  return false;
}

ProblemDetails unknown_model_problem(const std::string& id) {
  return make_problem(404, "unknown_model", "Unknown model",
                      "no stored model has the id \"" + id.substr(0, 80) +
                          "\" (ids are \"sha256:<64 hex>\" of the file; POST /v1/models the file to store it)");
}

// The format the request names: ?format=, else a model Content-Type, else
// ?filename='s ending; "" lets the worker sniff the bytes. nullopt: a
// ?format= that names none (the problem has been sent).
std::optional<std::string> requested_format(const httplib::Request& req, httplib::Response& res) {
  if (req.has_param("format")) {
    const std::string value = req.get_param_value("format");
    if (std::optional<ModelFormat> format = format_from_name(value)) return std::string(format_name(*format));
    ProblemDetails problem = make_problem(422, "unsupported_format", "Unsupported model format",
                                          "expected ?format= one of " + format_names() + ", got \"" +
                                              value.substr(0, 40) + "\"");
    problem.errors.push_back({"", "unsupported_format", problem.detail});
    send_problem(res, std::move(problem));
    return std::nullopt;
  }
  if (std::optional<ModelFormat> format = format_from_name(req.get_header_value("Content-Type")))
    return std::string(format_name(*format));
  const std::string filename = req.get_param_value("filename");
  if (const std::size_t dot = filename.rfind('.'); dot != std::string::npos)
    if (std::optional<ModelFormat> format = format_from_name(filename.substr(dot))) return std::string(format_name(*format));
  return std::string();
}

std::optional<std::string> read_model_body(const httplib::Request& req, const httplib::ContentReader& reader,
                                           httplib::Response& res, std::int64_t limit) {
  std::string body;
  // Content-Length, already held to the limit by the reactor: one allocation,
  // not a regrowth (and a copy of everything so far) at each doubling.
  if (req.has_header("Content-Length"))
    body.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(
        req.get_header_value<std::uint64_t>("Content-Length"), static_cast<std::uint64_t>(limit))));
  bool too_large = false;
  const bool read = reader([&](const char* data, std::size_t length) {
    if (static_cast<std::int64_t>(body.size() + length) > limit) return !(too_large = true);
    body.append(data, length);
    return true;
  });
  if (too_large || res.status == 413) {
    send_problem(res, make_problem(413, "model_too_large", "Content Too Large",
                                   "the model file is over this server's limit of " + std::to_string(limit) +
                                       " bytes (--max-model-bytes)"));
    close_after(res);
    return std::nullopt;
  }
  if (!read || body.empty()) {
    send_problem(res, make_problem(400, read ? "empty_body" : "unreadable_body", "Bad Request",
                                   read ? "expected the model file as the request body, got no bytes"
                                        : "the request body could not be read"));
    if (!read) close_after(res);
    return std::nullopt;
  }
  return body;
}

void answer_import(Service& service, httplib::Response& res, const RenderOutcome& outcome) {
  if (outcome.status == RenderOutcome::Status::worker_crashed)
    return send_problem(res, make_problem(422, "import_crashed", "Model import crashed",
                                          "the importer crashed on this file (its worker was replaced; nothing "
                                          "was stored): " + outcome.error));
  if (outcome.status != RenderOutcome::Status::ok)
    return send_problem(res, problem_for_outcome(outcome, service.options.deadline_ms));
  const Json answer = Json::parse(outcome.image.begin(), outcome.image.end(), nullptr, false);
  if (answer.contains("model")) {
    const Json& model = answer["model"];
    service.models->evict(model.value("id", ""));
    res.set_header("Location", "/v1/models/" + model.value("id", ""));
    return send_json(res, 201, model);
  }
  const Json problem = answer.value("problem", Json::object());
  const std::string code = problem.value("code", "invalid_model");
  ProblemDetails details = make_problem(422, code, "Model not imported", problem.value("message", "the import failed"));
  details.errors.push_back({"", code, details.detail});
  send_problem(res, std::move(details));
}

void post_model(Service& service, const httplib::Request& req, httplib::Response& res,
                const httplib::ContentReader& reader) {
  if (!store_ready(service, res)) return close_after(res);
  const std::optional<std::string> format = requested_format(req, res);
  if (!format) return close_after(res);
  std::optional<std::string> body = read_model_body(req, reader, res, service.options.max_model_bytes);
  if (!body) return;
  const std::string id = ModelStore::id_of(*body);
  if (std::optional<ModelInfo> stored = service.models->find(id)) {  // the same bytes: the same model
    res.set_header("Location", "/v1/models/" + id);
    return send_json(res, 200, info_json(*stored));
  }
  protocol::ImportRequest request;
  request.format = *format;
  request.file_bytes = std::move(*body);
  request.max_vertices = request.max_triangles = service.options.max_triangles;
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(service.options.deadline_ms);
  // One import at a time: each may take --max-import-memory. The next waits
  // for it within its own deadline.
  std::unique_lock importing(service.importing, std::defer_lock);
  if (!importing.try_lock_until(deadline))
    return send_problem(res, make_problem(503, "too_busy", "Service Unavailable",
                                          "another model import ran past this one's deadline (--deadline-ms); "
                                          "imports run one at a time, each held to --max-import-memory"));
  answer_import(service, res, service.pool->import_model(std::move(request), deadline));
}

}  // namespace

void install_model_routes(httplib::Server& server, Service& service) {
  server.Post("/v1/models", [&service](const httplib::Request& req, httplib::Response& res,
                                       const httplib::ContentReader& reader) { post_model(service, req, res, reader); });

  server.Get("/v1/models", [&service](const httplib::Request&, httplib::Response& res) {
    if (!store_ready(service, res)) return;
    Json models = Json::array();
    for (const ModelInfo& info : service.models->list()) models.push_back(info_json(info));
    send_json(res, 200, Json{{"models", models},
                         {"storeBytes", service.models->bytes()},
                         {"maxStoreBytes", service.models->max_bytes()}});
  });

  server.Get("/v1/models/([^/]+)", [&service](const httplib::Request& req, httplib::Response& res) {
    if (!store_ready(service, res)) return;
    const std::string id = req.matches[1];
    if (std::optional<ModelInfo> info = service.models->find(id)) return send_json(res, 200, info_json(*info));
    if (const BundledModel* bundled = find_bundled_model(id)) {  // built in, not stored: scenes may name it
      Json info = info_json(bundled->info);
      info["bundled"] = bundled->file_name;
      return send_json(res, 200, info);
    }
    send_problem(res, unknown_model_problem(id));
  });

  server.Delete("/v1/models/([^/]+)", [&service](const httplib::Request& req, httplib::Response& res) {
    if (!store_ready(service, res)) return;
    const std::string id = req.matches[1];
    if (service.models->remove(id)) {
      res.status = 204;
      return;
    }
    send_problem(res, unknown_model_problem(id));
  });
}

}  // namespace glint
