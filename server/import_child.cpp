#include "server/import_child.h"

#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <new>
#include <string>

#include <nlohmann/json.hpp>

#include "renderer/model_import.h"
#include "server/worker_main.h"

namespace glint {
namespace {

using protocol::RenderResponse;
using protocol::RenderStatus;

RenderResponse answered(const protocol::ImportRequest& request, const std::string& text) {
  RenderResponse response;
  response.id = request.id;
  response.image.assign(text.begin(), text.end());
  return response;
}

RenderResponse problem(const protocol::ImportRequest& request, const std::string& code, const std::string& message) {
  return answered(request, nlohmann::json{{"problem", {{"code", code}, {"message", message}}}}.dump());
}

// Imported and stored, in this (child) process. A store that cannot write
// is render_failed, as it was in the worker.
RenderResponse import_here(ModelStore* store, const protocol::ImportRequest& request) {
  const std::optional<ModelFormat> format =
      request.format.empty() ? std::nullopt : format_from_name(request.format);
  if (store == nullptr) return problem(request, "no_model_store", "this worker has no model directory");
  if (!request.format.empty() && !format)
    return problem(request, "unsupported_format", "expected one of " + format_names() + ", got " + request.format);
  const ModelImport imported =
      import_model(request.file_bytes, format, ModelImportLimits{request.max_vertices, request.max_triangles});
  if (!imported.mesh) return problem(request, imported.code, imported.message);
  try {
    return answered(request,
                    nlohmann::json{{"model", info_json(store->put(request.file_bytes, imported.format, *imported.mesh))}}
                        .dump());
  } catch (const std::exception& error) {
    RenderResponse response;
    response.id = request.id;
    response.status = RenderStatus::render_failed;
    response.error = error.what();
    return response;
  }
}

// Set by operator new's handler when the budget refused an allocation; the
// handler then throws std::bad_alloc as if there were none, and Assimp fails
// the import as it would for any exception.
volatile std::sig_atomic_t out_of_memory = 0;

void on_out_of_memory() {
  out_of_memory = 1;
  std::set_new_handler(nullptr);
  throw std::bad_alloc();
}

// The data segment's size now (VmData: heap and private writable mappings,
// what RLIMIT_DATA counts), in bytes; 0 if unknown.
std::int64_t data_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmData:", 0) == 0) return std::stoll(line.substr(7)) * 1024;  // "VmData:  1234 kB"
  return 0;
}

[[noreturn]] void run_child(int answer_fd, ModelStore* store, const protocol::ImportRequest& request,
                            std::int64_t max_memory) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the worker (killed at a deadline)
  ::close(kWorkerFd);                 // the worker's socket is the worker's to answer on
  // The inherited mappings count; the budget is what the import may add.
  const auto limit = static_cast<rlim_t>(data_bytes() + max_memory);
  const rlimit data{limit, limit};
  setrlimit(RLIMIT_DATA, &data);
  std::set_new_handler(on_out_of_memory);
  RenderResponse response = import_here(store, request);
  if (out_of_memory)
    response = problem(request, "import_memory_exceeded",
                       "importing this file needed more than this server's " + std::to_string(max_memory >> 20) +
                           " MiB for an import (--max-import-memory); a smaller file, or one in a binary "
                           "format (binary STL, PLY, .glb), needs less");
  bool written = false;
  try {
    written = protocol::write_frame(answer_fd, protocol::encode(response));
  } catch (...) {
  }
  _exit(written ? 0 : 1);  // no exit handlers: they belong to the worker (its EGL display)
}

std::string died(int status) {
  if (WIFSIGNALED(status)) return "the importer was killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  if (WIFEXITED(status)) return "the importer exited with status " + std::to_string(WEXITSTATUS(status)) + " without an answer";
  return "the importer stopped without an answer";
}

}  // namespace

RenderResponse import_in_child(ModelStore* store, const protocol::ImportRequest& request, std::int64_t max_memory) {
  RenderResponse too_late;
  too_late.id = request.id;
  too_late.status = RenderStatus::too_late;
  if (request.deadline_unix_ms != 0 && protocol::unix_ms_now() > request.deadline_unix_ms) return too_late;
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)  // protocol's frames, as to the server
    return problem(request, "import_failed", std::string("socketpair: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return problem(request, "import_failed", std::string("fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(fds[1], store, request, max_memory);
  }
  ::close(fds[1]);
  // The answer, or the socket's end (the child died), or the deadline.
  bool late = false;
  while (true) {
    int wait_ms = -1;
    if (request.deadline_unix_ms != 0) {
      const std::int64_t left = request.deadline_unix_ms - protocol::unix_ms_now();
      if (left <= 0) {
        late = true;
        break;
      }
      wait_ms = static_cast<int>(std::min<std::int64_t>(left, 1 << 30));
    }
    pollfd readable{fds[0], POLLIN, 0};
    const int ready = ::poll(&readable, 1, wait_ms);
    if (ready > 0) break;
    if (ready < 0 && errno != EINTR) break;
  }
  std::optional<protocol::Frame> frame;
  if (late) {
    ::kill(pid, SIGKILL);
  } else {
    try {
      frame = protocol::read_frame(fds[0], 1 << 20);  // a JSON answer
    } catch (const std::exception&) {  // cut short: the child died writing
    }
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (late) return too_late;
  if (frame && frame->type == protocol::MessageType::render_response) {
    try {
      return protocol::decode_render_response(frame->payload);
    } catch (const std::exception&) {
    }
  }
  return problem(request, "import_crashed", died(status) + "; nothing was stored");
}

}  // namespace glint
