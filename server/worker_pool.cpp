#include "server/worker_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "renderer/error.h"
#include "server/worker_main.h"

extern char** environ;

namespace glint {
namespace {

constexpr auto kHelloTimeout = std::chrono::seconds(60);
constexpr auto kIdleCheck = std::chrono::milliseconds(200);
constexpr auto kRestartBackoff = std::chrono::seconds(1);
// A reference render checks the deadline itself and answers within a pixel's
// time of it: its worker is given this long past the deadline to say so
// before it is killed. A GL draw cannot be interrupted: its worker is killed
// at the deadline.
constexpr auto kCooperativeGrace = std::chrono::milliseconds(500);

// Waits until fd is readable (or hung up) or the time point passes.
bool wait_readable(int fd, Clock::time_point until) {
  for (;;) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
    pollfd entry{fd, POLLIN, 0};
    int n = ::poll(&entry, 1, static_cast<int>(std::clamp<long long>(left + 1, 0, 1'000'000)));
    if (n > 0) return true;
    if (n == 0 && Clock::now() >= until) return false;
    if (n < 0 && errno != EINTR) return true;  // let the read report it
  }
}

// An idle worker never writes: readable means it died (EOF) or misbehaves.
bool idle_worker_gone(int fd) {
  pollfd entry{fd, POLLIN, 0};
  return ::poll(&entry, 1, 0) != 0;
}

std::string describe_exit(int status) {
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "stopped";
}

std::int64_t to_unix_ms(Clock::time_point deadline) {
  auto left = deadline - Clock::now();
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             (std::chrono::system_clock::now() + left).time_since_epoch())
      .count();
}

RenderOutcome failure(RenderOutcome::Status status, std::string error) {
  RenderOutcome outcome;
  outcome.status = status;
  outcome.error = std::move(error);
  return outcome;
}

}  // namespace

struct WorkerPool::Job {
  std::string scene_text;
  std::optional<protocol::ImportRequest> import;  // set: an import, not a render
  RenderClass render_class = RenderClass::gl;
  Clock::time_point enqueued, deadline;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  RenderOutcome outcome;
};

struct WorkerPool::Slot {
  int index = 0;
  pid_t pid = 0;
  int fd = -1;
  bool ready = false, busy = false, died = false;
  bool reference = false;  // busy with a reference render (counted in reference_in_flight_)
  std::uint64_t renders = 0;
  std::thread thread;
};

WorkerPool::WorkerPool(WorkerPoolOptions options) : options_(std::move(options)) {
  const int workers = std::max(1, options_.workers);
  max_reference_ = options_.max_reference > 0 ? std::min(options_.max_reference, workers) : (workers + 1) / 2;
  for (int i = 0; i < workers; ++i) {
    slots_.push_back(std::make_unique<Slot>());
    slots_.back()->index = i;
  }
  for (auto& slot : slots_) slot->thread = std::thread([this, s = slot.get()] { run_slot(*s); });
}

WorkerPool::~WorkerPool() { shutdown(); }

RenderOutcome WorkerPool::render(std::string scene_text, Clock::time_point deadline, RenderClass render_class) {
  auto job = std::make_shared<Job>();
  job->scene_text = std::move(scene_text);
  job->render_class = render_class;
  job->enqueued = Clock::now();
  job->deadline = deadline;
  return submit(job);
}

RenderOutcome WorkerPool::import_model(protocol::ImportRequest request, Clock::time_point deadline) {
  auto job = std::make_shared<Job>();
  job->import = std::move(request);
  job->enqueued = Clock::now();
  job->deadline = deadline;
  return submit(job);
}

RenderOutcome WorkerPool::submit(const std::shared_ptr<Job>& job) {
  const Clock::time_point deadline = job->deadline;
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return failure(RenderOutcome::Status::shutting_down, "the server is shutting down");
    if (queue_.size() >= options_.queue_capacity)
      return failure(RenderOutcome::Status::queue_full,
                     "all " + std::to_string(options_.queue_capacity) + " queue places are taken");
    queue_.push_back(job);
  }
  queue_changed_.notify_one();

  std::unique_lock job_lock(job->mutex);
  if (!job->finished.wait_until(job_lock, deadline, [&] { return job->done; })) {
    job_lock.unlock();
    bool removed = false;
    {
      std::lock_guard lock(mutex_);
      auto it = std::find(queue_.begin(), queue_.end(), job);
      if (it != queue_.end()) queue_.erase(it), removed = true;
    }
    if (removed) {
      RenderOutcome outcome = failure(RenderOutcome::Status::deadline_exceeded,
                                      "the request spent its whole deadline waiting for a worker");
      outcome.queue_ms = ms_between(job->enqueued, Clock::now());
      return outcome;
    }
    job_lock.lock();  // a worker has it and will finish it by the deadline
    job->finished.wait(job_lock, [&] { return job->done; });
  }
  return std::move(job->outcome);
}

void WorkerPool::finish(Job& job, RenderOutcome outcome) {
  {
    std::lock_guard lock(job.mutex);
    if (job.done) return;
    job.outcome = std::move(outcome);
    job.done = true;
  }
  job.finished.notify_all();
}

// A slot thread's body: nothing may escape it (an exception leaving a
// std::thread is std::terminate, the whole server). serve_job() fails only
// its own request; anything else here replaces the worker after a pause.
void WorkerPool::run_slot(Slot& slot) {
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
    }
    bool started = false;
    try {
      started = start_worker(slot);
      if (started) {
        while (std::shared_ptr<Job> job = next_job(slot)) {
          serve_job(slot, job);
          if (slot.died) break;
        }
        stop_worker(slot, slot.died);
        continue;
      }
    } catch (const std::exception& error) {
      std::fprintf(stderr, "glint serve: worker slot %d: %s; replacing its worker\n", slot.index, error.what());
      stop_worker(slot, true);
    }
    std::unique_lock lock(mutex_);
    queue_changed_.wait_for(lock, kRestartBackoff, [&] { return stopping_; });
  }
}

bool WorkerPool::start_worker(Slot& slot) {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    std::fprintf(stderr, "glint serve: socketpair: %s\n", std::strerror(errno));
    return false;
  }
  // dup2(fd, fd) would keep FD_CLOEXEC set; make sure the child end is not fd 3.
  if (fds[1] == kWorkerFd) {
    int moved = ::fcntl(fds[1], F_DUPFD_CLOEXEC, kWorkerFd + 1);
    ::close(fds[1]);
    fds[1] = moved;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], kWorkerFd);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t signals;
  sigemptyset(&signals);
  posix_spawnattr_setsigmask(&attributes, &signals);  // the server blocks SIGINT/SIGTERM
  sigaddset(&signals, SIGPIPE);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  posix_spawnattr_setsigdefault(&attributes, &signals);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

  std::vector<char*> argv;
  for (const std::string& argument : options_.arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  int spawned = posix_spawn(&pid, options_.executable.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(fds[1]);
  if (spawned != 0) {
    ::close(fds[0]);
    std::fprintf(stderr, "glint serve: cannot start a worker (%s): %s\n", options_.executable.c_str(),
                 std::strerror(spawned));
    return false;
  }
  {
    std::lock_guard lock(mutex_);
    slot.pid = pid;
    slot.fd = fds[0];
    slot.died = false;
  }

  std::string failure;
  try {
    std::optional<protocol::Frame> frame;
    if (!wait_readable(slot.fd, Clock::now() + kHelloTimeout))
      failure = "no hello within 60 s";
    else if (!(frame = protocol::read_frame(slot.fd)))
      failure = "exited before saying hello";
    else if (protocol::Hello hello = protocol::decode_hello(frame->payload); !hello.ok)
      failure = hello.error;
    else {
      std::lock_guard lock(mutex_);
      hello_ = std::move(hello);
      slot.ready = true;
    }
  } catch (const std::exception& error) {
    failure = error.what();
  }
  if (failure.empty()) return true;
  std::fprintf(stderr, "glint serve: worker %d failed to start: %s\n", static_cast<int>(pid), failure.c_str());
  stop_worker(slot, true);
  return false;
}

void WorkerPool::stop_worker(Slot& slot, bool kill_it) {
  pid_t pid;
  int fd;
  {
    std::lock_guard lock(mutex_);
    pid = slot.pid;
    fd = slot.fd;
    slot.ready = false;
    slot.busy = false;
    slot.pid = 0;
    slot.fd = -1;
  }
  if (kill_it && pid > 0) ::kill(pid, SIGKILL);
  if (fd >= 0) ::close(fd);  // a healthy worker exits on EOF
  int status = 0;
  if (pid > 0 && ::waitpid(pid, &status, 0) == pid && kill_it)
    std::fprintf(stderr, "glint serve: worker %d %s; replacing it\n", static_cast<int>(pid),
                 describe_exit(status).c_str());
}

std::shared_ptr<WorkerPool::Job> WorkerPool::next_job(Slot& slot) {
  std::unique_lock lock(mutex_);
  for (;;) {
    if (stopping_) return nullptr;
    if (idle_worker_gone(slot.fd)) {
      slot.died = true;
      ++restarts_;
      return nullptr;
    }
    // The first job in the queue this slot may take: a reference render
    // waits while max_reference_ workers render reference; GL ones pass it.
    auto eligible = std::find_if(queue_.begin(), queue_.end(), [&](const std::shared_ptr<Job>& job) {
      return job->render_class != RenderClass::reference || reference_in_flight_ < max_reference_;
    });
    if (eligible != queue_.end()) {
      std::shared_ptr<Job> job = std::move(*eligible);
      queue_.erase(eligible);
      slot.busy = true;
      if (job->render_class == RenderClass::reference) {
        slot.reference = true;
        peak_reference_in_flight_ = std::max(peak_reference_in_flight_, ++reference_in_flight_);
      }
      return job;
    }
    queue_changed_.wait_for(lock, kIdleCheck);
  }
}

void WorkerPool::release_slot(Slot& slot) {
  slot.busy = false;
  if (slot.reference) {
    slot.reference = false;
    --reference_in_flight_;
    queue_changed_.notify_all();  // a waiting reference render may go now
  }
}

void WorkerPool::serve_job(Slot& slot, const std::shared_ptr<Job>& job) {
  std::string error;
  try {
    return serve_job_unguarded(slot, job);
  } catch (const std::exception& caught) {
    error = caught.what();
  } catch (...) {
    error = "an unknown exception";
  }
  // Whatever it was, the worker's state is unknown: it is replaced, and
  // only this request fails (a no-op if it was already answered).
  std::fprintf(stderr, "glint serve: serving a render failed: %s\n", error.c_str());
  slot.died = true;
  {
    std::lock_guard lock(mutex_);
    ++restarts_;
    release_slot(slot);
  }
  finish(*job, failure(RenderOutcome::Status::render_failed, "the server failed to serve the render: " + error));
}

void WorkerPool::serve_job_unguarded(Slot& slot, const std::shared_ptr<Job>& shared_job) {
  Job& job = *shared_job;
  Clock::time_point started = Clock::now();
  RenderOutcome outcome;
  outcome.queue_ms = ms_between(job.enqueued, started);
  // Counted before the request is answered, so that /metrics read right
  // after the answer already shows the restart.
  auto done = [&](RenderOutcome::Status status, std::string error) {
    outcome.status = status;
    outcome.error = std::move(error);
    {
      std::lock_guard lock(mutex_);
      if (slot.died) ++restarts_;
      release_slot(slot);
      ++slot.renders;
    }
    finish(job, std::move(outcome));
  };
  if (started >= job.deadline)
    return done(RenderOutcome::Status::deadline_exceeded, "the request spent its deadline in the queue");

  protocol::RenderRequest request{next_id_++, job.scene_text, to_unix_ms(job.deadline)};
  std::string request_frame;
  try {
    if (job.import) {
      job.import->id = request.id;
      job.import->deadline_unix_ms = request.deadline_unix_ms;
    }
    request_frame = job.import ? protocol::encode(*job.import) : protocol::encode(request);
    if (request_frame.size() > options_.max_frame_bytes)
      throw Error("the render request is " + std::to_string(request_frame.size()) + " bytes, over the worker frame limit of " +
                  std::to_string(options_.max_frame_bytes));
  } catch (const std::exception& error) {  // nothing was sent: the worker stays
    return done(RenderOutcome::Status::render_failed, error.what());
  }
  if (!protocol::write_frame(slot.fd, request_frame, options_.max_frame_bytes)) {
    // The worker died while idle, before it took the request: the request
    // goes back to the front of the queue for the replacement (or another).
    slot.died = true;
    {
      std::lock_guard lock(mutex_);
      ++restarts_;
      release_slot(slot);
      queue_.push_front(shared_job);
    }
    queue_changed_.notify_one();
    return;
  }
  const bool cooperative = job.render_class == RenderClass::reference;
  if (!wait_readable(slot.fd, job.deadline + (cooperative ? kCooperativeGrace : Clock::duration::zero()))) {
    slot.died = true;  // run_slot kills and replaces it
    return done(RenderOutcome::Status::deadline_exceeded,
                "the render overran the request's deadline; its worker was replaced");
  }
  protocol::RenderResponse response;
  try {
    std::optional<protocol::Frame> frame = protocol::read_frame(slot.fd, protocol::kMaxFrameBytes);
    if (!frame) throw Error("the render worker exited while rendering");
    response = protocol::decode_render_response(frame->payload);
    if (response.id != request.id) throw Error("the render worker answered another request");
  } catch (const std::exception& error) {
    slot.died = true;
    return done(RenderOutcome::Status::worker_crashed, error.what());
  }
  outcome.render_ms = response.render_ms;
  outcome.readback_ms = response.readback_ms;
  outcome.encode_ms = response.encode_ms;
  outcome.triangles = response.triangles;
  outcome.image = std::move(response.image);
  switch (response.status) {
    case protocol::RenderStatus::ok: return done(RenderOutcome::Status::ok, "");
    case protocol::RenderStatus::too_late:  // the worker stopped by itself: it stays
      return done(RenderOutcome::Status::deadline_exceeded,
                  response.error.empty() ? "the request's deadline passed before it was rendered" : response.error);
    case protocol::RenderStatus::invalid_scene:
    case protocol::RenderStatus::render_failed:
      return done(RenderOutcome::Status::render_failed, response.error);
  }
}

bool WorkerPool::ready() const {
  std::lock_guard lock(mutex_);
  return std::all_of(slots_.begin(), slots_.end(), [](const auto& slot) { return slot->ready; });
}

std::optional<protocol::Hello> WorkerPool::hello() const {
  std::lock_guard lock(mutex_);
  return hello_;
}

std::optional<protocol::Hello> WorkerPool::wait_hello(Clock::time_point until) const {
  std::unique_lock lock(mutex_);
  while (!hello_ && !stopping_ && Clock::now() < until) {
    lock.unlock();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    lock.lock();
  }
  return hello_;
}

std::optional<Limits> WorkerPool::gl_limits() const {
  std::lock_guard lock(mutex_);
  if (!hello_) return std::nullopt;
  return hello_->gl_limits;
}

std::vector<WorkerStatus> WorkerPool::workers() const {
  std::lock_guard lock(mutex_);
  std::vector<WorkerStatus> result;
  for (const auto& slot : slots_) result.push_back({slot->pid, slot->ready, slot->busy, slot->renders});
  return result;
}

std::size_t WorkerPool::queue_depth() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

int WorkerPool::in_flight() const {
  std::lock_guard lock(mutex_);
  return static_cast<int>(std::count_if(slots_.begin(), slots_.end(), [](const auto& slot) { return slot->busy; }));
}

int WorkerPool::reference_in_flight() const {
  std::lock_guard lock(mutex_);
  return reference_in_flight_;
}

int WorkerPool::peak_reference_in_flight() const {
  std::lock_guard lock(mutex_);
  return peak_reference_in_flight_;
}

std::uint64_t WorkerPool::restarts() const {
  std::lock_guard lock(mutex_);
  return restarts_;
}

void WorkerPool::shutdown() {
  std::deque<std::shared_ptr<Job>> abandoned;
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
    abandoned.swap(queue_);
  }
  queue_changed_.notify_all();
  for (auto& job : abandoned) finish(*job, failure(RenderOutcome::Status::shutting_down, "the server is shutting down"));
  for (auto& slot : slots_)
    if (slot->thread.joinable()) slot->thread.join();
}

}  // namespace glint
