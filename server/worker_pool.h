// The render workers: N `glint worker` processes, each fed by one slot thread
// here, all pulling from one bounded queue. A worker that crashes, or overruns
// a request's deadline, is killed and replaced; only its own request fails.
// With `pipeline` 2 a worker may hold two GL renders at once (it renders the
// second while it encodes the first): a crash then fails both, an overrun
// fails the one that overran and sends the other back to the queue.
// Reference renders (seconds of CPU each) take at most `max_reference`
// workers at once: the others wait in the queue while GL renders behind them
// go first, so a burst of heavy requests never starves the light ones.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "renderer/clock.h"
#include "server/protocol.h"

namespace glint {

struct RenderOutcome {
  // too_costly, too_large: refused before any work (obtain_image(), 422); never from the pool.
  enum class Status {
    ok, queue_full, deadline_exceeded, worker_crashed, render_failed, shutting_down, too_costly, too_large
  };
  Status status = Status::ok;
  std::string error;
  double queue_ms = 0, render_ms = 0, readback_ms = 0, encode_ms = 0;
  std::int64_t triangles = 0;
  std::vector<std::uint8_t> image;
};

struct WorkerStatus {
  pid_t pid = 0;  // 0 while (re)starting
  bool ready = false;
  bool busy = false;
  std::uint64_t renders = 0;
  int in_flight = 0;  // requests sent to it and not yet answered (<= pipeline)
};

enum class RenderClass { gl, reference };

struct WorkerPoolOptions {
  int workers = 1;
  std::size_t queue_capacity = 64;  // requests waiting for a worker
  int max_reference = 0;  // workers rendering reference at once; 0: ceil(workers / 2)
  // Requests a worker may hold at once: 1, or 2 to render one while it
  // encodes the other (`glint serve --worker-pipeline`, default 2 there). A
  // reference render or an import takes its worker alone; the second
  // request at a worker is a GL render under 64 KiB of scene text, taken
  // only when no other worker is idle.
  int pipeline = 1;
  std::uint32_t max_frame_bytes = protocol::kMaxFrameBytes;  // a request frame over it is refused (500)
  std::string executable = "/proc/self/exe";
  std::vector<std::string> arguments{"glint", "worker"};  // argv[0] included
  // (posix_spawn runs `executable` with exactly these as argv)
};

class WorkerPool {
 public:
  explicit WorkerPool(WorkerPoolOptions options);
  ~WorkerPool();  // shutdown()
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Blocks until the scene (validated) is rendered or has failed; never
  // throws. A reference scene is a RenderClass::reference render.
  RenderOutcome render(const Scene& scene, Clock::time_point deadline);

  // A model file imported and stored by a worker (protocol::ImportRequest):
  // ok with the worker's JSON answer in `image`, or the pool's failure (a
  // crashed importer: worker_crashed, its worker replaced). Never throws.
  RenderOutcome import_model(protocol::ImportRequest request, Clock::time_point deadline);

  bool ready() const;  // every worker has said hello
  std::optional<protocol::Hello> hello() const;  // the latest successful hello
  // hello(), waiting for the first one until `until` (not once shut down).
  std::optional<protocol::Hello> wait_hello(Clock::time_point until) const;
  std::optional<Limits> gl_limits() const;        // its GL limits, without copying the rest
  std::vector<WorkerStatus> workers() const;
  std::size_t queue_depth() const;
  std::size_t queue_capacity() const { return options_.queue_capacity; }
  int in_flight() const;            // requests sent to a worker and not yet answered
  int reference_in_flight() const;  // of which reference renders
  int max_reference() const { return max_reference_; }
  // The most reference renders that were ever in flight at once (<= max_reference()).
  int peak_reference_in_flight() const;
  std::uint64_t restarts() const;   // workers replaced after a crash or overrun

  // Fails what is still queued, lets running renders finish, closes the
  // workers' sockets (they exit on EOF) and reaps them.
  void shutdown();

 private:
  struct Job;
  struct Held;
  struct Slot;
  void run_slot(Slot& slot);
  bool start_worker(Slot& slot);
  void stop_worker(Slot& slot, bool kill_it);
  void serve_worker(Slot& slot);
  std::shared_ptr<Job> take_job(Slot& slot);
  bool send_job(Slot& slot, const std::shared_ptr<Job>& job);
  void receive(Slot& slot);
  void time_passed(Slot& slot);
  void lose_worker(Slot& slot, RenderOutcome::Status status, const std::string& error);
  void answer(Held& held, RenderOutcome::Status status, std::string error);
  void release_slot(Slot& slot, const Job& job);  // mutex_ held
  void wake_slots();
  void finish(Job& job, RenderOutcome outcome);  // the first outcome wins
  RenderOutcome submit(const std::shared_ptr<Job>& job);

  WorkerPoolOptions options_;
  int max_reference_ = 1;
  int reference_in_flight_ = 0, peak_reference_in_flight_ = 0;  // mutex_
  mutable std::mutex mutex_;
  std::condition_variable queue_changed_;
  std::deque<std::shared_ptr<Job>> queue_;
  std::vector<std::unique_ptr<Slot>> slots_;
  std::optional<protocol::Hello> hello_;
  std::uint64_t restarts_ = 0;
  std::atomic<std::uint64_t> next_id_{1};
  bool stopping_ = false;
};

}  // namespace glint
