#include "server/cli_render.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include <unistd.h>

#include "api/parse.h"
#include "api/presets.h"
#include "renderer/error.h"
#include "renderer/image_io.h"
#include "server/cli_models.h"

namespace glint {
namespace {

struct RenderArgs {
  std::string scene_path;  // "" with --preset; "-" for stdin
  std::string preset;
  std::string output = "-";
  std::optional<std::string> format;
  std::optional<int> png_compression;  // overrides the scene's pngCompression
  std::optional<int> width, height;    // override the scene's
  bool print_scene = false;            // print the scene JSON instead of rendering
  EglPlatform platform = EglPlatform::automatic;
  bool json = false;  // info only
  std::vector<std::pair<std::string, std::string>> models;  // --model NAME=FILE
};

constexpr const char* kRenderUsage =
    "usage: glint render [SCENE.json | -] [--preset NAME] [-o OUT] [--format png|png16|exr]\n"
    "                    [--width N] [--height N] [--png-compression 0-9] [--print-scene]\n"
    "                    [--egl auto|surfaceless|device] [--model NAME=FILE ...]\n"
    "Renders a scene (the JSON contract of docs/SCENE.md) to an image. OUT '-' is stdout\n"
    "(refused on a terminal); OUT's extension picks the format when --format is absent\n"
    "(.exr: exr). --print-scene prints the scene JSON (a preset's, to edit) with the\n"
    "overrides applied, and renders nothing. glint presets lists the presets.\n"
    "--model NAME=FILE imports a model file (docs/MODELS.md) that the scene names\n"
    "{\"shape\": \"model\", \"model\": \"NAME\"}; an id from glint models add works too.\n";

constexpr const char* kInfoUsage = "usage: glint info [--json] [--egl auto|surfaceless|device]\n";

std::optional<EglPlatform> parse_platform(const std::string& value) {
  if (value == "auto") return EglPlatform::automatic;
  if (value == "surfaceless") return EglPlatform::surfaceless;
  if (value == "device") return EglPlatform::device;
  return std::nullopt;
}

// What each option with a value expects, for the message when it is missing
// or wrong.
const char* expected_value(const std::string& option) {
  if (option == "-o" || option == "--output") return "a file path, or - for stdout";
  if (option == "--preset") return "a preset name (glint presets lists them)";
  if (option == "--format") return "png, png16 or exr";
  if (option == "--png-compression") return "a level 0-9";
  if (option == "--width" || option == "--height") return "a whole number of pixels";
  if (option == "--egl") return "auto, surfaceless or device";
  if (option == "--model") return "NAME=FILE (a model file the scene names as \"model\": \"NAME\")";
  return nullptr;
}

std::optional<int> pixels_value(const std::string& text) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  return std::stoi(text);  // the validator checks the range against the limits
}

// Parses argv[2..]; prints the problem and returns nullopt on a bad argument.
std::optional<RenderArgs> parse_args(int argc, char** argv, const char* usage) {
  RenderArgs args;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      std::cout << usage;
      std::exit(0);
    }
    if (arg == "--json") {
      args.json = true;
      continue;
    }
    if (arg == "--print-scene") {
      args.print_scene = true;
      continue;
    }
    if ((arg == "-" || arg[0] != '-') && args.scene_path.empty()) {
      args.scene_path = arg;
      continue;
    }
    const char* expected = expected_value(arg);
    if (!expected) {
      std::cerr << "glint: unknown option '" << arg << "'\n" << usage;
      return std::nullopt;
    }
    if (i + 1 >= argc) {
      std::cerr << "glint: " << arg << " needs a value: " << expected << '\n';
      return std::nullopt;
    }
    const std::string v = argv[++i];
    bool ok = true;
    if (arg == "-o" || arg == "--output") {
      args.output = v;
    } else if (arg == "--preset") {
      args.preset = v;
    } else if (arg == "--format") {
      ok = v == "png" || v == "png16" || v == "exr";
      args.format = v;
    } else if (arg == "--png-compression") {
      ok = v.size() == 1 && v[0] >= '0' && v[0] <= '9';
      if (ok) args.png_compression = v[0] - '0';
    } else if (arg == "--width" || arg == "--height") {
      std::optional<int> pixels = pixels_value(v);
      ok = pixels.has_value();
      (arg == "--width" ? args.width : args.height) = pixels;
    } else if (arg == "--model") {
      const std::size_t equals = v.find('=');
      ok = equals != std::string::npos && equals > 0 && equals + 1 < v.size();
      if (ok) args.models.emplace_back(v.substr(0, equals), v.substr(equals + 1));
    } else if (arg == "--egl") {
      std::optional<EglPlatform> platform = parse_platform(v);
      ok = platform.has_value();
      if (ok) args.platform = *platform;
    }
    if (!ok) {
      std::cerr << "glint: " << arg << " '" << v << "': expected " << expected << '\n';
      return std::nullopt;
    }
  }
  if (!args.preset.empty() && !args.scene_path.empty()) {
    std::cerr << "glint: both a scene file ('" << args.scene_path << "') and --preset " << args.preset
              << " were given: give one\n";
    return std::nullopt;
  }
  return args;
}

// The format OUT's extension names, where it names one.
std::optional<std::string> extension_format(const std::string& path) {
  auto ends_with = [&](std::string_view suffix) {
    return path.size() >= suffix.size() &&
           std::equal(suffix.rbegin(), suffix.rend(), path.rbegin(),
                      [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); });
  };
  if (ends_with(".exr")) return "exr";
  if (ends_with(".png")) return "png";  // png or png16
  return std::nullopt;
}

std::optional<std::string> read_all(const std::string& path) {
  if (path == "-") return std::string(std::istreambuf_iterator<char>(std::cin), {});
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void print_preset_names(std::ostream& out) {
  for (const PresetInfo& p : list_presets()) out << ' ' << p.name;
  out << '\n';
}

// The scene document named by the arguments, with --format, --width and
// --height applied. Text that is not a JSON object goes to the parser as it
// is, which reports it.
std::optional<std::string> scene_text(const RenderArgs& args) {
  std::optional<nlohmann::json> document;
  if (!args.preset.empty()) {
    document = preset_scene(args.preset);
    if (!document) {
      std::cerr << "glint: no preset named '" << args.preset << "'; presets:";
      print_preset_names(std::cerr);
      return std::nullopt;
    }
  } else {
    const std::string path = args.scene_path.empty() ? "-" : args.scene_path;
    if (path == "-" && ::isatty(STDIN_FILENO)) {
      if (args.scene_path.empty()) {
        std::cerr << "glint: no scene given: pass a scene file, - to read its JSON from stdin, or --preset "
                     "NAME; presets:";
        print_preset_names(std::cerr);
        return std::nullopt;
      }
      std::cerr << "glint: reading the scene JSON from stdin (end it with Ctrl-D)\n";
    }
    auto text = read_all(path);
    if (!text) {
      std::cerr << "glint: cannot read " << path << ": " << std::strerror(errno) << '\n';
      return std::nullopt;
    }
    if (!args.format && !args.width && !args.height) return text;
    document = nlohmann::json::parse(*text, nullptr, false);
    if (document->is_discarded() || !document->is_object()) return text;
  }
  if (args.format) (*document)["format"] = *args.format;
  if (args.width) (*document)["width"] = *args.width;
  if (args.height) (*document)["height"] = *args.height;
  return document->dump(args.print_scene ? 2 : -1);
}

// OUT's extension against the format: .exr without --format means exr; an
// extension that contradicts the format is refused rather than written.
bool settle_format(RenderArgs& args) {
  std::optional<std::string> named = extension_format(args.output);
  if (!named) return true;
  if (!args.format && *named == "exr") args.format = "exr";
  if (args.format && (*args.format == "exr") != (*named == "exr")) {
    std::cerr << "glint: " << args.output << " names " << (*named == "exr" ? "an EXR" : "a PNG")
              << " file but --format is " << *args.format << ": make them agree\n";
    return false;
  }
  return true;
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
            {"maxObjects", limits.max_objects},
            {"maxTessellation", kMaxTessellation}}}};
}

int run_render_command(int argc, char** argv) {
  auto args = parse_args(argc, argv, kRenderUsage);
  if (!args || !settle_format(*args)) return 2;
  auto text = scene_text(*args);
  if (!text) return 2;
  if (args->print_scene) {
    std::cout << *text << '\n';
    return 0;
  }
  if (args->output == "-" && ::isatty(STDOUT_FILENO)) {
    std::cerr << "glint: refusing to write an image to a terminal: give -o FILE, or redirect stdout "
                 "(glint render ... > out.png)\n";
    return 2;
  }
  try {
    CliModels models;
    for (const auto& [name, path] : args->models)
      if (!models.add(name, path)) return 1;
    Renderer renderer(RendererOptions{args->platform});
    Limits limits = renderer.gl_limits();
    limits.models = &models;
    ParseResult parsed = parse_scene_text(*text, limits);
    if (!parsed.ok()) {
      for (const Problem& problem : parsed.problems) std::cerr << "glint: " << to_string(problem) << '\n';
      return 1;
    }
    const Scene& scene = *parsed.scene;
    if (std::optional<std::string> named = extension_format(args->output);
        named && (*named == "exr") != (scene.format == ImageFormat::exr)) {
      std::cerr << "glint: " << args->output << " names " << (*named == "exr" ? "an EXR" : "a PNG")
                << " file but the scene's format is " << (scene.format == ImageFormat::exr ? "exr" : "png")
                << ": give --format, or an OUT that agrees\n";
      return 2;
    }
    Image image = renderer.render(models.drawable(scene));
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

int run_presets_command(int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    if (std::string_view(argv[i]) == "-h" || std::string_view(argv[i]) == "--help") {
      std::cout << "usage: glint presets\nLists the presets (glint render --preset NAME; --print-scene "
                   "prints one's JSON).\n";
      return 0;
    }
    std::cerr << "glint: presets takes no arguments, got '" << argv[i] << "'\n";
    return 2;
  }
  for (const PresetInfo& p : list_presets()) std::cout << p.name << "\n    " << p.title << ": " << p.description << '\n';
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
