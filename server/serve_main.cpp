#include "server/serve_main.h"

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <filesystem>
#include <iostream>
#include <thread>

#include "renderer/allocator.h"
#include "server/http_server.h"
#include "server/service.h"
#include "server/text.h"

namespace glint {
namespace {

// Blocks SIGINT/SIGTERM in every thread (threads inherit the mask) so that
// one thread can sigwait() for them; SIGPIPE from a vanished client is
// ignored (cpp-httplib writes without MSG_NOSIGNAL).
sigset_t take_over_signals() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  ::signal(SIGPIPE, SIG_IGN);
  return signals;
}

std::string canonical_web_root(const std::string& option) {
  std::error_code error;
  std::filesystem::path root = std::filesystem::canonical(resolve_web_root(option), error);
  if (error || !std::filesystem::is_directory(root, error)) return "";
  return root.string();
}

}  // namespace

int run_serve_command(int argc, char** argv) {
  auto parsed = parse_serve_options(argc, argv, current_environment());
  if (std::holds_alternative<OptionsHelp>(parsed)) {
    std::cout << serve_usage();
    return 0;
  }
  if (const std::string* error = std::get_if<std::string>(&parsed)) {
    std::cerr << "glint serve: " << *error << '\n';
    return 2;
  }
  sigset_t signals = take_over_signals();
  // The PNGs that come back from the workers are fresh buffers of up to a few
  // hundred KB per request: keep freed memory here too (the worker round trip
  // at 1024x1024 measured 1.02 ms without, 0.47 ms with; docs/PERFORMANCE.md).
  keep_freed_memory();

  // Set up: bind first (a taken port fails fast), then start the workers.
  Service service(std::get<ServeOptions>(parsed));
  service.web_root = canonical_web_root(service.options.web_root);
  if (service.web_root.empty())
    std::cerr << "glint serve: no web root at \"" << resolve_web_root(service.options.web_root)
              << "\"; GET / will answer 404\n";
  HttpServer server(service);
  if (auto error = server.bind()) {
    std::cerr << "glint serve: " << *error << '\n';
    return 1;
  }
  WorkerPoolOptions pool_options{.workers = service.options.workers,
                                 .queue_capacity = static_cast<std::size_t>(service.options.queue),
                                 .pipeline = service.options.worker_pipeline};
  if (service.models)
    pool_options.arguments.insert(pool_options.arguments.end(),
                                  {"--model-dir", service.models->directory(), "--max-import-memory",
                                   std::to_string(service.options.max_import_memory)});
  service.pool = std::make_unique<WorkerPool>(pool_options);
  std::cout << "glint serve: listening on http://" << service.options.host << ':' << server.port() << " with "
            << counted(service.options.workers, "render worker") << std::endl;

  // Run until SIGINT/SIGTERM: then stop accepting, answer what the kernel
  // had queued and every partial request 503 shutting_down, let requests
  // already read finish (Connection: close), and return once all are closed.
  std::atomic<bool> served{false};
  std::thread signal_waiter([&] {
    int signal_number = 0;
    sigwait(&signals, &signal_number);
    if (served) return;
    std::cerr << "glint serve: " << (signal_number == SIGINT ? "SIGINT" : "SIGTERM")
              << ": draining (queued and partial requests get 503 shutting_down; requests read are served)\n";
    while (!server.running() && !served) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    server.stop();
  });
  bool listened = server.run();

  // Shut down: the workers drain and exit on EOF.
  served = true;
  pthread_kill(signal_waiter.native_handle(), SIGTERM);  // wakes the waiter if no signal came
  signal_waiter.join();
  service.pool->shutdown();
  std::cerr << "glint serve: stopped\n";
  return listened ? 0 : 1;
}

}  // namespace glint
