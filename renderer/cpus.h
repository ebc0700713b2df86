// How many CPUs this process may keep busy: the CPUs its affinity mask allows
// (sched_getaffinity, which taskset and cpuset cgroups narrow), capped by its
// cgroup's CPU quota (a container's `cpus` or a pod's `limits.cpu`), rounded
// up. std::thread::hardware_concurrency() counts the host's cores, so a 2-CPU
// pod on a 64-core node would start 64 threads that the quota then throttles.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace glint {

// At least 1.
int usable_cpus();

// The quota in CPUs from cgroup v2's cpu.max ("max 100000": none;
// "200000 100000": 2), or from cgroup v1's cfs_quota_us and cfs_period_us
// ("-1": none). nullopt when unlimited or unreadable.
std::optional<double> cpu_max_quota(std::string_view cpu_max);
std::optional<double> cfs_quota(std::string_view quota_us, std::string_view period_us);

// The smallest quota on the way from this process's cgroup up to the root,
// read under `root` (/sys/fs/cgroup; a parameter for tests), with the
// process's cgroup path from /proc/self/cgroup's text.
std::optional<double> cgroup_cpu_quota(const std::string& root, std::string_view proc_self_cgroup);

}  // namespace glint
