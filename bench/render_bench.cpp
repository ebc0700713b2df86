// glint_bench: every comparison runs its two sides interleaved in the same
// benchmark loop (A, B, B, A, ...), on the same scene, so that the ratios
// hold on a shared, noisy machine; each reports the medians of its sides and
// their ratio as counters (docs/PERFORMANCE.md).
//
//   uber/<scene>/<shade>:     specialized programs vs one uber-shader;
//                             speedup = uber_ms / specialized_ms
//   legacy/<scene>/<shade>:   glint vs Mesa's fixed-function pipeline (the
//                             conformance test's reference) on the same
//                             triangles; ratio = glint_ms / legacy_ms
//   pipeline/<scene>/<size>:  render, render+readback, render+readback+encode
//   readback/<size>:          glReadPixels into memory vs into a pixel-pack buffer, mapped
//
// "render" is RenderTimings::render_ms: make current, clear, draw, glFinish.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_scenes.h"
#include "renderer/allocator.h"
#include "renderer/clock.h"
#include "renderer/egl_context.h"
#include "renderer/gl.h"
#include "renderer/image_io.h"
#include "renderer/renderer.h"
#include "tests/renderer/legacy_gl.h"

namespace glint::bench {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct Renderers {
  std::unique_ptr<Renderer> specialized, uber;
  std::unique_ptr<test::LegacyRenderer> legacy;
};

// Times two sides, alternating which goes first; each returns its ms.
template <typename A, typename B>
void interleave(benchmark::State& state, A&& a, B&& b, const char* a_name, const char* b_name,
                const char* ratio_name) {
  a(), b();  // compile, JIT and upload outside the timing
  std::vector<double> as, bs;
  bool a_first = true;
  for (auto _ : state) {
    double ta, tb;
    if (a_first)
      ta = a(), tb = b();
    else
      tb = b(), ta = a();
    a_first = !a_first;
    as.push_back(ta);
    bs.push_back(tb);
    state.SetIterationTime((ta + tb) / 1000);
  }
  const double ma = median(as), mb = median(bs);
  state.counters[a_name] = ma;
  state.counters[b_name] = mb;
  state.counters[ratio_name] = ma > 0 ? mb / ma : 0;
}

void register_uber(Renderers& r, const NamedScene& s, const std::string& shade) {
  benchmark::RegisterBenchmark(("uber/" + s.name + "/" + shade).c_str(),
                               [&r, s](benchmark::State& state) {
                                 auto time = [&s](Renderer& renderer) {
                                   return [&s, &renderer] {
                                     RenderStats stats;
                                     renderer.render(s.scene, &stats);
                                     return stats.timings.render_ms;
                                   };
                                 };
                                 // speedup: how many times faster the specialized programs draw.
                                 interleave(state, time(*r.specialized), time(*r.uber),
                                            "specialized_ms", "uber_ms", "speedup");
                               })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

// The legacy pipeline has no phong and no reflection term: those become
// smooth and the half vector, in both sides.
Scene legacy_compatible(Scene scene) {
  for (Object& object : scene.objects)
    if (object.shade_model == ShadeModel::phong) object.shade_model = ShadeModel::smooth;
  scene.light_model.specular_term = SpecularTerm::half_vector;
  scene.samples = 1;
  scene.format = ImageFormat::png;
  return scene;
}

void register_legacy(Renderers& r, const NamedScene& s, const std::string& shade) {
  benchmark::RegisterBenchmark(("legacy/" + s.name + "/" + shade).c_str(),
                               [&r, s](benchmark::State& state) {
                                 const Scene scene = legacy_compatible(s.scene);
                                 auto legacy = [&] {
                                   RenderTimings timings;
                                   r.legacy->render(scene, &timings);
                                   return timings.render_ms;
                                 };
                                 auto ours = [&] {
                                   RenderStats stats;
                                   r.specialized->render(scene, &stats);
                                   return stats.timings.render_ms;
                                 };
                                 // ratio = glint_ms / legacy_ms (the goal: at most 1.0 for smooth).
                                 interleave(state, legacy, ours, "legacy_ms", "glint_ms", "ratio");
                               })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

void register_pipeline(Renderers& r, const NamedScene& s, int size) {
  const std::string name = "pipeline/" + s.name + "/" + std::to_string(size);
  benchmark::RegisterBenchmark(
      name.c_str(),
      [&r, s](benchmark::State& state) {
        r.specialized->render(s.scene);
        std::vector<double> render, readback, encode;
        std::size_t bytes = 0;
        for (auto _ : state) {
          RenderStats stats;
          const Image image = r.specialized->render(s.scene, &stats);
          const auto start = Clock::now();
          bytes = encode_image(image).size();
          const double encode_ms = ms_since(start);
          render.push_back(stats.timings.render_ms);
          readback.push_back(stats.timings.readback_ms);
          encode.push_back(encode_ms);
          state.SetIterationTime((stats.timings.render_ms + stats.timings.readback_ms + encode_ms) /
                                 1000);
        }
        const double m_render = median(render), m_readback = median(readback),
                     m_encode = median(encode);
        state.counters["render_ms"] = m_render;
        state.counters["readback_ms"] = m_readback;
        state.counters["encode_ms"] = m_encode;
        state.counters["render+readback_ms"] = m_render + m_readback;
        state.counters["total_ms"] = m_render + m_readback + m_encode;
        state.counters["encode_share"] = m_encode / (m_render + m_readback + m_encode);
        state.counters["png_bytes"] = static_cast<double>(bytes);
      })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

// Readback two ways (issue 13): glReadPixels into client memory, as the
// renderer reads (a fresh vector per image), against into a pixel-pack buffer
// that is then mapped, where an encoder could read the pixels in place.
// Each time the framebuffer is cleared to another colour first, so neither
// side reads what the other just read. ratio = pbo_ms / direct_ms.
class ReadbackTarget {
 public:
  explicit ReadbackTarget(int size) : size_(size) {
    glCreateRenderbuffers(1, &colour_);
    glNamedRenderbufferStorage(colour_, GL_RGBA8, size, size);
    glCreateFramebuffers(1, &framebuffer_);
    glNamedFramebufferRenderbuffer(framebuffer_, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    glCreateBuffers(1, &pack_);
    glNamedBufferStorage(pack_, bytes(), nullptr, GL_MAP_READ_BIT);
    check_gl("ReadbackTarget");
  }
  ~ReadbackTarget() {
    glDeleteBuffers(1, &pack_);
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteRenderbuffers(1, &colour_);
  }
  std::size_t bytes() const { return static_cast<std::size_t>(size_) * size_ * 4; }
  void clear(float shade) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, size_, size_);
    glClearColor(shade, 1 - shade, 0.5f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
  }
  double direct() {
    const auto start = Clock::now();
    std::vector<std::uint8_t> pixels(bytes());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size_, size_, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    benchmark::DoNotOptimize(pixels.data());
    const double ms = ms_since(start);
    check_gl("direct readback");
    return ms;
  }
  double pbo() {
    const auto start = Clock::now();
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pack_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size_, size_, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    const void* mapped = glMapNamedBufferRange(pack_, 0, static_cast<GLsizeiptr>(bytes()), GL_MAP_READ_BIT);
    benchmark::DoNotOptimize(mapped);
    const double ms = ms_since(start);  // the pixels readable in place: what the encoder would get
    glUnmapNamedBuffer(pack_);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    check_gl("pixel-pack readback");
    return ms;
  }

 private:
  int size_;
  GLuint colour_ = 0, framebuffer_ = 0, pack_ = 0;
};

void register_readback(Renderers& r, int size) {
  benchmark::RegisterBenchmark(("readback/" + std::to_string(size)).c_str(),
                               [&r, size](benchmark::State& state) {
                                 r.specialized->render(Scene{});  // its context current
                                 ReadbackTarget target(size);
                                 float shade = 0;
                                 auto cleared = [&](auto read) {
                                   return [&target, &shade, read] {
                                     target.clear(shade = shade > 0.9f ? 0 : shade + 0.1f);
                                     return (target.*read)();
                                   };
                                 };
                                 interleave(state, cleared(&ReadbackTarget::direct), cleared(&ReadbackTarget::pbo),
                                            "direct_ms", "pbo_ms", "ratio");
                               })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

void register_all(Renderers& r) {
  for (ShadeModel shade : {ShadeModel::flat, ShadeModel::smooth, ShadeModel::phong})
    for (const NamedScene& s : canonical_scenes(shade)) register_uber(r, s, shade_name(shade));
  for (const NamedScene& s : preset_scenes()) register_uber(r, s, "as-is");
  for (ShadeModel shade : {ShadeModel::flat, ShadeModel::smooth})
    for (const NamedScene& s : canonical_scenes(shade)) register_legacy(r, s, shade_name(shade));
  for (const NamedScene& s : preset_scenes()) register_legacy(r, s, "as-is");
  // The scenes bench/http_bench.py sends, from the same files, so that the
  // HTTP overhead ratio compares the very same requests: the sphere, the
  // torus under 8 lights in phong, and the teddy-bear preset.
  std::vector<NamedScene> http_scenes = {json_scene(GLINT_SOURCE_DIR "/bench/scenes/sphere-64x32-1light.json"),
                                         json_scene(GLINT_SOURCE_DIR "/bench/scenes/torus-8lights-phong.json")};
  for (NamedScene& s : preset_scenes())
    if (s.name == "preset/teddy-bear") http_scenes.push_back({"teddy-bear", s.scene});
  for (int size : {512, 1024}) register_readback(r, size);
  for (int size : {256, 512, 1024})
    for (NamedScene s : http_scenes) {
      s.scene.width = s.scene.height = size;
      register_pipeline(r, s, size);
    }
}

}  // namespace
}  // namespace glint::bench

int main(int argc, char** argv) {
  glint::keep_freed_memory();  // as a render worker does: frames pay no page faults for freed buffers
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  glint::bench::Renderers renderers;
  renderers.specialized = std::make_unique<glint::Renderer>();
  renderers.uber = std::make_unique<glint::Renderer>(glint::RendererOptions{.uber_shader = true});
  renderers.legacy = std::make_unique<glint::test::LegacyRenderer>(
      glint::platform_from_environment(glint::EglPlatform::surfaceless));
  benchmark::AddCustomContext("gl_renderer", renderers.specialized->info().gl_renderer);
  benchmark::AddCustomContext("gl_version", renderers.specialized->info().gl_version);
  benchmark::AddCustomContext("legacy", renderers.legacy->description());
  glint::bench::register_all(renderers);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
