// PNG encoding, the largest part of a small request (docs/PERFORMANCE.md):
// OpenImageIO's libpng/zlib writer at zlib levels 1, 6 (its default) and 9
// against glint's libdeflate writer (renderer/png_encoder.h) at levels 0-9
// and each PNG filter, on the same rendered images. Reports time and bytes
// (the "bytes" counter) side by side in one run. channels/<preset>/rgb and
// /rgba: every preset at the default level, as encoded (opaque: RGB) and
// with one alpha made 254 so that the same pixels are written as RGBA.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "api/parse.h"
#include "api/presets.h"
#include "renderer/image_io.h"
#include "renderer/png_encoder.h"
#include "renderer/renderer.h"

namespace glint {
namespace {

const std::vector<std::pair<std::string, Image>>& images() {
  static const auto rendered = [] {
    Renderer renderer;
    std::vector<std::pair<std::string, Image>> out;
    for (const char* name : {"sphere", "teddy-bear"}) {
      Scene scene = *parse_scene(*preset_scene(name)).scene;
      out.emplace_back(name, renderer.render(scene));
    }
    return out;
  }();
  return rendered;
}

void bench_oiio(benchmark::State& state, int image, int level) {
  const Image& pixels = images()[image].second;
  EncodeOptions options;
  options.png_encoder = PngEncoder::oiio;
  options.png_compression = level;
  std::size_t bytes = 0;
  for (auto _ : state) bytes = encode_image(pixels, options).size();
  state.counters["bytes"] = static_cast<double>(bytes);
}

void bench_libdeflate(benchmark::State& state, int image, int level, PngFilter filter) {
  const Image& pixels = images()[image].second;
  std::size_t bytes = 0;
  for (auto _ : state) bytes = encode_png(pixels, level, filter).size();
  state.counters["bytes"] = static_cast<double>(bytes);
}

// Every preset as rendered (opaque ones RGB), and the same pixels forced to RGBA.
const std::vector<std::pair<std::string, Image>>& preset_images() {
  static const auto rendered = [] {
    Renderer renderer;
    std::vector<std::pair<std::string, Image>> out;
    for (const PresetInfo& preset : list_presets()) {
      Scene scene = *parse_scene(*preset_scene(preset.name)).scene;
      scene.format = ImageFormat::png;
      out.emplace_back(preset.name, renderer.render(scene));
    }
    return out;
  }();
  return rendered;
}

void bench_channels(benchmark::State& state, std::size_t preset, bool force_alpha) {
  Image pixels = preset_images()[preset].second;
  if (force_alpha && stored_channels(pixels) == 3) pixels.rgba8[3] = 254;
  std::size_t bytes = 0;
  for (auto _ : state) bytes = encode_image(pixels).size();
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["channels"] = stored_channels(pixels);
}

const char* filter_name(PngFilter filter) {
  static const char* kNames[] = {"none", "sub", "up", "average", "paeth"};
  return kNames[static_cast<int>(filter)];
}

int register_all() {
  for (int image = 0; image < 2; ++image) {
    const std::string name = image == 0 ? "sphere-512" : "teddy-bear-512";
    for (int level : {1, 6, 9})
      benchmark::RegisterBenchmark(("oiio/" + name + "/level" + std::to_string(level)).c_str(), bench_oiio, image,
                                   level)
          ->Unit(benchmark::kMillisecond);
    for (PngFilter filter : {PngFilter::none, PngFilter::sub, PngFilter::up, PngFilter::paeth})
      for (int level : {0, 1, 3, 6, 9})
        benchmark::RegisterBenchmark(("libdeflate/" + name + "/" + filter_name(filter) + "/level" +
                                      std::to_string(level))
                                         .c_str(),
                                     bench_libdeflate, image, level, filter)
            ->Unit(benchmark::kMillisecond);
  }
  for (std::size_t preset = 0; preset < list_presets().size(); ++preset)
    for (bool force_alpha : {false, true})
      benchmark::RegisterBenchmark(("channels/" + list_presets()[preset].name + (force_alpha ? "/rgba" : "/rgb")).c_str(),
                                   bench_channels, preset, force_alpha)
          ->Unit(benchmark::kMillisecond);
  return 0;
}

const int kRegistered = register_all();

}  // namespace
}  // namespace glint

BENCHMARK_MAIN();
