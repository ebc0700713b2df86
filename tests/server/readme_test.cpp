// The README's "## HTTP API" examples, run: every `curl` line of its ```sh
// blocks, with the test server's port for 8080, must exit 0 and return what
// its "# → ..." comment says. The commands reach 127.0.0.1 only.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "http_expect.h"
#include "server_process.h"

namespace glint::test {
namespace {

struct Example {
  std::string command;   // the line, its comment removed
  std::string expected;  // "PNG", "JSON", "problem+json 422", "Prometheus text"
};

// The text of one "## " section, up to the next.
std::string section(const std::string& markdown, const std::string& heading) {
  std::size_t start = markdown.find("\n" + heading + "\n");
  if (start == std::string::npos) return "";
  std::size_t end = markdown.find("\n## ", start + 1);
  return markdown.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

std::vector<Example> curl_examples(const std::string& text) {
  std::vector<Example> examples;
  std::istringstream lines(text);
  std::string line;
  bool in_sh = false;
  static const std::regex kMarker(R"(\s+#\s*→\s*(PNG|JSON|problem\+json \d{3}|Prometheus text)\b.*$)");
  while (std::getline(lines, line)) {
    if (!in_sh && line == "```sh") in_sh = true;
    else if (in_sh && line == "```") in_sh = false;
    else if (in_sh && line.rfind("curl ", 0) == 0) {
      std::smatch match;
      Example example;
      if (std::regex_search(line, match, kMarker)) {
        example.expected = match[1];
        example.command = line.substr(0, static_cast<std::size_t>(match.position(0)));
      } else {
        example.command = line;  // fails below: every example says what it returns
      }
      examples.push_back(example);
    }
  }
  return examples;
}

struct Ran {
  int exit_code = -1;
  std::string out;
};

// Runs the command from a script in `folder`, bounded by timeout(1).
Ran run_shell(const std::string& command, const std::filesystem::path& folder) {
  std::filesystem::path script = folder / "example.sh";
  std::ofstream(script) << "cd '" << folder.string() << "' || exit 99\n" << command << "\n";
  Ran ran;
  FILE* pipe = ::popen(("timeout 120 sh '" + script.string() + "'").c_str(), "r");
  if (!pipe) return ran;
  char buffer[65536];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) ran.out.append(buffer, n);
  int status = ::pclose(pipe);
  ran.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return ran;
}

TEST(Readme, EveryHttpApiCurlExampleRunsAndReturnsWhatItSays) {
  const std::string readme = read_file(GLINT_SOURCE_DIR "/README.md");
  const std::string text = section(readme, "## HTTP API");
  ASSERT_FALSE(text.empty()) << "README.md has no \"## HTTP API\" section";
  std::vector<Example> examples = curl_examples(text);
  ASSERT_GE(examples.size(), 10u);

  // One example per endpoint at least.
  std::set<std::string> missing = {"/v1/render", "/v1/compare", "/v1/explain", "/v1/models", "/v1/presets",
                                   "/v1/presets/", "/v1/info", "/healthz", "/readyz", "/metrics", "/openapi.json"};
  for (const Example& example : examples)
    for (auto it = missing.begin(); it != missing.end();)
      it = example.command.find("8080" + *it) != std::string::npos ? missing.erase(it) : std::next(it);
  EXPECT_TRUE(missing.empty()) << "no curl example for " << *missing.begin();

  std::filesystem::path folder = std::filesystem::temp_directory_path() / ("glint-readme-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  ServerProcess server({"--workers", "2", "--model-dir", (folder / "models").string()});  // uploads stay in the test's folder
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  const std::string here = "127.0.0.1:" + std::to_string(server.port());

  static const std::regex kHostPort(R"(([A-Za-z0-9.\-]+):(\d+)/)");
  for (Example example : examples) {
    SCOPED_TRACE(example.command);
    ASSERT_FALSE(example.expected.empty()) << "no \"# → what it returns\" comment";
    example.command = std::regex_replace(example.command, std::regex(R"(127\.0\.0\.1:8080)"), here);
    // Only curl, and only to this server: every pipeline stage is curl, every host:port ours.
    std::string rest = example.command;
    for (std::size_t bar; (bar = rest.find(" | ")) != std::string::npos; rest.erase(0, bar + 3))
      ASSERT_EQ(rest.substr(bar + 3).rfind("curl ", 0), 0u);
    for (std::sregex_iterator it(example.command.begin(), example.command.end(), kHostPort), end; it != end; ++it)
      ASSERT_EQ((*it)[0].str(), here + "/");

    Ran ran = run_shell(example.command, folder);
    ASSERT_EQ(ran.exit_code, 0) << ran.out;
    std::smatch output;
    std::string body = ran.out;
    if (std::regex_search(example.command, output, std::regex(R"( -o (\S+))"))) body = read_file((folder / output[1].str()).string());
    if (example.expected == "PNG") {
      EXPECT_TRUE(is_png(body)) << body.substr(0, 300);
    } else if (example.expected == "Prometheus text") {
      EXPECT_NE(body.find("# TYPE glint_"), std::string::npos) << body.substr(0, 300);
    } else {
      nlohmann::json json = nlohmann::json::parse(body, nullptr, false);
      EXPECT_FALSE(json.is_discarded()) << body.substr(0, 300);
      if (example.expected.rfind("problem+json ", 0) == 0 && !json.is_discarded()) {
        EXPECT_EQ(json.value("status", 0), std::stoi(example.expected.substr(13))) << body;
        EXPECT_TRUE(json.contains("errors") && !json["errors"].empty()) << body;
      }
    }
  }
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace glint::test
