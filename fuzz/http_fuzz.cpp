// libFuzzer target: raw bytes as one client connection would send them
// (pipelined requests included) through glint serve's request path up to the
// worker pool: HttpServer::serve_buffer() runs the head checks (server/
// connection_guard.h) and cpp-httplib's process_request() with an in-memory
// stream, so routing, the hooks, body reading, the scene validator, the
// canonical form, the ETag and the image cache all run; no socket.
//
// The pool is a fake: one that has been shut down, so a render that gets that
// far is answered 503 shutting_down at once (rendering is the renderer's
// fuzz test's job, tests/renderer/render_fuzz_test.cpp).
//
// Invariants, each a crash (a finding) when broken: no crash (ASan, UBSan),
// no uncaught exception; every response glint writes has a status line, and
// none is a 500 (an exception or a bug on the request path: with the workers
// out of the way, every answer is the client's fault (4xx) or the fake
// pool's 503).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>

#include "server/http_server.h"
#include "server/service.h"
#include "server/worker_pool.h"

namespace {

struct Harness {
  glint::Service service{options()};
  std::unique_ptr<glint::HttpServer> server;

  Harness() {
    service.web_root = GLINT_SOURCE_DIR "/web";  // the static files route too
    service.pool = std::make_unique<glint::WorkerPool>(glint::WorkerPoolOptions{
        .workers = 1, .queue_capacity = 4, .executable = "/nonexistent/glint-fuzz-has-no-worker"});
    service.pool->shutdown();
    server = std::make_unique<glint::HttpServer>(service);
  }

  static glint::ServeOptions options() {
    glint::ServeOptions options;
    options.workers = 1;
    options.max_body = 1 << 20;  // the fuzzer's inputs are smaller; keeps -rss_limit_mb honest
    options.cache_bytes = 16 << 20;
    return options;
  }
};

[[noreturn]] void finding(const char* what, std::string_view input, const std::string& output) {
  std::fprintf(stderr, "http_fuzz: %s\n--- request (%zu bytes)\n%.*s\n--- response\n%s\n", what, input.size(),
               static_cast<int>(std::min<std::size_t>(input.size(), 2000)), input.data(),
               output.substr(0, 2000).c_str());
  std::abort();
}

// Every "HTTP/1.x NNN " that starts a response in the output.
void check_responses(std::string_view input, const std::string& output) {
  std::size_t at = 0;
  if (!output.empty() && output.compare(0, 5, "HTTP/") != 0) finding("output does not start with a status line", input, output);
  while ((at = output.find("HTTP/1.", at)) != std::string::npos) {
    if (at + 12 > output.size()) break;
    const bool line_start = at == 0 || output[at - 1] == '\n';
    if (line_start && output[at + 8] == ' ' && output.compare(at + 9, 3, "500") == 0)
      finding("a 500 on the request path", input, output);
    at += 7;
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // The access log: one line per request, to stdout. libFuzzer reports on stderr.
  if (std::freopen("/dev/null", "w", stdout) == nullptr) std::abort();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Harness harness;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::string output = harness.server->serve_buffer(input);
  check_responses(input, output);
  return 0;
}
