// The service's counters and latency histograms, written out in the
// Prometheus text exposition format (version 0.0.4) at /metrics.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <tuple>

namespace glint {

class Histogram {
 public:
  // Upper bounds in seconds: 0.5 ms .. 30 s, roughly x2.5 apart.
  static constexpr std::array<double, 14> kBounds = {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05,
                                                     0.1,    0.25,  0.5,    1,     2.5,  10,    30};
  void observe(double seconds);
  // Appends the _bucket, _sum and _count lines of `name`.
  void write(std::string& out, const std::string& name) const;

 private:
  mutable std::mutex mutex_;
  std::array<std::uint64_t, kBounds.size() + 1> counts_{};  // last: +Inf only
  double sum_ = 0;
  std::uint64_t count_ = 0;
};

// What /metrics reads from elsewhere at scrape time.
struct GaugeSnapshot {
  std::size_t queue_depth = 0, queue_capacity = 0;
  int renders_in_flight = 0;
  int workers = 0, workers_ready = 0;
  std::uint64_t worker_restarts = 0;
  std::uint64_t cache_hits = 0, cache_misses = 0;
  std::size_t cache_bytes = 0, cache_entries = 0, cache_max_bytes = 0;
};

class Metrics {
 public:
  void count_request(const std::string& route, const std::string& method, int status);
  void http_started() { ++http_in_flight_; }
  void http_finished() { --http_in_flight_; }
  // A request the connection guard answered itself (header_too_large, ...).
  void count_refusal(const std::string& reason);
  void connection_opened() { ++connections_open_; }
  void connection_closed() { --connections_open_; }

  Histogram parse, queue, render, readback, encode, request;

  std::string prometheus_text(const GaugeSnapshot& gauges) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::tuple<std::string, std::string, int>, std::uint64_t> requests_;
  std::atomic<int> http_in_flight_{0};
  std::map<std::string, std::uint64_t> refusals_;
  std::atomic<int> connections_open_{0};
};

}  // namespace glint
