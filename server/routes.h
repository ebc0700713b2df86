// The service's routes: the table the 405 check and the metrics labels read,
// and the functions that register each group's handlers.
#pragma once

#include <string>
#include <string_view>

#include <httplib.h>

#include "server/service.h"

namespace glint {

struct RouteSpec {
  const char* label;    // the metrics label and OpenAPI path: "/v1/presets/{name}"
  const char* pattern;  // what the path must match (a regex for httplib)
  const char* allow;    // the Allow header: methods this route answers
  bool reads_body = false;  // its POST reads a JSON body (others are left unread)
};

// The API route the path belongs to, or nullptr (static files, unknown).
const RouteSpec* match_route(const std::string& path);
bool route_allows(const RouteSpec& route, std::string_view method);

void install_render_routes(httplib::Server& server, Service& service);
void install_compare_routes(httplib::Server& server, Service& service);
void install_explain_routes(httplib::Server& server, Service& service);
void install_info_routes(httplib::Server& server, Service& service);
void install_static_routes(httplib::Server& server, Service& service);
void install_model_routes(httplib::Server& server, Service& service);  // model_routes.cpp

}  // namespace glint
