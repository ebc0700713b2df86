// glint_first_request: what a fresh worker process pays before and for its
// first request. Run it as a new process each time (bench/first_request.py):
//   glint_first_request [--warm-up] [--uber] [--preset NAME]...
// prints one JSON line: start-up (EGL + context), warm_up(), and each named
// preset's first and second render+encode, in ms.
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "api/parse.h"
#include "api/presets.h"
#include "renderer/clock.h"
#include "renderer/image_io.h"
#include "renderer/renderer.h"

namespace {

using glint::Clock;
using glint::ms_since;

double render_and_encode(glint::Renderer& renderer, const glint::Scene& scene) {
  const auto start = Clock::now();
  const glint::Image image = renderer.render(scene);
  encode_image(image);
  return ms_since(start);
}

}  // namespace

int main(int argc, char** argv) {
  bool warm_up = false, uber = false;
  std::vector<std::string> presets;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--warm-up")
      warm_up = true;
    else if (arg == "--uber")
      uber = true;
    else if (arg == "--preset" && i + 1 < argc)
      presets.push_back(argv[++i]);
    else {
      std::fprintf(stderr, "usage: glint_first_request [--warm-up] [--uber] [--preset NAME]...\n");
      return 2;
    }
  }
  if (presets.empty()) presets.push_back("sphere");
  std::vector<glint::Scene> scenes;
  for (const std::string& name : presets) {
    const auto json = glint::preset_scene(name);
    glint::ParseResult parsed = json ? glint::parse_scene(*json) : glint::ParseResult{};
    if (!parsed.scene) {
      std::fprintf(stderr, "glint_first_request: no preset \"%s\"\n", name.c_str());
      return 2;
    }
    scenes.push_back(std::move(*parsed.scene));
  }
  auto start = Clock::now();
  glint::Renderer renderer(glint::RendererOptions{.uber_shader = uber});
  const double startup_ms = ms_since(start);
  glint::WarmUpStats warm;
  if (warm_up) warm = renderer.warm_up();
  std::printf("{\"startup_ms\": %.2f, \"warm_up_ms\": %.2f, \"warm_up_programs\": %d", startup_ms,
              warm.elapsed_ms, warm.programs);
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const double first = render_and_encode(renderer, scenes[i]);
    const double second = render_and_encode(renderer, scenes[i]);
    std::printf(", \"%s\": {\"first_ms\": %.2f, \"second_ms\": %.2f}", presets[i].c_str(), first,
                second);
  }
  std::printf("}\n");
  return 0;
}
