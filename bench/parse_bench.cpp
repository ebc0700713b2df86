// glint_parse_bench: what one request body costs the HTTP thread, parse and
// validation (and the canonical text when the scene is valid), for the
// hostile bodies of tests/api/adversarial_bodies.h at 64 KiB, 1 MiB and 4 MiB
// (the default --max-body), and for the two scenes issue 11 measured.
// Counters per body: cpu_ms_per_KiB (flat across sizes when the cost is
// linear), canonical_per_body_byte (canonical text bytes / body bytes),
// problem_bytes (pointers, codes and messages of the problems answered).
//   build-dir/bench/glint_parse_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <ctime>

#include "api/canonical.h"
#include "api/parse.h"
#include "tests/api/adversarial_bodies.h"

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

void measure(benchmark::State& state, const std::string& body) {
  std::size_t canonical = 0, problems = 0;
  double cpu = 0;
  for (auto _ : state) {
    const double start = cpu_seconds();
    glint::ParseResult parsed = glint::parse_scene_text(body);
    canonical = parsed.ok() ? glint::canonical_text(*parsed.scene).size() : 0;
    cpu += cpu_seconds() - start;
    problems = 0;
    for (const glint::Problem& p : parsed.problems)
      problems += p.pointer.size() + p.code.size() + p.message.size();
    benchmark::DoNotOptimize(parsed);
  }
  const double kib = static_cast<double>(body.size()) / 1024;
  state.counters["body_KiB"] = kib;
  state.counters["cpu_ms_per_KiB"] = cpu * 1000 / static_cast<double>(state.iterations()) / kib;
  state.counters["canonical_per_body_byte"] =
      static_cast<double>(canonical) / static_cast<double>(body.size());
  state.counters["problem_bytes"] = static_cast<double>(problems);
}

void register_all() {
  for (const glint::adversarial::Body& body : glint::adversarial::bodies()) {
    for (const std::size_t size : {std::size_t{64} << 10, std::size_t{1} << 20, std::size_t{4} << 20}) {
      const std::string name = std::string(body.name) + "/" + std::to_string(size >> 10) + "KiB";
      benchmark::RegisterBenchmark(name.c_str(), [make = body.make, size](benchmark::State& state) {
        measure(state, make(size));
      })->Unit(benchmark::kMillisecond)->Iterations(size <= (64u << 10) ? 8 : size <= (1u << 20) ? 2 : 1);
    }
  }
  benchmark::RegisterBenchmark("issue_40000_keys/480KB", [](benchmark::State& state) {
    measure(state, glint::adversarial::issue_40000_keys());
  })->Unit(benchmark::kMillisecond)->Iterations(1);
  benchmark::RegisterBenchmark("issue_20000_materials/328KB", [](benchmark::State& state) {
    measure(state, glint::adversarial::issue_20000_materials());
  })->Unit(benchmark::kMillisecond)->Iterations(1);
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
