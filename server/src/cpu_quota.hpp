#pragma once
// How many CPUs this process may use: the container's CPU quota (cgroup v2 cpu.max, or v1
// cpu.cfs_quota_us / cpu.cfs_period_us) and the affinity mask (sched_getaffinity), not the host's core
// count. The worker pool's default size (lemmm-server --threads). The roots are parameters so that tests
// can give fake cgroup trees.
#include <cstddef>
#include <optional>
#include <string>

namespace lemmm::server {

// The CPUs the cgroup quota allows (1.5 for "150000 100000"): the smallest over the process's cgroup (as
// /proc/self/cgroup names it) and its ancestors, v2 and v1 alike; nullopt when there is no quota.
[[nodiscard]] std::optional<double> cgroupCpuQuota(const std::string& cgroup_root = "/sys/fs/cgroup",
                                                   const std::string& proc_self_cgroup = "/proc/self/cgroup");
// CPUs in this thread's affinity mask (0 if it cannot be read).
[[nodiscard]] std::size_t affinityCpus();
// The default worker count: min(ceil(quota), affinity CPUs, hardware threads), at least 1.
[[nodiscard]] std::size_t defaultWorkerThreads(const std::string& cgroup_root = "/sys/fs/cgroup",
                                               const std::string& proc_self_cgroup = "/proc/self/cgroup");

}  // namespace lemmm::server
