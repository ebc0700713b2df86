// Starts the real `glint serve` binary on a free loopback port (--port 0; the
// port is read from its first line of stdout) and stops it. Its stderr (the
// access log) goes to a file the test can read.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <httplib.h>
#include <nlohmann/json.hpp>

namespace glint::test {

// This build's glint, or the one GLINT_TEST_BINARY names: CI's asan stage
// runs these tests against the ASan + UBSan build of the server and workers.
inline const std::string kGlintBinary = [] {
  const char* other = std::getenv("GLINT_TEST_BINARY");
  return std::string(other != nullptr && *other != '\0' ? other : GLINT_BINARY_DIR "/server/glint");
}();

class ServerProcess {
 public:
  // `arguments` follow "glint serve --host 127.0.0.1 --port 0"; `environment`
  // is added to this process's.
  explicit ServerProcess(std::vector<std::string> arguments = {},
                         std::map<std::string, std::string> environment = {});
  ~ServerProcess();  // SIGKILL if still running
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  httplib::Client client() const;

  // Polls /readyz until 200; false on timeout.
  bool wait_ready(std::chrono::milliseconds timeout = std::chrono::seconds(60)) const;
  // Sends the signal and waits for the exit; the wait status, or nullopt on timeout.
  std::optional<int> stop(int signal_number, std::chrono::milliseconds timeout = std::chrono::seconds(60));
  std::string stderr_text() const;

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  std::string stderr_path_;
};

// Runs a program to completion; its exit status (or -1) and its stderr.
struct RunResult {
  int exit_code = -1;
  std::string stderr_text;
};
RunResult run_program(const std::vector<std::string>& argv, std::chrono::milliseconds timeout);

std::string read_file(const std::string& path);
std::string url_encode(const std::string& text);  // every byte but unreserved ones as %XX
// The value of one /metrics series, e.g. "glint_cache_hits_total" or
// "glint_http_requests_total{route=\"/healthz\",method=\"GET\",status=\"200\"}".
std::optional<double> metrics_value(httplib::Client& client, const std::string& series);

}  // namespace glint::test
