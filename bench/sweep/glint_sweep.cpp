// glint_sweep (issue 5, item 3): the speed-accuracy trade, measured.
//
// On four canonical scenes it sweeps shade model x tessellation (fixed levels
// and detail "auto" at maxPixelError 0.5 and 0.25, with maxShadingError twice
// that: 1 and 0.5 levels) x samples x image size,
// and for every setting records the median in-process time of Renderer::render
// (render + readback) and of render + encode, the median end-to-end time of
// POST /v1/render to a `glint serve` it starts on loopback (one worker, image
// cache off; request sent to whole PNG received, one keep-alive connection;
// --no-http skips it), the triangle count, and the error against the exact
// reference renderer (supersample 8, rendered once per scene and size). The
// process keeps freed memory as a worker does (renderer/allocator.h), so both
// times pay the same allocation costs. Writes, under --out:
//   sweep.csv   one row per setting (pareto = 1 on its scene+size's front)
//   front.csv   the Pareto-optimal rows, per scene+size, by in-process time
//   front-http.csv  the same by end-to-end time (pareto_http = 1)
//   summary.md  per scene+size: the front as a table, and auto's distance to it
// bench/sweep/pareto.gp plots sweep.csv and a front into pareto*.png.
//
// The front minimises (render + readback time, mean error). "Distance" of a
// point from the front is given two ways: time_gap = its time over the time of
// the fastest front point at least as accurate (1 = nothing faster is as
// good), and err_gap = its mean error over the smallest front error at no
// more time (1 = nothing as fast is more accurate). A point on the front has
// both equal to 1.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <httplib.h>

#include "api/parse.h"
#include "api/presets.h"
#include "renderer/allocator.h"
#include "renderer/clock.h"
#include "renderer/compare.h"
#include "renderer/image_io.h"
#include "renderer/reference_renderer.h"
#include "renderer/renderer.h"
#include "tests/server/server_process.h"

namespace {

using glint::Clock;
using glint::ms_since;
using json = nlohmann::json;

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// ---- the canonical scenes -------------------------------------------------

// How a scene's tessellation is set to fixed level n (8..128).
enum class Tessellate { sphere, torus, square };

struct CanonicalScene {
  std::string name;
  json document;  // without size, samples, shade model, detail
  Tessellate tessellate;
  std::vector<int> levels;  // fixed levels swept
};

json sphere_highlight() {
  return json::parse(R"({
    "camera": {"eye": [0, 0, 5], "fovy": 40},
    "lights": [{"position": [2, 2, 3, 1], "diffuse": 1, "specular": 1}],
    "objects": [{"shape": "sphere",
                 "material": {"color": [0.8, 0.3, 0.2], "specular": 1, "shininess": 128}}]
  })");
}

// One spotlight on a square that fills the view: at 1x1 its vertices are
// unlit, so Gouraud needs subdivisions where phong does not.
json spotlight_square() {
  return json::parse(R"({
    "camera": {"eye": [0, 0, 6], "fovy": 30},
    "lightModel": {"ambient": 0.1},
    "lights": [{"position": [0, 0, 1.5, 1], "spotDirection": [0, 0, -1], "spotCutoff": 25,
                "spotExponent": 4, "diffuse": 0.9, "specular": 0.3}],
    "objects": [{"shape": "square",
                 "material": {"color": 0.8, "specular": 0.3, "shininess": 20},
                 "transform": [{"translate": [-1.6, -1.6, 0]}, {"scale": [3.2, 3.2, 1]}]}]
  })");
}

json teddy_bear() {
  auto preset = glint::preset_scene("teddy-bear");
  if (!preset) throw std::runtime_error("no teddy-bear preset");
  return *preset;
}

// Two directional, two point, two attenuated point and two (attenuated) spot
// lights on a tilted torus.
json torus_eight_lights() {
  return json::parse(R"({
    "camera": {"eye": [0, 0, 4.5], "fovy": 45},
    "lights": [
      {"position": [1, 1, 1, 0], "diffuse": [0.4, 0.1, 0.1], "specular": 0.3},
      {"position": [-1, 0.5, 0.5, 0], "diffuse": [0.1, 0.3, 0.1], "specular": 0.2},
      {"position": [2, 2, 2, 1], "diffuse": [0.2, 0.2, 0.5], "specular": 0.5},
      {"position": [-2, -1, 3, 1], "diffuse": [0.3, 0.3, 0.1], "specular": 0.2},
      {"position": [0, 2, 1, 1], "diffuse": 0.6, "specular": 0.6,
       "constantAttenuation": 1, "linearAttenuation": 0.2, "quadraticAttenuation": 0.05},
      {"position": [1, -2, 1, 1], "diffuse": [0.5, 0.2, 0.4], "specular": 0.4,
       "constantAttenuation": 0.5, "linearAttenuation": 0.1, "quadraticAttenuation": 0.1},
      {"position": [0, 0, 4, 1], "spotDirection": [0, 0, -1], "spotCutoff": 20, "spotExponent": 8,
       "diffuse": [0.5, 0.5, 0.3], "specular": [0.5, 0.5, 0.3]},
      {"position": [3, 0, 2, 1], "spotDirection": [-3, 0, -2], "spotCutoff": 30, "spotExponent": 2,
       "diffuse": [0.2, 0.5, 0.5], "specular": [0.2, 0.5, 0.5],
       "constantAttenuation": 1, "linearAttenuation": 0.05}
    ],
    "objects": [{"shape": "torus", "innerRadius": 0.3, "outerRadius": 1,
                 "material": {"color": 0.7, "specular": 0.8, "shininess": 30},
                 "transform": [{"rotate": [30, 1, 0, 0]}]}]
  })");
}

std::vector<CanonicalScene> canonical_scenes() {
  const std::vector<int> curved = {8, 16, 32, 64, 128};
  return {{"sphere", sphere_highlight(), Tessellate::sphere, curved},
          {"spotlight", spotlight_square(), Tessellate::square, {1, 4, 16, 64, 128}},
          {"teddy", teddy_bear(), Tessellate::sphere, curved},
          {"torus8", torus_eight_lights(), Tessellate::torus, curved}};
}

// ---- one setting ----------------------------------------------------------

struct Setting {
  std::string shade;  // flat, smooth, phong
  int level = 0;      // fixed: n; auto: 0
  double max_pixel_error = 0;  // auto only
  int samples = 1;
  int size = 128;

  bool automatic() const { return level == 0; }
};

std::string tess_label(const CanonicalScene& scene, const Setting& s) {
  if (s.automatic()) {
    std::ostringstream out;
    out << "auto-" << s.max_pixel_error;
    return out.str();
  }
  const int n = s.level;
  switch (scene.tessellate) {
    case Tessellate::sphere:
      return std::to_string(n) + "x" + std::to_string(n / 2);
    case Tessellate::torus:
      return std::to_string(n / 2) + "x" + std::to_string(n);  // sides x rings
    case Tessellate::square:
      return std::to_string(n) + "x" + std::to_string(n);
  }
  return "?";
}

json with_size(json document, int size) {
  document["width"] = size;
  document["height"] = size;
  return document;
}

json setting_document(const CanonicalScene& scene, const Setting& s) {
  json document = with_size(scene.document, s.size);
  document["samples"] = s.samples;
  document["shadeModel"] = s.shade;
  if (s.automatic()) {
    document["detail"] = "auto";
    document["maxPixelError"] = s.max_pixel_error;
    document["maxShadingError"] = 2 * s.max_pixel_error;  // the default 1 at 0.5
  }
  for (json& object : document["objects"]) {
    object.erase("shadeModel");  // the sweep's shade model for every object
    if (s.automatic()) continue;
    switch (scene.tessellate) {
      case Tessellate::sphere:
        object["slices"] = s.level;
        object["stacks"] = s.level / 2;
        break;
      case Tessellate::torus:
        object["rings"] = s.level;
        object["sides"] = s.level / 2;
        break;
      case Tessellate::square:
        object["subdivisions"] = {s.level, s.level};
        break;
    }
  }
  return document;
}

glint::Scene parse(const json& document, const glint::Limits& limits) {
  glint::ParseResult result = glint::parse_scene(document, limits);
  if (!result.ok()) {
    std::string message = "invalid sweep scene:";
    for (const auto& problem : result.problems) message += "\n  " + glint::to_string(problem);
    throw std::runtime_error(message);
  }
  return *result.scene;
}

// ---- error against the reference -----------------------------------------

struct Error {
  double max = 0, mean = 0, frac_over_2 = 0;  // 8-bit levels over RGB
};

// The compare endpoint's metrics (renderer/compare.h: image error's one
// definition, over RGB), on the 8-bit images as rendered.
Error image_error(const glint::Image& image, const glint::Image& reference) {
  const glint::ImageComparison c = glint::compare_images(image, reference);
  return {c.max_error, c.mean_error, c.fraction_over_2};
}

// ---- end to end over HTTP -------------------------------------------------

// `glint serve` on a free loopback port with one worker (the in-process
// renderer is one context too) and the image cache off, so every request
// renders. Each request is also made unique by a background red far below
// one 8-bit level (the same pixels), so neither a cache nor single-flight
// could answer for the renderer.
class HttpTimer {
 public:
  HttpTimer() : server_({"--workers", "1", "--cache-bytes", "0"}), client_(server_.client()) {
    if (!server_.wait_ready()) throw std::runtime_error("glint serve did not become ready");
    client_.set_keep_alive(true);
    // httplib writes the headers and the body separately: without this, Nagle
    // holds the body for the server's delayed ACK (~40 ms a request here).
    // curl and browsers set it too.
    client_.set_tcp_nodelay(true);
  }

  // The times of `runs` POST /v1/render of the scene (request sent to the
  // whole PNG received), after one untimed request whose PNG must be byte for
  // byte `expected_png` (what this process rendered and encoded).
  std::vector<double> times(const json& document, const glint::Scene& parsed,
                            const std::vector<std::uint8_t>& expected_png, int runs) {
    const std::string warm = post(unique(document, parsed));
    if (warm.size() != expected_png.size() ||
        std::memcmp(warm.data(), expected_png.data(), warm.size()) != 0)
      throw std::runtime_error("the server's PNG differs from the in-process one");
    std::vector<double> times;
    for (int run = 0; run < runs; ++run) {
      const std::string body = unique(document, parsed);
      const auto t0 = Clock::now();
      post(body);
      times.push_back(ms_since(t0));
    }
    return times;
  }

 private:
  std::string unique(json document, const glint::Scene& parsed) {
    const glint::Color& b = parsed.background;
    const double nudge = static_cast<double>(++serial_) * 1e-12;
    document["background"] = {b.r < 0.5 ? b.r + nudge : b.r - nudge, b.g, b.b, b.a};
    return document.dump();
  }

  std::string post(const std::string& body) {
    auto response = client_.Post("/v1/render", body, "application/json");
    if (!response) throw std::runtime_error("POST /v1/render failed: " + httplib::to_string(response.error()));
    if (response->status != 200)
      throw std::runtime_error("POST /v1/render: HTTP " + std::to_string(response->status) + ": " +
                               response->body.substr(0, 300));
    return std::move(response->body);
  }

  glint::test::ServerProcess server_;
  httplib::Client client_;
  std::uint64_t serial_ = 0;
};

// ---- results and the front ------------------------------------------------

struct Row {
  std::string scene, shade, tess;
  int size = 0, samples = 0, level = 0;
  bool automatic = false;
  std::int64_t triangles = 0;
  double gl_ms = 0;           // median of stats.timings render + readback
  double call_ms = 0;         // median wall time of Renderer::render()
  double call_encode_ms = 0;  // median of render() + encode_image() (PNG)
  double http_ms = 0;         // median POST /v1/render, request to PNG received; 0: not measured
  Error error;
  bool pareto = false;       // on the front by in-process time (call_ms)
  bool pareto_http = false;  // on the front by end-to-end time (http_ms)
  double time_gap = 1, err_gap = 1;
};

// Whether a is at least as fast (by `time`) and as accurate as b, and better in one.
bool dominates(const Row& a, const Row& b, double Row::*time) {
  return a.*time <= b.*time && a.error.mean <= b.error.mean &&
         (a.*time < b.*time || a.error.mean < b.error.mean);
}

bool on_front(const std::vector<Row*>& group, const Row& row, double Row::*time) {
  return std::none_of(group.begin(), group.end(),
                      [&](const Row* other) { return dominates(*other, row, time); });
}

void mark_front(std::vector<Row*>& group) {
  for (Row* row : group) {
    row->pareto = on_front(group, *row, &Row::call_ms);
    row->pareto_http = row->http_ms > 0 && on_front(group, *row, &Row::http_ms);
  }
  for (Row* row : group) {
    double fastest_as_good = std::numeric_limits<double>::infinity();
    double best_as_fast = std::numeric_limits<double>::infinity();
    for (const Row* front : group) {
      if (!front->pareto) continue;
      if (front->error.mean <= row->error.mean) fastest_as_good = std::min(fastest_as_good, front->call_ms);
      if (front->call_ms <= row->call_ms) best_as_fast = std::min(best_as_fast, front->error.mean);
    }
    row->time_gap = row->call_ms / fastest_as_good;
    row->err_gap = best_as_fast > 0 ? row->error.mean / best_as_fast : 1;
  }
}

void write_csv(const std::filesystem::path& path, const std::vector<const Row*>& rows) {
  std::ofstream out(path);
  out << "scene,size,samples,shade,tess,level,auto,triangles,gl_ms,call_ms,call_encode_ms,"
         "max_err,mean_err,frac_over_2,pareto,time_gap,err_gap,http_ms,pareto_http\n";
  char line[512];
  for (const Row* r : rows) {
    std::snprintf(line, sizeof line,
                  "%s,%d,%d,%s,%s,%d,%d,%lld,%.3f,%.3f,%.3f,%.0f,%.4f,%.5f,%d,%.3f,%.3f,%.3f,%d\n",
                  r->scene.c_str(), r->size, r->samples, r->shade.c_str(), r->tess.c_str(), r->level,
                  r->automatic ? 1 : 0, static_cast<long long>(r->triangles), r->gl_ms, r->call_ms,
                  r->call_encode_ms, r->error.max, r->error.mean, r->error.frac_over_2,
                  r->pareto ? 1 : 0, r->time_gap, r->err_gap, r->http_ms,
                  r->pareto_http ? 1 : 0);
    out << line;
  }
}

void write_summary(const std::filesystem::path& path,
                   const std::map<std::pair<std::string, int>, std::vector<Row*>>& groups,
                   const std::vector<std::string>& order) {
  std::ofstream out(path);
  char line[512];
  // End to end against in process, per size: what a request adds (parse,
  // canonical form and its hash, the worker's pipe, HTTP) to render + encode.
  std::map<int, std::vector<double>> ratios, added;
  for (const auto& [key, group] : groups)
    for (const Row* r : group)
      if (r->http_ms > 0) {
        ratios[key.second].push_back(r->http_ms / r->call_encode_ms);
        added[key.second].push_back(r->http_ms - r->call_encode_ms);
      }
  for (const auto& [size, values] : ratios) {
    std::snprintf(line, sizeof line,
                  "HTTP at %dx%d: median over %zu settings of HTTP / (render + encode in process) "
                  "%.2f, of the difference %.2f ms\n",
                  size, size, values.size(), median(values), median(added.at(size)));
    out << line;
    std::cerr << "glint_sweep: " << line;
  }
  if (!ratios.empty()) out << "\n";
  for (const std::string& scene : order) {
    for (const auto& [key, group] : groups) {
      if (key.first != scene) continue;
      std::vector<const Row*> front;
      for (const Row* r : group)
        if (r->pareto) front.push_back(r);
      std::sort(front.begin(), front.end(),
                [](const Row* a, const Row* b) { return a->call_ms < b->call_ms; });
      const double fastest = front.empty() ? 1 : front.front()->call_ms;
      out << "#### " << scene << ", " << key.second << "x" << key.second << "\n\n"
          << "| setting | triangles | time (ms) | × fastest | + encode (ms) | HTTP (ms) | mean / max error | > 2 levels |\n"
          << "|---|---|---|---|---|---|---|---|\n";
      for (const Row* r : front) {
        std::snprintf(line, sizeof line,
                      "| %s %s, %d× | %lld | %.2f | %.2f | %.2f | %.2f | %.3f / %.0f | %.2f %% |\n",
                      r->shade.c_str(), r->tess.c_str(), r->samples,
                      static_cast<long long>(r->triangles), r->call_ms, r->call_ms / fastest,
                      r->call_encode_ms, r->http_ms, r->error.mean, r->error.max,
                      100 * r->error.frac_over_2);
        out << line;
      }
      out << "\nauto:\n\n";
      for (const Row* r : group) {
        if (!r->automatic) continue;
        std::snprintf(line, sizeof line,
                      "- %s %s, %d×: %.2f ms, mean %.3f, %lld triangles: %s (time gap %.2f, "
                      "error gap %.2f)\n",
                      r->shade.c_str(), r->tess.c_str(), r->samples, r->call_ms, r->error.mean,
                      static_cast<long long>(r->triangles), r->pareto ? "on the front" : "off",
                      r->time_gap, r->err_gap);
        out << line;
      }
      out << "\n";
    }
  }
}

struct Options {
  std::filesystem::path out = "docs/sweep";
  int runs = 15;   // timed runs per setting, in total
  int passes = 3;  // over all of a scene and size's settings, runs / passes each
  int ref_supersample = 8;
  bool large = false;  // adds 512x512
  bool http = true;    // also time POST /v1/render end to end
  std::vector<std::string> only;  // scene names; empty: all
};

Options parse_options(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--out") {
      options.out = value();
    } else if (arg == "--runs") {
      options.runs = std::max(1, std::stoi(value()));
    } else if (arg == "--ref-supersample") {
      options.ref_supersample = std::max(1, std::stoi(value()));
    } else if (arg == "--large") {
      options.large = true;
    } else if (arg == "--passes") {
      options.passes = std::max(1, std::stoi(value()));
    } else if (arg == "--no-http") {
      options.http = false;
    } else if (arg == "--scene") {
      options.only.push_back(value());
    } else {
      std::cerr << "usage: glint_sweep [--out DIR] [--runs N] [--passes N] [--ref-supersample N] [--large] "
                   "[--no-http] [--scene sphere|spotlight|teddy|torus8]...\n";
      std::exit(arg == "--help" ? 0 : 2);
    }
  }
  return options;
}

}  // namespace

int main(int argc, char** argv) try {
  const Options options = parse_options(argc, argv);
  glint::keep_freed_memory();  // as the server's worker does: the same costs in and out of process
  std::filesystem::create_directories(options.out);
  const auto start = Clock::now();

  glint::Renderer renderer;
  const glint::Limits limits = renderer.gl_limits();
  std::cerr << "glint_sweep: " << renderer.info().gl_renderer << ", max samples "
            << renderer.info().max_samples << ", " << options.runs << " runs per setting in "
            << options.passes << " passes\n";
  std::optional<HttpTimer> http;
  if (options.http) http.emplace();

  std::vector<int> sizes = {128, 256};
  if (options.large) sizes.push_back(512);
  const std::vector<std::string> shades = {"flat", "smooth", "phong"};
  const std::vector<int> sample_counts = {1, 4};
  const std::vector<double> auto_errors = {0.5, 0.25};

  std::vector<Row> rows;
  std::vector<std::string> order;
  for (const CanonicalScene& scene : canonical_scenes()) {
    if (!options.only.empty() &&
        std::find(options.only.begin(), options.only.end(), scene.name) == options.only.end())
      continue;
    order.push_back(scene.name);
    for (const int size : sizes) {
      // The reference, once per scene and size (shade model, tessellation and
      // samples do not change it).
      const auto ref_start = Clock::now();
      const glint::Image reference = glint::render_reference(
          parse(with_size(scene.document, size), limits), {.supersample = options.ref_supersample});
      std::cerr << scene.name << " " << size << ": reference in " << ms_since(ref_start) << " ms\n";

      std::vector<Setting> settings;
      for (const std::string& shade : shades)
        for (const int samples : sample_counts) {
          for (const int level : scene.levels) settings.push_back({shade, level, 0, samples, size});
          for (const double e : auto_errors) settings.push_back({shade, 0, e, samples, size});
        }
      // Timed in passes over all of this scene and size's settings, a share
      // of the runs each, so that the shared machine's slow drifts spread
      // over every setting instead of landing on a few.
      struct Samples {
        std::vector<double> gl, call, call_encode, http;
      };
      std::vector<Samples> samples(settings.size());
      std::vector<Row> measured(settings.size());
      const int per_pass = std::max(1, options.runs / options.passes);
      for (int pass = 0; pass < options.passes; ++pass) {
        for (std::size_t k = 0; k < settings.size(); ++k) {
          const Setting& s = settings[k];
          const json document = setting_document(scene, s);
          const glint::Scene parsed = parse(document, limits);
          glint::RenderStats stats;
          glint::Image image = renderer.render(parsed, &stats);  // warm: programs, meshes
          std::vector<std::uint8_t> png;
          Samples& t = samples[k];
          for (int run = 0; run < per_pass; ++run) {
            const auto t0 = Clock::now();
            image = renderer.render(parsed, &stats);
            const double render_ms = ms_since(t0);
            const auto t1 = Clock::now();
            png = glint::encode_image(image);
            const double encode_ms = ms_since(t1);
            if (png.empty()) throw std::runtime_error("empty PNG");
            t.gl.push_back(stats.timings.render_ms + stats.timings.readback_ms);
            t.call.push_back(render_ms);
            t.call_encode.push_back(render_ms + encode_ms);
          }
          if (http) {
            const std::vector<double> times = http->times(document, parsed, png, per_pass);
            t.http.insert(t.http.end(), times.begin(), times.end());
          }
          if (pass > 0) continue;
          Row& row = measured[k];
          row.scene = scene.name;
          row.shade = s.shade;
          row.tess = tess_label(scene, s);
          row.size = size;
          row.samples = s.samples;
          row.level = s.level;
          row.automatic = s.automatic();
          row.triangles = stats.triangles;
          row.error = image_error(image, reference);
        }
      }
      for (std::size_t k = 0; k < settings.size(); ++k) {
        Row& row = measured[k];
        row.gl_ms = median(samples[k].gl);
        row.call_ms = median(samples[k].call);
        row.call_encode_ms = median(samples[k].call_encode);
        if (http) row.http_ms = median(samples[k].http);
        rows.push_back(row);
      }
    }
  }

  std::map<std::pair<std::string, int>, std::vector<Row*>> groups;
  for (Row& row : rows) groups[{row.scene, row.size}].push_back(&row);
  for (auto& [key, group] : groups) mark_front(group);

  std::vector<const Row*> all;
  for (const Row& row : rows) all.push_back(&row);
  // The rows on a front, by scene, size and time (the plot draws them as steps).
  auto front = [&](bool Row::*on, double Row::*time) {
    std::vector<const Row*> result;
    for (const auto& [key, group] : groups)
      for (const Row* row : group)
        if (row->*on) result.push_back(row);
    std::stable_sort(result.begin(), result.end(), [&](const Row* a, const Row* b) {
      return std::tie(a->scene, a->size, a->*time) < std::tie(b->scene, b->size, b->*time);
    });
    return result;
  };
  write_csv(options.out / "sweep.csv", all);
  write_csv(options.out / "front.csv", front(&Row::pareto, &Row::call_ms));
  if (http) write_csv(options.out / "front-http.csv", front(&Row::pareto_http, &Row::http_ms));
  write_summary(options.out / "summary.md", groups, order);
  std::cerr << "glint_sweep: " << rows.size() << " settings in " << ms_since(start) / 1000
            << " s; wrote " << (options.out / "sweep.csv").string() << ", front.csv"
            << (http ? ", front-http.csv" : "") << ", summary.md\n";
  return 0;
} catch (const std::exception& e) {
  std::cerr << "glint_sweep: " << e.what() << "\n";
  return 1;
}
