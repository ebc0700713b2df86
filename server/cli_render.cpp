#include "server/cli_render.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>

#include "api/parse.h"
#include "api/presets.h"
#include "renderer/error.h"
#include "renderer/image_io.h"

namespace glint {
namespace {

struct RenderArgs {
  std::string scene_path;  // "" with --preset; "-" for stdin
  std::string preset;
  std::string output = "-";
  std::optional<std::string> format;
  std::optional<int> png_compression;  // overrides the scene's pngCompression
  EglPlatform platform = EglPlatform::automatic;
  bool json = false;  // info only
};

constexpr const char* kRenderUsage =
    "usage: glint render [SCENE.json | -] [--preset NAME] [-o OUT] [--format png|png16|exr]\n"
    "                    [--png-compression 0-9] [--egl auto|surfaceless|device]\n"
    "Renders a scene (the JSON contract of SCENE-V1.md) to an image; OUT '-' is stdout.\n";

constexpr const char* kInfoUsage = "usage: glint info [--json] [--egl auto|surfaceless|device]\n";

std::optional<EglPlatform> parse_platform(const std::string& value) {
  if (value == "auto") return EglPlatform::automatic;
  if (value == "surfaceless") return EglPlatform::surfaceless;
  if (value == "device") return EglPlatform::device;
  return std::nullopt;
}

// Parses argv[2..]; prints the problem and returns nullopt on a bad argument.
std::optional<RenderArgs> parse_args(int argc, char** argv, const char* usage) {
  RenderArgs args;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::optional<std::string> {
      if (i + 1 >= argc) return std::nullopt;
      return std::string(argv[++i]);
    };
    std::optional<std::string> v;
    if (arg == "-h" || arg == "--help") {
      std::cout << usage;
      std::exit(0);
    } else if (arg == "--json") {
      args.json = true;
    } else if ((arg == "-o" || arg == "--output") && (v = value())) {
      args.output = *v;
    } else if (arg == "--preset" && (v = value())) {
      args.preset = *v;
    } else if (arg == "--format" && (v = value())) {
      args.format = *v;
    } else if (arg == "--png-compression" && (v = value()) && v->size() == 1 && (*v)[0] >= '0' &&
               (*v)[0] <= '9') {
      args.png_compression = (*v)[0] - '0';
    } else if (arg == "--egl" && (v = value()) && parse_platform(*v)) {
      args.platform = *parse_platform(*v);
    } else if ((arg == "-" || arg[0] != '-') && args.scene_path.empty()) {
      args.scene_path = arg;
    } else {
      std::cerr << "glint: bad argument '" << arg << "'\n" << usage;
      return std::nullopt;
    }
  }
  return args;
}

std::optional<std::string> read_all(const std::string& path) {
  if (path == "-") return std::string(std::istreambuf_iterator<char>(std::cin), {});
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The scene document named by the arguments, with --format applied.
std::optional<std::string> scene_text(const RenderArgs& args) {
  std::optional<nlohmann::json> document;
  if (!args.preset.empty()) {
    document = preset_scene(args.preset);
    if (!document) {
      std::cerr << "glint: no preset named '" << args.preset << "'; presets:";
      for (const PresetInfo& p : list_presets()) std::cerr << ' ' << p.name;
      std::cerr << '\n';
      return std::nullopt;
    }
  } else {
    auto text = read_all(args.scene_path.empty() ? "-" : args.scene_path);
    if (!text) {
      std::cerr << "glint: cannot read " << args.scene_path << ": " << std::strerror(errno) << '\n';
      return std::nullopt;
    }
    if (!args.format) return text;
    document = nlohmann::json::parse(*text, nullptr, false);
    if (document->is_discarded() || !document->is_object()) return text;  // the parser reports it
  }
  if (args.format) (*document)["format"] = *args.format;
  return document->dump();
}

bool write_output(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  if (path == "-") {
    std::cout.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return static_cast<bool>(std::cout.flush());
  }
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(out.flush());
}

}  // namespace

nlohmann::json info_json(const GlInfo& gl, const Limits& limits) {
  return {{"egl", {{"platform", gl.egl_platform}, {"vendor", gl.egl_vendor}, {"version", gl.egl_version}}},
          {"gl",
           {{"vendor", gl.gl_vendor},
            {"renderer", gl.gl_renderer},
            {"version", gl.gl_version},
            {"glslVersion", gl.glsl_version},
            {"maxSamples", gl.max_samples},
            {"maxRenderbufferSize", gl.max_renderbuffer_size}}},
          {"limits",
           {{"maxLights", kMaxLights},
            {"maxWidth", limits.max_width},
            {"maxHeight", limits.max_height},
            {"maxPixels", limits.max_pixels},
            {"maxSamples", limits.max_samples},
            {"maxTriangles", limits.max_triangles},
            {"maxTessellation", kMaxTessellation}}}};
}

int run_render_command(int argc, char** argv) {
  auto args = parse_args(argc, argv, kRenderUsage);
  if (!args) return 2;
  auto text = scene_text(*args);
  if (!text) return 2;
  try {
    Renderer renderer(RendererOptions{args->platform});
    ParseResult parsed = parse_scene_text(*text, renderer.gl_limits());
    if (!parsed.ok()) {
      for (const Problem& problem : parsed.problems) std::cerr << "glint: " << to_string(problem) << '\n';
      return 1;
    }
    const Scene& scene = *parsed.scene;
    Image image = renderer.render(scene);
    EncodeOptions encode;
    encode.png_compression = args->png_compression.value_or(scene.png_compression);
    if (!write_output(args->output, encode_image(image, encode))) {
      std::cerr << "glint: cannot write " << args->output << '\n';
      return 1;
    }
  } catch (const Error& error) {
    std::cerr << "glint: " << error.what() << '\n';
    return 1;
  }
  return 0;
}

int run_info_command(int argc, char** argv) {
  auto args = parse_args(argc, argv, kInfoUsage);
  if (!args) return 2;
  try {
    Renderer renderer(RendererOptions{args->platform});
    nlohmann::json info = info_json(renderer.info(), renderer.gl_limits());
    if (args->json) {
      std::cout << info.dump(2) << '\n';
      return 0;
    }
    for (const auto& [section, fields] : info.items())
      for (const auto& [key, value] : fields.items())
        std::cout << section << '.' << key << ": " << (value.is_string() ? value.get<std::string>() : value.dump())
                  << '\n';
  } catch (const Error& error) {
    std::cerr << "glint: " << error.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace glint
