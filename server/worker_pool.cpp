#include "server/worker_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/eventfd.h>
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
constexpr auto kRestartBackoff = std::chrono::seconds(1);
// A reference render checks the deadline itself and answers within a pixel's
// time of it, an import kills its child at it: their worker is given this
// long past the deadline to say so before it is killed. A GL draw cannot be interrupted: its worker is killed
// at the deadline.
constexpr auto kCooperativeGrace = std::chrono::milliseconds(500);
// A request shares a worker only when its frame is small: a large one could
// fill the socket while the worker renders, and block the slot thread past
// the deadline of the request before it.
constexpr std::size_t kMaxSharedSceneBytes = 64 * 1024;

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

enum class Event { worker, wake, timeout };

// Waits until the worker's socket is readable (an answer, or EOF), the slot
// is woken (a job queued, a worker's state changed) or the time point
// passes (max: no time limit).
Event wait_event(int fd, int wake_fd, Clock::time_point until) {
  for (;;) {
    int timeout = -1;
    if (until != Clock::time_point::max()) {
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
      timeout = static_cast<int>(std::clamp<long long>(left + 1, 0, 1'000'000));
    }
    pollfd entries[2] = {{fd, POLLIN, 0}, {wake_fd, POLLIN, 0}};
    int n = ::poll(entries, 2, timeout);
    if (n > 0 && entries[0].revents != 0) return Event::worker;
    if (n > 0) {
      std::uint64_t count = 0;
      while (::read(wake_fd, &count, sizeof count) > 0) {
      }
      return Event::wake;
    }
    if (n == 0 && Clock::now() >= until) return Event::timeout;
    if (n < 0 && errno != EINTR) return Event::worker;  // let the read report it
  }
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
  std::string scene;  // protocol::encode_scene()
  std::optional<protocol::ImportRequest> import;  // set: an import, not a render
  RenderClass render_class = RenderClass::gl;
  Clock::time_point enqueued, deadline;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  RenderOutcome outcome;
};

// A request sent to a worker and not yet answered by it.
struct WorkerPool::Held {
  std::shared_ptr<Job> job;
  std::uint64_t id = 0;
  RenderOutcome outcome;      // its queue time so far
  Clock::time_point kill_at;  // the first held one not answered by then: its worker is killed
  bool answered = false;      // its deadline passed while it waited behind another: the worker's answer is dropped
};

struct WorkerPool::Slot {
  int index = 0;
  pid_t pid = 0;
  int fd = -1;
  int wake_fd = -1;  // eventfd: a job was queued or a worker's state changed
  bool ready = false, died = false;
  bool reference = false;  // holds a reference render (counted in reference_in_flight_)
  bool solo = false;       // holds a reference render or an import: takes nothing more
  int holding = 0;         // held.size(), for the other threads (mutex_)
  std::uint64_t renders = 0;
  std::deque<Held> held;   // the slot thread's own, in the order sent (and answered)
  std::thread thread;
};

namespace {

// A job that may share its worker with another GL render.
bool shareable(const std::optional<protocol::ImportRequest>& import, RenderClass render_class,
               const std::string& scene) {
  return !import && render_class == RenderClass::gl && scene.size() <= kMaxSharedSceneBytes;
}

}  // namespace

WorkerPool::WorkerPool(WorkerPoolOptions options) : options_(std::move(options)) {
  const int workers = std::max(1, options_.workers);
  max_reference_ = options_.max_reference > 0 ? std::min(options_.max_reference, workers) : (workers + 1) / 2;
  for (int i = 0; i < workers; ++i) {
    slots_.push_back(std::make_unique<Slot>());
    slots_.back()->index = i;
    slots_.back()->wake_fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    if (slots_.back()->wake_fd < 0) throw Error(std::string("eventfd: ") + std::strerror(errno));
  }
  for (auto& slot : slots_) slot->thread = std::thread([this, s = slot.get()] { run_slot(*s); });
}

WorkerPool::~WorkerPool() {
  shutdown();
  for (auto& slot : slots_) ::close(slot->wake_fd);
}

void WorkerPool::wake_slots() {
  const std::uint64_t one = 1;
  for (auto& slot : slots_) {
    ssize_t written = ::write(slot->wake_fd, &one, sizeof one);  // fails only when already signalled
    (void)written;
  }
}

RenderOutcome WorkerPool::render(const Scene& scene, Clock::time_point deadline) {
  auto job = std::make_shared<Job>();
  try {
    job->scene = protocol::encode_scene(scene);
  } catch (const std::exception& error) {  // a mesh array over the field limit
    return failure(RenderOutcome::Status::render_failed, error.what());
  }
  job->render_class = scene.renderer == RendererKind::reference ? RenderClass::reference : RenderClass::gl;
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
  wake_slots();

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
// std::thread is std::terminate, the whole server). serve_worker() fails only
// the requests its worker held; anything else here replaces the worker after
// a pause.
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
        serve_worker(slot);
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
    slot.pid = 0;
    slot.fd = -1;
  }
  wake_slots();  // one worker fewer: a busy one may take a second request now
  if (kill_it && pid > 0) ::kill(pid, SIGKILL);
  if (fd >= 0) ::close(fd);  // a healthy worker exits on EOF
  int status = 0;
  if (pid > 0 && ::waitpid(pid, &status, 0) == pid && kill_it)
    std::fprintf(stderr, "glint serve: worker %d %s; replacing it\n", static_cast<int>(pid),
                 describe_exit(status).c_str());
}

// The first queued job this slot may take now, counted as held (or null).
// A reference render waits while max_reference_ workers render reference;
// GL ones pass it. A worker holding one GL render takes a second only under
// `pipeline` 2, only a small GL render, and only when the queue holds more
// than the idle workers will take.
std::shared_ptr<WorkerPool::Job> WorkerPool::take_job(Slot& slot) {
  std::lock_guard lock(mutex_);
  if (stopping_ || slot.solo || slot.holding >= std::clamp(options_.pipeline, 1, 2)) return nullptr;
  if (slot.holding > 0) {
    const auto idle = std::count_if(slots_.begin(), slots_.end(), [&](const auto& other) {
      return other.get() != &slot && other->ready && other->holding == 0;
    });
    if (queue_.size() <= static_cast<std::size_t>(idle)) return nullptr;
  }
  auto eligible = std::find_if(queue_.begin(), queue_.end(), [&](const std::shared_ptr<Job>& job) {
    if (slot.holding > 0 && !shareable(job->import, job->render_class, job->scene)) return false;
    return job->render_class != RenderClass::reference || reference_in_flight_ < max_reference_;
  });
  if (eligible == queue_.end()) return nullptr;
  std::shared_ptr<Job> job = std::move(*eligible);
  queue_.erase(eligible);
  ++slot.holding;
  if (job->import || job->render_class == RenderClass::reference) slot.solo = true;
  if (job->render_class == RenderClass::reference) {
    slot.reference = true;
    peak_reference_in_flight_ = std::max(peak_reference_in_flight_, ++reference_in_flight_);
  }
  return job;
}

// One held job fewer (mutex_ held).
void WorkerPool::release_slot(Slot& slot, const Job& job) {
  --slot.holding;
  if (slot.holding == 0) slot.solo = false;
  if (job.render_class == RenderClass::reference && slot.reference) {
    slot.reference = false;
    --reference_in_flight_;
    wake_slots();  // a waiting reference render may go now
  }
}

void WorkerPool::answer(Held& held, RenderOutcome::Status status, std::string error) {
  held.answered = true;
  RenderOutcome outcome = std::move(held.outcome);
  outcome.status = status;
  outcome.error = std::move(error);
  finish(*held.job, std::move(outcome));
}

// Sends a taken job to the worker; false when the worker turned out dead
// (the job back in the queue, what it held failed).
bool WorkerPool::send_job(Slot& slot, const std::shared_ptr<Job>& shared_job) {
  Job& job = *shared_job;
  Held held{shared_job, next_id_++, {}, job.deadline, false};
  const Clock::time_point now = Clock::now();
  held.outcome.queue_ms = ms_between(job.enqueued, now);
  // Both stop themselves at the deadline and answer too_late: a reference
  // render between pixels, an import by killing its child process
  // (server/import_child.h). The grace keeps their worker.
  if (job.render_class == RenderClass::reference || job.import) held.kill_at += kCooperativeGrace;
  // Not sent: the worker stays, the job is answered now.
  auto refuse = [&](RenderOutcome::Status status, std::string error) {
    {
      std::lock_guard lock(mutex_);
      release_slot(slot, job);
      ++slot.renders;
    }
    answer(held, status, std::move(error));
    return true;
  };
  if (now >= job.deadline)
    return refuse(RenderOutcome::Status::deadline_exceeded, "the request spent its deadline in the queue");

  // The scene's bytes are lent to the request for its one copy, into the
  // frame, and go back to the job, which keeps them for a requeue.
  protocol::RenderRequest request{held.id, std::move(job.scene), to_unix_ms(job.deadline)};
  std::string request_frame;
  try {
    if (job.import) {
      job.import->id = request.id;
      job.import->deadline_unix_ms = request.deadline_unix_ms;
    }
    request_frame = job.import ? protocol::encode(*job.import) : protocol::encode(request);
    job.scene = std::move(request.scene);
    if (request_frame.size() > options_.max_frame_bytes)
      throw Error("the render request is " + std::to_string(request_frame.size()) + " bytes, over the worker frame limit of " +
                  std::to_string(options_.max_frame_bytes));
  } catch (const std::exception& error) {
    return refuse(RenderOutcome::Status::render_failed, error.what());
  }
  if (!protocol::write_frame(slot.fd, request_frame, options_.max_frame_bytes)) {
    // The worker died before it took the request: the request goes back to
    // the front of the queue for the replacement (or another).
    {
      std::lock_guard lock(mutex_);
      release_slot(slot, job);
      queue_.push_front(shared_job);
    }
    lose_worker(slot, RenderOutcome::Status::worker_crashed, "the render worker exited while rendering");
    return false;
  }
  slot.held.push_back(std::move(held));
  return true;
}

// The worker is gone or is being replaced: counted as a restart before any
// request is answered (so that /metrics read right after an answer shows
// it), and every request it held and had not answered fails.
void WorkerPool::lose_worker(Slot& slot, RenderOutcome::Status status, const std::string& error) {
  slot.died = true;
  std::deque<Held> held;
  {
    std::lock_guard lock(mutex_);
    ++restarts_;
    held.swap(slot.held);
    for (const Held& each : held) release_slot(slot, *each.job);
    slot.renders += held.size();
  }
  wake_slots();
  for (Held& each : held)
    if (!each.answered) answer(each, status, error);
}

// The worker's answer to the oldest request it holds.
void WorkerPool::receive(Slot& slot) {
  protocol::RenderResponse response;
  try {
    std::optional<protocol::Frame> frame = protocol::read_frame(slot.fd, protocol::kMaxFrameBytes);
    if (!frame) throw Error("the render worker exited while rendering");
    response = protocol::decode_render_response(frame->payload);
    if (response.id != slot.held.front().id) throw Error("the render worker answered another request");
  } catch (const std::exception& error) {
    return lose_worker(slot, RenderOutcome::Status::worker_crashed, error.what());
  }
  Held held = std::move(slot.held.front());
  {
    std::lock_guard lock(mutex_);
    slot.held.pop_front();
    release_slot(slot, *held.job);
    ++slot.renders;
  }
  // Already answered, the next one is only waited for to keep the worker:
  // it checks the deadline before it renders, and says too_late at once.
  if (!slot.held.empty() && slot.held.front().answered) slot.held.front().kill_at = Clock::now() + kCooperativeGrace;
  if (held.answered) return;
  held.outcome.render_ms = response.render_ms;
  held.outcome.readback_ms = response.readback_ms;
  held.outcome.encode_ms = response.encode_ms;
  held.outcome.triangles = response.triangles;
  held.outcome.image = std::move(response.image);
  switch (response.status) {
    case protocol::RenderStatus::ok: return answer(held, RenderOutcome::Status::ok, "");
    case protocol::RenderStatus::too_late:  // the worker stopped by itself: it stays
      return answer(held, RenderOutcome::Status::deadline_exceeded,
                    response.error.empty() ? "the request's deadline passed before it was rendered" : response.error);
    case protocol::RenderStatus::invalid_scene:
    case protocol::RenderStatus::render_failed:
      return answer(held, RenderOutcome::Status::render_failed, response.error);
  }
}

// A time limit passed. A request waiting behind another is answered at its
// deadline and its worker kept. The oldest one overran: its worker is killed,
// it fails, and the one behind it (innocent, not started or half done) goes
// back to the front of the queue.
void WorkerPool::time_passed(Slot& slot) {
  const Clock::time_point now = Clock::now();
  for (std::size_t i = 1; i < slot.held.size(); ++i)
    if (!slot.held[i].answered && slot.held[i].job->deadline <= now)
      answer(slot.held[i], RenderOutcome::Status::deadline_exceeded,
             "the request's deadline passed while its worker rendered the request before it");
  if (slot.held.front().kill_at > now) return;
  std::vector<Held> stopped;  // shutdown() has failed the queue: these fail too
  {
    std::lock_guard lock(mutex_);
    for (std::size_t i = slot.held.size(); i-- > 1;) {
      Held& behind = slot.held[i];
      release_slot(slot, *behind.job);
      if (behind.answered) continue;
      if (stopping_)
        stopped.push_back(std::move(behind));
      else
        queue_.push_front(behind.job);
    }
    slot.held.resize(1);
  }
  for (Held& each : stopped) answer(each, RenderOutcome::Status::shutting_down, "the server is shutting down");
  lose_worker(slot, RenderOutcome::Status::deadline_exceeded,
              "the render overran the request's deadline; its worker was replaced");
}

// Feeds the worker and collects its answers until it is lost or the pool
// stops (then what it holds is answered first).
void WorkerPool::serve_worker(Slot& slot) {
  std::string error;
  try {
    for (;;) {
      while (std::shared_ptr<Job> job = take_job(slot))
        if (!send_job(slot, job)) return;
      Clock::time_point until = Clock::time_point::max();
      if (slot.held.empty()) {
        std::lock_guard lock(mutex_);
        if (stopping_) return;
      } else {
        until = slot.held.front().kill_at;
        for (std::size_t i = 1; i < slot.held.size(); ++i)
          if (!slot.held[i].answered) until = std::min(until, slot.held[i].job->deadline);
      }
      switch (wait_event(slot.fd, slot.wake_fd, until)) {
        case Event::worker:
          // An idle worker never writes: readable means it died (EOF) or misbehaves.
          if (slot.held.empty()) return lose_worker(slot, RenderOutcome::Status::worker_crashed, "");
          receive(slot);
          break;
        case Event::wake: break;
        case Event::timeout: time_passed(slot); break;
      }
      if (slot.died) return;
    }
  } catch (const std::exception& caught) {
    error = caught.what();
  } catch (...) {
    error = "an unknown exception";
  }
  // Whatever it was, the worker's state is unknown: it is replaced, and
  // only the requests it held fail.
  std::fprintf(stderr, "glint serve: serving a render failed: %s\n", error.c_str());
  lose_worker(slot, RenderOutcome::Status::render_failed, "the server failed to serve the render: " + error);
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
  for (const auto& slot : slots_) result.push_back({slot->pid, slot->ready, slot->holding > 0, slot->renders, slot->holding});
  return result;
}

std::size_t WorkerPool::queue_depth() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

int WorkerPool::in_flight() const {
  std::lock_guard lock(mutex_);
  int held = 0;
  for (const auto& slot : slots_) held += slot->holding;
  return held;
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
  wake_slots();
  for (auto& job : abandoned) finish(*job, failure(RenderOutcome::Status::shutting_down, "the server is shutting down"));
  for (auto& slot : slots_)
    if (slot->thread.joinable()) slot->thread.join();
}

}  // namespace glint
