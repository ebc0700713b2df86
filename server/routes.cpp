#include "server/routes.h"

#include <regex>

namespace glint {
namespace {

const RouteSpec kRoutes[] = {
    {"/v1/render", "/v1/render", "GET, HEAD, POST, OPTIONS", true},
    {"/v1/compare", "/v1/compare", "POST, OPTIONS", true},
    {"/v1/explain", "/v1/explain", "POST, OPTIONS", true},
    {"/v1/presets", "/v1/presets", "GET, HEAD, OPTIONS"},
    {"/v1/presets/{name}", "/v1/presets/([^/]+)", "GET, HEAD, OPTIONS"},
    {"/v1/info", "/v1/info", "GET, HEAD, OPTIONS"},
    {"/healthz", "/healthz", "GET, HEAD, OPTIONS"},
    {"/readyz", "/readyz", "GET, HEAD, OPTIONS"},
    {"/metrics", "/metrics", "GET, HEAD, OPTIONS"},
    {"/openapi.json", "/openapi.json", "GET, HEAD, OPTIONS"},
    {"/v1/models", "/v1/models", "GET, HEAD, POST, OPTIONS", true},
    {"/v1/models/{id}", "/v1/models/([^/]+)", "GET, HEAD, DELETE, OPTIONS"},
};

}  // namespace

const RouteSpec* match_route(const std::string& path) {
  static const std::vector<std::regex> patterns = [] {
    std::vector<std::regex> compiled;
    for (const RouteSpec& route : kRoutes) compiled.emplace_back(route.pattern);
    return compiled;
  }();
  for (std::size_t i = 0; i < patterns.size(); ++i)
    if (std::regex_match(path, patterns[i])) return &kRoutes[i];
  return nullptr;
}

bool route_allows(const RouteSpec& route, std::string_view method) {
  std::string_view allow = route.allow;
  while (!allow.empty()) {
    std::size_t comma = allow.find(", ");
    if (allow.substr(0, comma) == method) return true;
    if (comma == std::string_view::npos) break;
    allow.remove_prefix(comma + 2);
  }
  return false;
}

}  // namespace glint
