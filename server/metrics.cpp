#include "server/metrics.h"

#include <cstdio>

namespace glint {
namespace {

std::string number(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

void header(std::string& out, const std::string& name, const char* type, const char* help) {
  out += "# HELP " + name + " " + help + "\n# TYPE " + name + " " + type + "\n";
}

void sample(std::string& out, const std::string& name, double value) {
  out += name + " " + number(value) + "\n";
}

}  // namespace

void Histogram::observe(double seconds) {
  std::size_t bucket = 0;
  while (bucket < kBounds.size() && seconds > kBounds[bucket]) ++bucket;
  std::lock_guard lock(mutex_);
  ++counts_[bucket];
  sum_ += seconds;
  ++count_;
}

void Histogram::write(std::string& out, const std::string& name) const {
  std::lock_guard lock(mutex_);
  std::uint64_t cumulative = 0;
  for (std::size_t i = 0; i < kBounds.size(); ++i) {
    cumulative += counts_[i];
    out += name + "_bucket{le=\"" + number(kBounds[i]) + "\"} " + std::to_string(cumulative) + "\n";
  }
  out += name + "_bucket{le=\"+Inf\"} " + std::to_string(count_) + "\n";
  out += name + "_sum " + number(sum_) + "\n";
  out += name + "_count " + std::to_string(count_) + "\n";
}

void Metrics::count_request(const std::string& route, const std::string& method, int status) {
  std::lock_guard lock(mutex_);
  ++requests_[{route, method, status}];
}

void Metrics::count_refusal(const std::string& reason) {
  std::lock_guard lock(mutex_);
  ++refusals_[reason];
}

std::string Metrics::prometheus_text(const GaugeSnapshot& gauges) const {
  std::string out;
  header(out, "glint_http_requests_total", "counter", "HTTP requests answered, by route, method and status.");
  {
    std::lock_guard lock(mutex_);
    for (const auto& [key, count] : requests_) {
      const auto& [route, method, status] = key;
      out += "glint_http_requests_total{route=\"" + route + "\",method=\"" + method + "\",status=\"" +
             std::to_string(status) + "\"} " + std::to_string(count) + "\n";
    }
  }
  header(out, "glint_http_requests_in_flight", "gauge", "HTTP requests being handled now.");
  sample(out, "glint_http_requests_in_flight", http_in_flight_);
  header(out, "glint_http_refused_total", "counter",
         "Requests the connection guard answered before routing, by reason (the problem code).");
  {
    std::lock_guard lock(mutex_);
    for (const auto& [reason, count] : refusals_)
      out += "glint_http_refused_total{reason=\"" + reason + "\"} " + std::to_string(count) + "\n";
  }
  header(out, "glint_http_connections_open", "gauge", "Client connections open now.");
  sample(out, "glint_http_connections_open", connections_open_);

  const std::pair<const Histogram*, const char*> histograms[] = {
      {&parse, "parse"}, {&queue, "queue"}, {&render, "render"},
      {&readback, "readback"}, {&encode, "encode"}, {&request, "request"}};
  for (const auto& [histogram, step] : histograms) {
    std::string name = std::string("glint_") + step + "_duration_seconds";
    std::string help = std::string("Time spent in the ") + step + " step.";
    if (std::string(step) == "request") help = "Time from a request's routing to its response.";
    header(out, name, "histogram", help.c_str());
    histogram->write(out, name);
  }

  const struct {
    const char* name;
    const char* type;
    const char* help;
    double value;
  } kScalars[] = {
      {"glint_render_queue_depth", "gauge", "Render requests waiting for a worker.",
       static_cast<double>(gauges.queue_depth)},
      {"glint_render_queue_capacity", "gauge", "Places in the render queue (--queue).",
       static_cast<double>(gauges.queue_capacity)},
      {"glint_renders_in_flight", "gauge", "Renders a worker is working on now.",
       static_cast<double>(gauges.renders_in_flight)},
      {"glint_workers", "gauge", "Render worker processes configured (--workers).",
       static_cast<double>(gauges.workers)},
      {"glint_workers_ready", "gauge", "Render workers up and ready.", static_cast<double>(gauges.workers_ready)},
      {"glint_worker_restarts_total", "counter", "Workers replaced after a crash or a deadline overrun.",
       static_cast<double>(gauges.worker_restarts)},
      {"glint_cache_hits_total", "counter", "Images answered from the cache.", static_cast<double>(gauges.cache_hits)},
      {"glint_cache_misses_total", "counter", "Image requests the cache could not answer.",
       static_cast<double>(gauges.cache_misses)},
      {"glint_cache_bytes", "gauge", "Bytes of encoded images in the cache.", static_cast<double>(gauges.cache_bytes)},
      {"glint_cache_entries", "gauge", "Images in the cache.", static_cast<double>(gauges.cache_entries)},
      {"glint_cache_max_bytes", "gauge", "The cache's budget (--cache-bytes).",
       static_cast<double>(gauges.cache_max_bytes)},
  };
  for (const auto& scalar : kScalars) {
    header(out, scalar.name, scalar.type, scalar.help);
    sample(out, scalar.name, scalar.value);
  }
  return out;
}

}  // namespace glint
