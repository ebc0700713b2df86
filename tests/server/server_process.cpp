#include "server_process.h"

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace glint::test {
namespace {

std::vector<std::string> merged_environment(const std::map<std::string, std::string>& extra) {
  std::vector<std::string> result;
  for (char** entry = environ; *entry; ++entry) {
    std::string text = *entry;
    std::string name = text.substr(0, text.find('='));
    if (name.rfind("GLINT_", 0) == 0 && name != "GLINT_EGL_PLATFORM") continue;  // the test says what it wants
    if (!extra.count(name)) result.push_back(text);
  }
  for (const auto& [name, value] : extra) result.push_back(name + "=" + value);
  return result;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> result;
  for (std::string& text : strings) result.push_back(text.data());
  result.push_back(nullptr);
  return result;
}

// Waits for the child's exit up to the timeout; its wait status or nullopt.
std::optional<int> wait_for_exit(pid_t pid, std::chrono::milliseconds timeout) {
  auto until = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    int status = 0;
    pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) return status;
    if (done < 0 || std::chrono::steady_clock::now() > until) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace

ServerProcess::ServerProcess(std::vector<std::string> arguments, std::map<std::string, std::string> environment) {
  std::vector<std::string> argv{kGlintBinary, "serve", "--host", "127.0.0.1", "--port", "0"};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  std::vector<std::string> env = merged_environment(environment);
  char path_template[] = "/tmp/glint-serve-stderr-XXXXXX";
  int stderr_fd = ::mkstemp(path_template);
  stderr_path_ = path_template;
  int out[2];
  if (stderr_fd < 0 || ::pipe(out) != 0) throw std::runtime_error("ServerProcess: cannot make pipes");

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, stderr_fd, STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  auto argv_pointers = pointers(argv);
  auto env_pointers = pointers(env);
  int spawned = posix_spawn(&pid_, kGlintBinary.c_str(), &actions, nullptr, argv_pointers.data(), env_pointers.data());
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  ::close(stderr_fd);
  if (spawned != 0) throw std::runtime_error("ServerProcess: cannot start " + kGlintBinary);

  // "glint serve: listening on http://127.0.0.1:PORT ..."
  std::string line;
  auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (line.find('\n') == std::string::npos && std::chrono::steady_clock::now() < until) {
    pollfd entry{out[0], POLLIN, 0};
    if (::poll(&entry, 1, 100) <= 0) continue;
    char buffer[256];
    ssize_t n = ::read(out[0], buffer, sizeof buffer);
    if (n <= 0) break;
    line.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(out[0]);  // the server writes nothing more to stdout
  std::smatch match;
  if (std::regex_search(line, match, std::regex(R"(http://[^:]+:(\d+))"))) port_ = std::stoi(match[1]);
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0 && ::waitpid(pid_, nullptr, WNOHANG) == 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  if (!stderr_path_.empty()) ::unlink(stderr_path_.c_str());
}

httplib::Client ServerProcess::client() const {
  httplib::Client client("127.0.0.1", port_);
  client.set_connection_timeout(5);
  client.set_read_timeout(120);
  client.set_write_timeout(30);
  return client;
}

bool ServerProcess::wait_ready(std::chrono::milliseconds timeout) const {
  if (port_ == 0) return false;
  auto until = std::chrono::steady_clock::now() + timeout;
  httplib::Client probe = client();
  while (std::chrono::steady_clock::now() < until) {
    if (auto res = probe.Get("/readyz"); res && res->status == 200) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

std::optional<int> ServerProcess::stop(int signal_number, std::chrono::milliseconds timeout) {
  if (pid_ <= 0) return std::nullopt;
  ::kill(pid_, signal_number);
  std::optional<int> status = wait_for_exit(pid_, timeout);
  if (status) pid_ = -1;
  return status;
}

std::string ServerProcess::stderr_text() const { return read_file(stderr_path_); }

RunResult run_program(const std::vector<std::string>& argv_strings, std::chrono::milliseconds timeout) {
  std::vector<std::string> argv = argv_strings;
  std::vector<std::string> env = merged_environment({});
  char path_template[] = "/tmp/glint-run-stderr-XXXXXX";
  int stderr_fd = ::mkstemp(path_template);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, stderr_fd, STDERR_FILENO);
  auto argv_pointers = pointers(argv);
  auto env_pointers = pointers(env);
  pid_t pid = 0;
  RunResult result;
  int spawned = posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, argv_pointers.data(), env_pointers.data());
  posix_spawn_file_actions_destroy(&actions);
  ::close(stderr_fd);
  if (spawned == 0) {
    std::optional<int> status = wait_for_exit(pid, timeout);
    if (!status) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    } else if (WIFEXITED(*status)) {
      result.exit_code = WEXITSTATUS(*status);
    }
  }
  result.stderr_text = read_file(path_template);
  ::unlink(path_template);
  return result;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

std::string url_encode(const std::string& text) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : text) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += kDigits[c >> 4];
      out += kDigits[c & 15];
    }
  }
  return out;
}

std::optional<double> metrics_value(httplib::Client& client, const std::string& series) {
  auto res = client.Get("/metrics");
  if (!res || res->status != 200) return std::nullopt;
  std::istringstream lines(res->body);
  for (std::string line; std::getline(lines, line);) {
    if (line.size() > series.size() && line.compare(0, series.size(), series) == 0 && line[series.size()] == ' ')
      return std::stod(line.substr(series.size() + 1));
  }
  return std::nullopt;
}

}  // namespace glint::test
