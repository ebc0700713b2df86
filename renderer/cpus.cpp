#include "renderer/cpus.h"

#include <sched.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

namespace glint {
namespace {

std::optional<double> to_number(std::string_view text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.remove_suffix(1);
  long long value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return static_cast<double>(value);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::optional<double> smaller(std::optional<double> a, std::optional<double> b) {
  if (!a) return b;
  if (!b) return a;
  return std::min(*a, *b);
}

// The cgroup path of one hierarchy in /proc/self/cgroup: v2's "0::/path",
// or v1's line whose controller list names `controller`.
std::optional<std::string> cgroup_path(std::string_view proc_self_cgroup, std::string_view controller) {
  std::istringstream lines{std::string(proc_self_cgroup)};
  for (std::string line; std::getline(lines, line);) {
    const std::size_t first = line.find(':'), second = line.find(':', first + 1);
    if (first == std::string::npos || second == std::string::npos) continue;
    const std::string controllers = line.substr(first + 1, second - first - 1);
    // Appended, not "," + controllers + ",": GCC 12 at -O3 (the release
    // preset) reports a false -Wrestrict on operator+(const char*, std::string&&).
    std::string listed = ",", wanted = ",";
    listed.append(controllers).append(",");
    wanted.append(controller).append(",");
    const bool match = controller.empty() ? line.substr(0, first) == "0" && controllers.empty()
                                          : listed.find(wanted) != std::string::npos;
    if (match) return line.substr(second + 1);
  }
  return std::nullopt;
}

// Calls `quota_at(directory)` for the cgroup's directory and each parent up
// to `base`, and keeps the smallest.
template <class QuotaAt>
std::optional<double> smallest_up_to(const std::string& base, std::string path, QuotaAt quota_at) {
  std::optional<double> result;
  for (;;) {
    result = smaller(result, quota_at(base + (path == "/" ? "" : path)));
    if (path.empty() || path == "/") return result;
    const std::size_t slash = path.rfind('/');
    path = slash == 0 || slash == std::string::npos ? "/" : path.substr(0, slash);
  }
}

}  // namespace

std::optional<double> cpu_max_quota(std::string_view cpu_max) {
  const std::size_t space = cpu_max.find(' ');
  if (space == std::string_view::npos) return std::nullopt;
  const std::optional<double> quota = to_number(cpu_max.substr(0, space));  // "max": none
  const std::optional<double> period = to_number(cpu_max.substr(space + 1));
  if (!quota || !period || *quota <= 0 || *period <= 0) return std::nullopt;
  return *quota / *period;
}

std::optional<double> cfs_quota(std::string_view quota_us, std::string_view period_us) {
  const std::optional<double> quota = to_number(quota_us), period = to_number(period_us);
  if (!quota || !period || *quota <= 0 || *period <= 0) return std::nullopt;  // -1: none
  return *quota / *period;
}

std::optional<double> cgroup_cpu_quota(const std::string& root, std::string_view proc_self_cgroup) {
  if (std::optional<std::string> v2 = cgroup_path(proc_self_cgroup, "")) {
    std::optional<double> quota = smallest_up_to(root, *v2, [](const std::string& directory) {
      return cpu_max_quota(read_text(directory + "/cpu.max"));
    });
    if (quota) return quota;
  }
  if (std::optional<std::string> v1 = cgroup_path(proc_self_cgroup, "cpu")) {
    return smallest_up_to(root + "/cpu", *v1, [](const std::string& directory) {
      return cfs_quota(read_text(directory + "/cpu.cfs_quota_us"), read_text(directory + "/cpu.cfs_period_us"));
    });
  }
  return std::nullopt;
}

int usable_cpus() {
  int cpus = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) cpus = std::max(1, CPU_COUNT(&set));
  if (std::optional<double> quota = cgroup_cpu_quota("/sys/fs/cgroup", read_text("/proc/self/cgroup")))
    cpus = std::clamp(static_cast<int>(std::ceil(*quota)), 1, cpus);
  return cpus;
}

}  // namespace glint
