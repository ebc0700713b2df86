// renderer/cpus.h: the CPUs a process may use, from its affinity and its
// cgroup's quota, not the host's core count.
#include "renderer/cpus.h"

#include <sched.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

namespace glint {
namespace {

namespace fs = std::filesystem;

TEST(Cpus, CgroupV2CpuMax) {
  EXPECT_EQ(cpu_max_quota("max 100000\n"), std::nullopt);
  EXPECT_EQ(cpu_max_quota("200000 100000\n"), 2.0);
  EXPECT_EQ(cpu_max_quota("150000 100000"), 1.5);
  EXPECT_EQ(cpu_max_quota(""), std::nullopt);
  EXPECT_EQ(cpu_max_quota("garbage"), std::nullopt);
}

TEST(Cpus, CgroupV1CfsQuota) {
  EXPECT_EQ(cfs_quota("-1\n", "100000\n"), std::nullopt);
  EXPECT_EQ(cfs_quota("50000\n", "100000\n"), 0.5);
  EXPECT_EQ(cfs_quota("", ""), std::nullopt);
}

// A cgroup v2 tree under a temporary root: the smallest quota on the path
// from the process's cgroup to the root wins.
TEST(Cpus, SmallestQuotaOnThePathToTheRoot) {
  const fs::path root = fs::temp_directory_path() / ("glint-cpus-" + std::to_string(::getpid()));
  fs::create_directories(root / "pod" / "container");
  std::ofstream(root / "cpu.max") << "max 100000\n";
  std::ofstream(root / "pod" / "cpu.max") << "300000 100000\n";
  std::ofstream(root / "pod" / "container" / "cpu.max") << "max 100000\n";
  EXPECT_EQ(cgroup_cpu_quota(root.string(), "0::/pod/container\n"), 3.0);
  std::ofstream(root / "pod" / "container" / "cpu.max") << "150000 100000\n";
  EXPECT_EQ(cgroup_cpu_quota(root.string(), "0::/pod/container\n"), 1.5);
  EXPECT_EQ(cgroup_cpu_quota(root.string(), "0::/\n"), std::nullopt);  // the root's "max"
  fs::create_directories(root / "cpu");
  std::ofstream(root / "cpu" / "cpu.cfs_quota_us") << "200000\n";
  std::ofstream(root / "cpu" / "cpu.cfs_period_us") << "100000\n";
  EXPECT_EQ(cgroup_cpu_quota(root.string(), "4:cpu,cpuacct:/\n0::/\n"), 2.0);  // v1's cpu controller
  fs::remove_all(root);
}

TEST(Cpus, UsableCpusWithinTheAffinityMask) {
  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(sched_getaffinity(0, sizeof set, &set), 0);
  const int usable = usable_cpus();
  EXPECT_GE(usable, 1);
  EXPECT_LE(usable, CPU_COUNT(&set));
}

// taskset -c 0: one CPU allowed, whatever the host has.
TEST(Cpus, ANarrowedAffinityMaskIsOneCpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(sched_getaffinity(0, sizeof set, &set), 0);
  int first = 0;
  while (!CPU_ISSET(first, &set)) ++first;
  int seen = 0;
  std::thread narrowed([&] {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(first, &one);
    if (sched_setaffinity(0, sizeof one, &one) == 0) seen = usable_cpus();
  });
  narrowed.join();
  EXPECT_EQ(seen, 1);
}

}  // namespace
}  // namespace glint
