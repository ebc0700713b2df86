#include "server/worker_main.h"

#include <sys/prctl.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <string_view>
#include <cstdio>
#include <exception>
#include <limits>
#include <memory>

#include "api/parse.h"
#include "renderer/allocator.h"
#include "renderer/clock.h"
#include "renderer/error.h"
#include "renderer/image_io.h"
#include "renderer/model_store.h"
#include "renderer/reference_renderer.h"
#include "renderer/renderer.h"
#include "server/import_child.h"
#include "server/protocol.h"

namespace glint {
namespace {

using protocol::unix_ms_now;

// The HTTP process validated the scene against its (narrower) limits before
// sending it; here it is only re-read, so only GL's own limits apply.
Limits trusted_limits(const Renderer& renderer) {
  Limits limits = renderer.gl_limits();
  limits.max_pixels = std::int64_t{limits.max_width} * limits.max_height;
  limits.max_triangles = kNoTriangleLimit;
  limits.max_objects = std::numeric_limits<std::int64_t>::max();
  return limits;
}

// The store's models as the renderer draws them: fit applied from the
// store's bounds; the renderer reads a model's mesh only when its buffers are
// not cached already (a model removed since the HTTP process validated the
// scene is a render_failed).
Scene drawable(const Scene& scene, const ModelStore* store) {
  return store != nullptr ? with_model_fits(scene, *store) : scene;
}

protocol::RenderResponse render_one(Renderer& renderer, const Limits& limits, const ModelStore* store,
                                    const protocol::RenderRequest& request) {
  protocol::RenderResponse response;
  response.id = request.id;
  if (request.deadline_unix_ms != 0 && unix_ms_now() > request.deadline_unix_ms) {
    response.status = protocol::RenderStatus::too_late;
    return response;
  }
  ParseResult parsed = parse_scene_text(request.scene_text, limits);
  if (!parsed.ok()) {
    response.status = protocol::RenderStatus::invalid_scene;
    response.error = to_string(parsed.problems.front());
    return response;
  }
  // The deadline on this process's steady clock, for a cooperative stop.
  Clock::time_point deadline = Clock::time_point::max();
  if (request.deadline_unix_ms != 0)
    deadline = Clock::now() + std::chrono::milliseconds(request.deadline_unix_ms - unix_ms_now());
  try {
    RenderStats stats;
    Image image = renderer.render(drawable(*parsed.scene, store), &stats, deadline);
    Clock::time_point encode_start = Clock::now();
    response.image = encode_image(image, EncodeOptions{parsed.scene->png_compression});
    response.encode_ms = ms_since(encode_start);
    response.triangles = stats.triangles;
    response.render_ms = stats.timings.render_ms;
    response.readback_ms = stats.timings.readback_ms;
  } catch (const DeadlineExceeded& error) {
    response = {};
    response.id = request.id;
    response.status = protocol::RenderStatus::too_late;
    response.error = error.what();
  } catch (const std::exception& error) {
    response = {};
    response.id = request.id;
    response.status = protocol::RenderStatus::render_failed;
    response.error = error.what();
  }
  return response;
}

// The response as a frame; one that cannot be a frame (an image over the
// frame limit) becomes a render_failed answer saying so, never an exit.
std::string encode_response(const protocol::RenderResponse& response) {
  try {
    std::string encoded = protocol::encode(response);
    if (encoded.size() <= protocol::kMaxFrameBytes) return encoded;
  } catch (const std::exception&) {  // a field over the limit
  }
  protocol::RenderResponse failed;
  failed.id = response.id;
  failed.status = protocol::RenderStatus::render_failed;
  failed.error = "the encoded image is " + std::to_string(response.image.size()) +
                 " bytes, over the worker frame limit of " + std::to_string(protocol::kMaxFrameBytes);
  return protocol::encode(failed);
}

// `glint worker [--model-dir DIR]`: the store it reads models from and
// writes imports to; none given: no models.
std::unique_ptr<ModelStore> open_store(int argc, char** argv) {
  for (int i = 2; i + 1 < argc; ++i) {
    if (std::string_view(argv[i]) != "--model-dir") continue;
    try {
      return std::make_unique<ModelStore>(argv[i + 1]);
    } catch (const std::exception& error) {
      std::fprintf(stderr, "glint worker: %s\n", error.what());
    }
  }
  return nullptr;
}

// `--NAME N` among the worker's arguments, else `fallback`.
std::int64_t flag_value(int argc, char** argv, std::string_view name, std::int64_t fallback) {
  for (int i = 2; i + 1 < argc; ++i)
    if (std::string_view(argv[i]) == name) return std::strtoll(argv[i + 1], nullptr, 10);
  return fallback;
}

}  // namespace

int run_worker_command(int argc, char** argv) {
  // The HTTP process drains and then closes our socket on SIGINT/SIGTERM;
  // a Ctrl-C delivered to the whole process group must not cut a render short.
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
  std::signal(SIGPIPE, SIG_IGN);
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive a killed server
  // Whatever else the server had open (its listening socket, client
  // connections, other workers' sockets) is not ours to hold open.
  close_range(kWorkerFd + 1, ~0U, 0);

  keep_freed_memory();  // no page faults for each request's buffers

  protocol::Hello hello;
  hello.pid = getpid();
  std::unique_ptr<Renderer> renderer;
  try {
    renderer = std::make_unique<Renderer>();
    // Compile and first-draw the common programs before reporting ready, so
    // the first request is not the slow one (docs/PERFORMANCE.md: 192 ms
    // cold, 12 ms warm). GLINT_WARM_UP=0 skips it.
    const char* warm = std::getenv("GLINT_WARM_UP");
    if (warm == nullptr || std::string_view(warm) != "0") renderer->warm_up();
    hello.ok = true;
    hello.gl = renderer->info();
    hello.gl_limits = renderer->gl_limits();
  } catch (const std::exception& error) {
    hello.error = error.what();
  }
  if (!protocol::write_frame(kWorkerFd, protocol::encode(hello)) || !hello.ok) {
    std::fprintf(stderr, "glint worker %d: %s\n", static_cast<int>(hello.pid),
                 hello.ok ? "lost the server" : hello.error.c_str());
    return 1;
  }
  const std::unique_ptr<ModelStore> store = open_store(argc, argv);
  const std::int64_t max_import_memory = flag_value(argc, argv, "--max-import-memory", kDefaultMaxImportMemory);
  if (store) renderer->set_model_loader([&store](const std::string& id) { return store->load_mesh(id); });
  Limits limits = trusted_limits(*renderer);
  limits.models = store.get();
  try {
    while (std::optional<protocol::Frame> frame = protocol::read_frame(kWorkerFd)) {
      protocol::RenderResponse response =
          frame->type == protocol::MessageType::import_request
              ? import_in_child(store.get(), protocol::decode_import_request(frame->payload), max_import_memory)
              : render_one(*renderer, limits, store.get(), protocol::decode_render_request(frame->payload));
      if (!protocol::write_frame(kWorkerFd, encode_response(response))) break;
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "glint worker %d: %s\n", static_cast<int>(hello.pid), error.what());
    return 1;
  }
  return 0;  // the server closed its end: a normal shutdown
}

}  // namespace glint
