// glint explain SCENE.json --at X,Y [--json]: POST /v1/explain's answer on
// the command line, the GL image rendered in this process.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>

#include <unistd.h>

#include "api/parse.h"
#include "api/presets.h"
#include "renderer/error.h"
#include "renderer/explain.h"
#include "renderer/renderer.h"
#include "server/cli_render.h"
#include "server/explain_json.h"

namespace glint {
namespace {

constexpr const char* kExplainUsage =
    "usage: glint explain [SCENE.json | -] [--preset NAME] --at X,Y [--json]\n"
    "                     [--egl auto|surfaceless|device]\n"
    "Explains pixel (X, Y) of the scene (top-left origin): what it sees, every term of the\n"
    "lighting equation there in double precision (emission, global ambient, each light's\n"
    "ambient, diffuse and specular with its attenuation and spot factor), the sum before and\n"
    "after clamping, and the 8-bit value of glint's GL image at the pixel with the difference\n"
    "explained. --json prints POST /v1/explain's JSON instead of the table (docs/EXPLAIN.md).\n";

struct ExplainArgs {
  std::string scene_path, preset;
  std::optional<std::pair<int, int>> at;
  bool json = false;
  EglPlatform platform = EglPlatform::automatic;
};

std::optional<int> coordinate(const std::string& text) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  return std::stoi(text);
}

std::optional<std::pair<int, int>> parse_at(const std::string& value) {
  const std::size_t comma = value.find(',');
  if (comma == std::string::npos) return std::nullopt;
  const auto x = coordinate(value.substr(0, comma)), y = coordinate(value.substr(comma + 1));
  if (!x || !y) return std::nullopt;
  return std::pair{*x, *y};
}

std::optional<ExplainArgs> parse_args(int argc, char** argv) {
  ExplainArgs args;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      std::cout << kExplainUsage;
      std::exit(0);
    }
    if (arg == "--json") {
      args.json = true;
      continue;
    }
    if ((arg == "-" || arg[0] != '-') && args.scene_path.empty()) {
      args.scene_path = arg;
      continue;
    }
    if (arg != "--at" && arg != "--preset" && arg != "--egl") {
      std::cerr << "glint: unknown option '" << arg << "'\n" << kExplainUsage;
      return std::nullopt;
    }
    if (i + 1 >= argc) {
      std::cerr << "glint: " << arg << " needs a value\n" << kExplainUsage;
      return std::nullopt;
    }
    const std::string v = argv[++i];
    if (arg == "--at") {
      args.at = parse_at(v);
      if (!args.at) {
        std::cerr << "glint: --at '" << v << "': expected X,Y, two whole numbers of pixels (0,0 is the top left)\n";
        return std::nullopt;
      }
    } else if (arg == "--preset") {
      args.preset = v;
    } else {
      if (v == "auto") args.platform = EglPlatform::automatic;
      else if (v == "surfaceless") args.platform = EglPlatform::surfaceless;
      else if (v == "device") args.platform = EglPlatform::device;
      else {
        std::cerr << "glint: --egl '" << v << "': expected auto, surfaceless or device\n";
        return std::nullopt;
      }
    }
  }
  if (!args.at) {
    std::cerr << "glint: explain needs --at X,Y (the pixel, 0,0 the top left)\n" << kExplainUsage;
    return std::nullopt;
  }
  if (args.preset.empty() == args.scene_path.empty() && !(args.preset.empty() && args.scene_path.empty())) {
    std::cerr << "glint: give a scene file or --preset NAME, not both\n";
    return std::nullopt;
  }
  return args;
}

std::optional<std::string> scene_text(const ExplainArgs& args) {
  if (!args.preset.empty()) {
    std::optional<nlohmann::json> document = preset_scene(args.preset);
    if (!document) {
      std::cerr << "glint: no preset named '" << args.preset << "' (glint presets lists them)\n";
      return std::nullopt;
    }
    return document->dump();
  }
  const std::string path = args.scene_path.empty() ? "-" : args.scene_path;
  if (path == "-" && ::isatty(STDIN_FILENO)) {
    std::cerr << "glint: no scene given: pass a scene file, - for stdin, or --preset NAME\n";
    return std::nullopt;
  }
  if (path == "-") return std::string(std::istreambuf_iterator<char>(std::cin), {});
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "glint: cannot read " << path << ": " << std::strerror(errno) << '\n';
    return std::nullopt;
  }
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

int run_explain_command(int argc, char** argv) {
  const auto args = parse_args(argc, argv);
  if (!args) return 2;
  const auto text = scene_text(*args);
  if (!text) return 2;
  try {
    Renderer renderer(RendererOptions{args->platform});
    ParseResult parsed = parse_scene_text(*text, renderer.gl_limits());
    if (!parsed.ok()) {
      for (const Problem& problem : parsed.problems) std::cerr << "glint: " << to_string(problem) << '\n';
      return 1;
    }
    const Scene& scene = *parsed.scene;
    const auto [x, y] = *args->at;
    if (x >= scene.width || y >= scene.height) {
      std::cerr << "glint: --at " << x << ',' << y << ": expected a pixel inside the " << scene.width << "x"
                << scene.height << " image (x below " << scene.width << ", y below " << scene.height << ")\n";
      return 1;
    }
    const Image image = renderer.render(gl_scene_for_explain(scene));
    std::array<int, 4> pixel{};
    const std::size_t at = (static_cast<std::size_t>(y) * static_cast<std::size_t>(scene.width) +
                            static_cast<std::size_t>(x)) * 4;
    for (std::size_t k = 0; k < 4; ++k) pixel[k] = image.rgba8[at + k];
    const nlohmann::ordered_json answer = explain_json(scene, explain_pixel(scene, x, y), pixel);
    std::cout << (args->json ? answer.dump(2) + "\n" : explain_table(answer));
  } catch (const Error& error) {
    std::cerr << "glint: " << error.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace glint
