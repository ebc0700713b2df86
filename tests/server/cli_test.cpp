// The command line's edges (issue 16 item 9): what `glint render` does with a
// terminal on stdout or stdin, conflicting arguments, OUT's extension, missing
// values; `glint presets`, --print-scene and the size overrides.
#include <fcntl.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "http_expect.h"
#include "server_process.h"

namespace glint::test {
namespace {

struct CliResult {
  int exit_code = -1;  // -1: killed at the timeout
  std::string out, err;
};

enum class Stream { file, terminal };

// Runs glint with stdin and stdout each a file (stdin: /dev/null) or a
// pseudo-terminal; 60 s at most.
CliResult run_glint(const std::vector<std::string>& arguments, Stream in = Stream::file,
                    Stream out = Stream::file) {
  const std::string dir = std::filesystem::temp_directory_path() / ("glint-cli-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string out_path = dir + "/stdout", err_path = dir + "/stderr";
  int master = -1, terminal = -1;
  if (in == Stream::terminal || out == Stream::terminal) {
    EXPECT_EQ(::openpty(&master, &terminal, nullptr, nullptr, nullptr), 0);
  }
  std::vector<std::string> argv = {kGlintBinary};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  std::vector<char*> pointers;
  for (std::string& a : argv) pointers.push_back(a.data());
  pointers.push_back(nullptr);
  pid_t pid = ::fork();
  if (pid == 0) {
    int stdin_fd = in == Stream::terminal ? terminal : ::open("/dev/null", O_RDONLY);
    int stdout_fd = out == Stream::terminal ? terminal : ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int stderr_fd = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(stdin_fd, STDIN_FILENO);
    ::dup2(stdout_fd, STDOUT_FILENO);
    ::dup2(stderr_fd, STDERR_FILENO);
    ::execv(pointers[0], pointers.data());
    ::_exit(127);
  }
  CliResult result;
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      status = -1;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (status != -1 && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (master >= 0) ::close(master), ::close(terminal);
  result.out = read_file(out_path);
  result.err = read_file(err_path);
  std::filesystem::remove_all(dir);
  return result;
}

std::string temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("glint-cli-" + std::to_string(::getpid()) + "-" + name);
}

TEST(Cli, RefusesToWriteAnImageToATerminal) {
  CliResult r = run_glint({"render", "--preset", "sphere"}, Stream::file, Stream::terminal);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("refusing to write an image to a terminal"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("-o FILE"), std::string::npos) << r.err;
}

TEST(Cli, NoSceneAndATerminalOnStdinSaysWhatItExpects) {
  CliResult r = run_glint({"render", "-o", temp_path("never.png")}, Stream::terminal);
  EXPECT_EQ(r.exit_code, 2) << "it must not wait for input nobody was asked for";
  EXPECT_NE(r.err.find("no scene given"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("teddy-bear"), std::string::npos) << "the presets are listed: " << r.err;
  EXPECT_FALSE(std::filesystem::exists(temp_path("never.png")));
}

TEST(Cli, APresetAndASceneFileTogetherAreAnError) {
  CliResult r = run_glint({"render", "scene.json", "--preset", "sphere", "-o", temp_path("x.png")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("both a scene file ('scene.json') and --preset sphere"), std::string::npos) << r.err;
}

TEST(Cli, AMissingValueSaysWhatTheOptionTakes) {
  CliResult r = run_glint({"render", "--preset"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--preset needs a value: a preset name (glint presets lists them)"), std::string::npos) << r.err;
  r = run_glint({"render", "--preset", "sphere", "--width", "wide"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--width 'wide': expected a whole number of pixels"), std::string::npos) << r.err;
  r = run_glint({"render", "--frobnicate"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown option '--frobnicate'"), std::string::npos) << r.err;
}

TEST(Cli, TheExtensionExrPicksTheFormat) {
  const std::string path = temp_path("sphere.exr");
  CliResult r = run_glint({"render", "--preset", "sphere", "--width", "32", "--height", "32", "-o", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string bytes = read_file(path);
  std::filesystem::remove(path);
  ASSERT_GE(bytes.size(), 4u);
  EXPECT_EQ(bytes.substr(0, 4), std::string("\x76\x2f\x31\x01", 4)) << "OpenEXR's magic number";
}

TEST(Cli, AnExtensionThatContradictsTheFormatIsRefused) {
  CliResult r = run_glint({"render", "--preset", "sphere", "--format", "png", "-o", temp_path("a.exr")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("names an EXR file but --format is png"), std::string::npos) << r.err;
  r = run_glint({"render", "--preset", "sphere", "--format", "exr", "-o", temp_path("a.png")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("names a PNG file but --format is exr"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(temp_path("a.png")));
}

TEST(Cli, SizeOverridesReachTheImage) {
  const std::string path = temp_path("small.png");
  CliResult r = run_glint({"render", "--preset", "sphere", "--width", "64", "--height", "32", "-o", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string png = read_file(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(is_png(png));
  EXPECT_EQ(png_size(png), std::make_pair(64u, 32u));
}

TEST(Cli, PrintSceneGivesAPresetsJsonToEdit) {
  CliResult r = run_glint({"render", "--preset", "teddy-bear", "--print-scene", "--width", "200"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json scene = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_TRUE(scene.is_object()) << r.out;
  EXPECT_EQ(scene["width"], 200);
  EXPECT_FALSE(scene.contains("title")) << "a scene, not a preset file: it must render as it is";
  EXPECT_TRUE(scene.contains("objects"));
}

TEST(Cli, PresetsListsEveryPresetWithItsDescription) {
  CliResult r = run_glint({"presets"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(GLINT_SOURCE_DIR "/presets")) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    const std::string name = entry.path().stem();
    nlohmann::json preset = nlohmann::json::parse(read_file(entry.path()));
    EXPECT_NE(r.out.find(name + "\n"), std::string::npos) << name;
    EXPECT_NE(r.out.find(preset["description"].get<std::string>()), std::string::npos) << name;
  }
  EXPECT_GT(count, 5);
}

}  // namespace
}  // namespace glint::test

namespace glint::test {
namespace {

TEST(Cli, ExplainPrintsTheTermsAtAPixel) {
  const std::string scene = temp_path("explain.json");
  std::ofstream(scene) << R"({"width": 32, "height": 32, "lights": [{"position": [0, 0, 3, 1],
    "linearAttenuation": 0.5}], "objects": [{"shape": "sphere", "material": {"specular": 1, "shininess": 0}}]})";
  CliResult table = run_glint({"explain", scene, "--at", "16,16"});
  EXPECT_EQ(table.exit_code, 0) << table.err;
  for (const char* text : {"object 0 (sphere)", "light 0 (point)", "att ", "emission", "global ambient",
                           "diffuse", "specular", "GL image rgba8", "c_pri (before clamp)"})
    EXPECT_NE(table.out.find(text), std::string::npos) << text << " in\n" << table.out;
  CliResult json = run_glint({"explain", scene, "--at", "16,16", "--json"});
  EXPECT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json answer = nlohmann::json::parse(json.out, nullptr, false);
  ASSERT_TRUE(answer.is_object()) << json.out;
  EXPECT_EQ(answer["lights"][0]["specularPower"], 1);  // shininess 0, the gate open
  EXPECT_EQ(answer["x"], 16);
  CliResult outside = run_glint({"explain", scene, "--at", "32,0"});
  EXPECT_EQ(outside.exit_code, 1);
  EXPECT_NE(outside.err.find("inside the 32x32 image"), std::string::npos) << outside.err;
  CliResult bad = run_glint({"explain", scene, "--at", "3"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("X,Y"), std::string::npos) << bad.err;
  std::filesystem::remove(scene);
}

}  // namespace
}  // namespace glint::test
