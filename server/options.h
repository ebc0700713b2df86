// `glint serve`'s settings: each flag also an environment variable
// (--max-body <-> GLINT_MAX_BODY); a flag beats the environment, which beats
// the default.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "renderer/image_io.h"
#include "server/import_child.h"

namespace glint {

enum class LogFormat { text, json };

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;
  int workers = 0;  // 0: one per core
  int worker_pipeline = 2;  // requests a worker may hold: 2 renders one while it encodes the other
  int queue = 64;
  std::int64_t max_body = 4 << 20;
  std::int64_t max_pixels = 4096LL * 4096LL;
  std::int64_t max_triangles = 4'000'000;
  std::int64_t max_objects = 10'000;
  std::int64_t cache_bytes = 256LL << 20;
  std::string web_root;  // empty: <source>/web if it exists, else ./web
  LogFormat log_format = LogFormat::text;
  int deadline_ms = 30'000;
  // Work units (renderer/reference_renderer.h, ReferenceCost) a reference
  // render may be estimated at; over it: 422 reference_too_costly.
  std::int64_t max_reference_cost = 500'000'000;
  // Bytes of a GL render's target (colour and depth per sample, resolve);
  // over it: 422 framebuffer_too_large. A llvmpipe worker peaks at ~250 MiB
  // + 3.6x its target (bench/largest_render_rss.sh), so 192 MiB lets two of
  // the largest at once fit a 2 GiB replica with its server.
  std::int64_t max_framebuffer_bytes = std::int64_t{192} << 20;
  int http_threads = 128;  // complete requests handled at once (slow clients hold none)
  // The connection guard (server/connection_guard.h): what one connection may cost.
  int max_connections = 1024;  // open at once; past it: 503 too_many_connections (clamped below the fd limit)
  // Bytes of request bodies being read or handled at once (a chunked body
  // counts as --max-body, its length unknown); past it: 503 too_busy. What
  // parsing can cost in sum is ~30x this. 0 before parsing: 4 x max_body.
  std::int64_t max_body_in_flight = 0;
  int max_head_bytes = 16 << 10;  // request line + headers; past it: 431
  int max_headers = 100;          // header fields; past it: 431
  int head_timeout_ms = 10'000;   // a whole request head, from its first byte; past it: 408
  int body_timeout_ms = 30'000;   // a whole body, from the end of its head; past it: 408
  int write_timeout_ms = 60'000;  // a whole response; past it the connection is closed
  int keep_alive_ms = 5'000;      // an idle keep-alive connection; then it is closed
  std::vector<std::string> allow_origins;  // CORS: exactly these origins (empty: CORS off)
  // The level an absent pngCompression means (Limits::default_png_compression);
  // a scene's own pngCompression wins. The CLI's default, so the bytes agree.
  int png_compression = EncodeOptions::kDefaultPngCompression;
  // The model store (docs/MODELS.md): its folder (empty: ModelStore::default_directory()),
  // the largest file POST /v1/models takes (413 past it), the store's budget (LRU past it).
  std::string model_dir;
  std::int64_t max_model_bytes = std::int64_t{64} << 20;
  std::int64_t model_store_bytes = std::int64_t{1} << 30;
  // What one import may add to its process's memory (server/import_child.h);
  // imports run one at a time per server. Past it: 422 import_memory_exceeded.
  std::int64_t max_import_memory = kDefaultMaxImportMemory;
};

struct OptionsHelp {};  // --help was asked for

// Reads argv ("glint", "serve", options...) and the environment. A string is an error
// message for the user.
std::variant<ServeOptions, OptionsHelp, std::string> parse_serve_options(
    int argc, char** argv, const std::map<std::string, std::string>& environment);

std::map<std::string, std::string> current_environment();
std::string serve_usage();

// The web root to serve: the option if given, else <source>/web, else ./web.
std::string resolve_web_root(const std::string& option);

}  // namespace glint
