#include "server/worker_main.h"

#include <poll.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdlib>
#include <string_view>
#include <cstdio>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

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

// The store's models as the renderer draws them: fit applied from the
// store's bounds; the renderer reads a model's mesh only when its buffers are
// not cached already (a model removed since the HTTP process validated the
// scene is a render_failed).
Scene drawable(const Scene& scene, const ModelStore* store) {  // store may be null
  return with_model_fits(scene, store);
}

// A request half served: the GL thread's part (parse, render, readback)
// with the image the encode thread turns into the response's bytes; with no
// image, a response already complete (an error, an import's answer).
struct Rendered {
  protocol::RenderResponse response;
  std::optional<Image> image;
  int png_compression = EncodeOptions::kDefaultPngCompression;
};

// The HTTP process validated the scene (against its limits and models)
// before it sent it: here it is decoded, not parsed again.
Rendered render_one(Renderer& renderer, const ModelStore* store, const protocol::RenderRequest& request) {
  Rendered rendered;
  protocol::RenderResponse& response = rendered.response;
  response.id = request.id;
  if (request.deadline_unix_ms != 0 && unix_ms_now() > request.deadline_unix_ms) {
    response.status = protocol::RenderStatus::too_late;
    return rendered;
  }
  std::optional<Scene> scene;
  try {
    scene = protocol::decode_scene(request.scene);
  } catch (const std::exception& error) {
    response.status = protocol::RenderStatus::invalid_scene;
    response.error = error.what();
    return rendered;
  }
  // The deadline on this process's steady clock, for a cooperative stop.
  Clock::time_point deadline = Clock::time_point::max();
  if (request.deadline_unix_ms != 0)
    deadline = Clock::now() + std::chrono::milliseconds(request.deadline_unix_ms - unix_ms_now());
  try {
    RenderStats stats;
    rendered.image = renderer.render(drawable(*scene, store), &stats, deadline);
    rendered.png_compression = scene->png_compression;
    response.triangles = stats.triangles;
    response.render_ms = stats.timings.render_ms;
    response.readback_ms = stats.timings.readback_ms;
  } catch (const DeadlineExceeded& error) {
    response.status = protocol::RenderStatus::too_late;
    response.error = error.what();
  } catch (const std::exception& error) {
    response.status = protocol::RenderStatus::render_failed;
    response.error = error.what();
  }
  return rendered;
}

// The encode thread's part: the image into PNG or EXR bytes (the same
// encode_image() call as the CLI's, so the same bytes).
protocol::RenderResponse encode_one(Rendered rendered) {
  protocol::RenderResponse response = std::move(rendered.response);
  if (!rendered.image) return response;
  try {
    Clock::time_point encode_start = Clock::now();
    response.image = encode_image(*rendered.image, EncodeOptions{rendered.png_compression});
    response.encode_ms = ms_since(encode_start);
  } catch (const std::exception& error) {
    const std::uint64_t id = response.id;
    response = {};
    response.id = id;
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

// The GL thread's results on their way to the encode thread, one at a
// time: while the encode thread encodes and writes request N, the GL thread
// renders N+1 and then waits here until N+1 is taken (depth 1). One queue
// place and one thread taking from it: responses leave in request order.
// When nothing is waiting, the encode thread has written all it took, and no
// next request has arrived, the GL thread encodes and writes the result
// itself (idle()): a lone request pays no hand-over between threads,
// and its pixels are encoded where they are still in cache.
class Handoff {
 public:
  // True when the encode thread holds nothing and nothing waits: the GL
  // thread may then write a response itself and stay in order.
  bool idle() {
    std::lock_guard lock(mutex_);
    return !waiting_ && !busy_ && !stopped_;
  }
  // Waits while a result is already waiting; false once the encode thread
  // has stopped (the server is gone).
  bool put(Rendered rendered) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !waiting_ || stopped_; });
    if (stopped_) return false;
    waiting_ = std::move(rendered);
    changed_.notify_all();
    return true;
  }
  // The next result; nullopt once closed and empty. The encode thread holds
  // it (idle() is false) until it calls written().
  std::optional<Rendered> take() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return waiting_ || closed_; });
    std::optional<Rendered> taken = std::move(waiting_);
    waiting_.reset();
    busy_ = taken.has_value();
    changed_.notify_all();
    return taken;
  }
  void written() {
    std::lock_guard lock(mutex_);
    busy_ = false;
  }
  void close() {  // no more results: take() drains and then returns nullopt
    std::lock_guard lock(mutex_);
    closed_ = true;
    changed_.notify_all();
  }
  void stop() {  // the encode thread will take nothing more
    std::lock_guard lock(mutex_);
    stopped_ = true;
    changed_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<Rendered> waiting_;
  bool busy_ = false;  // the encode thread is encoding or writing what it took
  bool closed_ = false, stopped_ = false;
};

// One result encoded and written as its response frame; false once the
// server is gone.
bool encode_and_write_one(Rendered rendered) {
  return protocol::write_frame(kWorkerFd, encode_response(encode_one(std::move(rendered))));
}

// The encode thread: encodes each result and writes its response frame.
// Nothing may escape a std::thread: an unexpected failure here ends the
// worker, which the server sees as a crash of the requests it held.
void encode_and_write(Handoff& handoff) {
  try {
    while (std::optional<Rendered> rendered = handoff.take()) {
      if (!encode_and_write_one(std::move(*rendered))) break;
      handoff.written();
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "glint worker %d: %s\n", static_cast<int>(getpid()), error.what());
    std::_Exit(1);
  }
  handoff.stop();
}

// Whether the next request (some of its bytes) has arrived.
bool readable(int fd) {
  pollfd ready{fd, POLLIN, 0};
  return ::poll(&ready, 1, 0) > 0 && (ready.revents & (POLLIN | POLLHUP | POLLERR)) != 0;
}

// The value after `name` among the worker's arguments (`glint worker
// [--model-dir DIR] [--max-import-memory BYTES]`), or null.
const char* flag_value(int argc, char** argv, std::string_view name) {
  for (int i = 2; i + 1 < argc; ++i)
    if (std::string_view(argv[i]) == name) return argv[i + 1];
  return nullptr;
}

// The store it reads models from and writes imports to; none given: no models.
std::unique_ptr<ModelStore> open_store(const char* directory) {
  if (directory == nullptr) return nullptr;
  try {
    return std::make_unique<ModelStore>(directory);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "glint worker: %s\n", error.what());
    return nullptr;
  }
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
  const std::unique_ptr<ModelStore> store = open_store(flag_value(argc, argv, "--model-dir"));
  const char* import_memory = flag_value(argc, argv, "--max-import-memory");
  const std::int64_t max_import_memory =
      import_memory != nullptr ? std::strtoll(import_memory, nullptr, 10) : kDefaultMaxImportMemory;
  if (store) renderer->set_model_loader([&store](const std::string& id) { return store->load_mesh(id); });
  // This thread renders (it holds the GL context); another encodes and
  // writes. Imports are answered whole (by a child of this thread,
  // server/import_child.h) and queue behind the
  // renders before them (the server sends them to an idle worker only).
  Handoff handoff;
  std::thread encoder(encode_and_write, std::ref(handoff));
  int status = 0;
  try {
    while (std::optional<protocol::Frame> frame = protocol::read_frame(kWorkerFd)) {
      Rendered rendered;
      if (frame->type == protocol::MessageType::import_request)
        rendered.response =
            import_in_child(store.get(), protocol::decode_import_request(frame->payload), max_import_memory);
      else
        rendered = render_one(*renderer, store.get(), protocol::decode_render_request(frame->payload));
      if (handoff.idle() && !readable(kWorkerFd)) {  // nothing to render meanwhile: no hand-over
        if (!encode_and_write_one(std::move(rendered))) break;
      } else if (!handoff.put(std::move(rendered))) {
        break;
      }
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "glint worker %d: %s\n", static_cast<int>(hello.pid), error.what());
    status = 1;
  }
  handoff.close();
  encoder.join();
  return status;  // 0: the server closed its end, a normal shutdown
}

}  // namespace glint
