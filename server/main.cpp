// glint: render lit scenes with headless OpenGL, from the command line or as
// an HTTP service.
#include <cstring>
#include <iostream>
#include <string_view>

#include "server/cli_models.h"
#include "server/cli_render.h"
#include "server/serve_main.h"
#include "server/version.h"
#include "server/worker_main.h"

namespace {

constexpr const char* kUsage =
    "usage: glint <command> [options]\n\n"
    "commands:\n"
    "  render   render a scene file (or a preset) to an image\n"
    "  explain  every term of the lighting equation at one pixel of a scene\n"
    "  presets  list the presets (the lecture's demos)\n"
    "  info     print the EGL platform, GL strings and limits\n"
    "  models   models add FILE: import a model file into the store, print its id\n"
    "  serve    run the HTTP/JSON rendering service\n\n"
    "glint <command> --help describes a command's options; glint --version prints the version.\n";

}  // namespace

int main(int argc, char** argv) {
  std::string_view command = argc > 1 ? argv[1] : "";
  // Each command gets the whole argv: its options start at argv[2].
  if (command == "render") return glint::run_render_command(argc, argv);
  if (command == "explain") return glint::run_explain_command(argc, argv);
  if (command == "presets") return glint::run_presets_command(argc, argv);
  if (command == "info") return glint::run_info_command(argc, argv);
  if (command == "models") return glint::run_models_command(argc, argv);
  if (command == "serve") return glint::run_serve_command(argc, argv);
  if (command == "worker") return glint::run_worker_command(argc, argv);  // internal: started by serve
  if (command == "--version" || command == "version") {
    std::cout << "glint " << glint::kVersion << '\n';
    return 0;
  }
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  std::cerr << (command.empty() ? "glint: no command given\n" : "glint: unknown command \"" + std::string(command) + "\"\n")
            << kUsage;
  return 2;
}
