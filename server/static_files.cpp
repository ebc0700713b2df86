// GET / and the web page's files, from --web-root. Every path is resolved
// (symlinks included) and must stay inside the root: cpp-httplib's own
// set_mount_point follows symlinks out of it.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "server/request_context.h"
#include "server/routes.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

// The page's own scripts, styles and fetches only; images also from blob:
// (the rendered image) and data: (the empty favicon); no plugins, no framing.
constexpr const char* kPagePolicy =
    "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' blob: data:; connect-src 'self'; "
    "object-src 'none'; base-uri 'none'; form-action 'self'; frame-ancestors 'none'";

const char* mime_for(const fs::path& file) {
  static const std::pair<const char*, const char*> kTypes[] = {
      {".html", "text/html; charset=utf-8"}, {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"}, {".css", "text/css; charset=utf-8"},
      {".json", "application/json"}, {".svg", "image/svg+xml"}, {".png", "image/png"},
      {".ico", "image/x-icon"}, {".txt", "text/plain; charset=utf-8"}, {".wasm", "application/wasm"},
      {".map", "application/json"}, {".webmanifest", "application/manifest+json"}};
  std::string extension = file.extension().string();
  for (const auto& [suffix, mime] : kTypes)
    if (extension == suffix) return mime;
  return "application/octet-stream";
}

// The file inside `root` that `request_path` names, or empty.
fs::path resolve(const fs::path& root, const std::string& request_path) {
  if (root.empty() || request_path.empty() || request_path[0] != '/') return {};
  if (request_path.find('\0') != std::string::npos || request_path.find('\\') != std::string::npos) return {};
  fs::path relative = fs::path(request_path.substr(1)).lexically_normal();
  for (const fs::path& part : relative)
    if (part == "..") return {};
  std::error_code error;
  fs::path candidate = root / relative;
  if (fs::is_directory(candidate, error)) candidate /= "index.html";
  fs::path real = fs::canonical(candidate, error);  // resolves every symlink
  if (error) return {};
  auto [root_end, ignored] = std::mismatch(root.begin(), root.end(), real.begin(), real.end());
  if (root_end != root.end() || real == root) return {};
  if (!fs::is_regular_file(real, error)) return {};
  return real;
}

}  // namespace

void install_static_routes(httplib::Server& server, Service& service) {
  server.Get("/.*", [&service](const httplib::Request& req, httplib::Response& res) {
    current_request().route = "static";
    fs::path file = resolve(service.web_root, req.path);
    std::ifstream in;
    if (!file.empty()) in.open(file, std::ios::binary);
    if (file.empty() || !in) {
      send_problem(res, make_problem(404, "not_found", "Not Found", "no resource at " + req.path));
      return;
    }
    std::ostringstream content;
    content << in.rdbuf();
    res.set_header("Cache-Control", "no-cache");
    if (file.extension() == ".html") res.set_header("Content-Security-Policy", kPagePolicy);
    res.set_content(content.str(), mime_for(file));
  });
}

}  // namespace glint
