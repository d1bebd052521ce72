// The default worker count follows the container's CPU quota and the affinity mask (cpu_quota.cpp), read
// from fake cgroup trees (v2 cpu.max, v1 cfs_quota_us / cfs_period_us) in a temporary directory.
#include "cpu_quota.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

namespace lemmm::server {
namespace {

namespace fs = std::filesystem;

class FakeCgroup : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("lemmm-cgroup-" + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  void write(const std::string& rel, const std::string& text) {
    const fs::path p = root_ / rel;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
  }
  [[nodiscard]] std::string sys() const { return (root_ / "sys").string(); }
  [[nodiscard]] std::string proc() const { return (root_ / "proc-self-cgroup").string(); }
  fs::path root_;
};

TEST_F(FakeCgroup, CgroupV2CpuMax) {
  write("proc-self-cgroup", "0::/\n");
  write("sys/cpu.max", "150000 100000\n");
  ASSERT_TRUE(cgroupCpuQuota(sys(), proc()));
  EXPECT_DOUBLE_EQ(*cgroupCpuQuota(sys(), proc()), 1.5);
  EXPECT_EQ(defaultWorkerThreads(sys(), proc()), std::min<std::size_t>(2, affinityCpus()));  // 1.5 CPUs: 2 workers
  write("sys/cpu.max", "max 100000\n");
  EXPECT_FALSE(cgroupCpuQuota(sys(), proc()));
  EXPECT_EQ(defaultWorkerThreads(sys(), proc()), std::min<std::size_t>(std::thread::hardware_concurrency(), affinityCpus()));
}

TEST_F(FakeCgroup, CgroupV2TheSmallestQuotaOfTheChainApplies) {
  // A pod's limit above its container's unlimited cpu.max (the host's view, without a cgroup namespace).
  write("proc-self-cgroup", "0::/kubepods/pod1/ctr\n");
  write("sys/kubepods/pod1/ctr/cpu.max", "max 100000\n");
  write("sys/kubepods/pod1/cpu.max", "100000 100000\n");
  write("sys/kubepods/cpu.max", "800000 100000\n");
  EXPECT_DOUBLE_EQ(*cgroupCpuQuota(sys(), proc()), 1.0);
  EXPECT_EQ(defaultWorkerThreads(sys(), proc()), 1u);
}

TEST_F(FakeCgroup, CgroupV1CfsQuotaAndPeriod) {
  write("proc-self-cgroup", "12:memory:/docker/abc\n4:cpu,cpuacct:/docker/abc\n1:name=systemd:/docker/abc\n");
  // Inside the container the cpu controller is mounted at the container's own cgroup.
  write("sys/cpu,cpuacct/cpu.cfs_quota_us", "50000\n");
  write("sys/cpu,cpuacct/cpu.cfs_period_us", "100000\n");
  EXPECT_DOUBLE_EQ(*cgroupCpuQuota(sys(), proc()), 0.5);
  EXPECT_EQ(defaultWorkerThreads(sys(), proc()), 1u);  // at least one
  write("sys/cpu,cpuacct/cpu.cfs_quota_us", "-1\n");
  EXPECT_FALSE(cgroupCpuQuota(sys(), proc()));
}

TEST_F(FakeCgroup, CgroupV1UnderItsPath) {
  write("proc-self-cgroup", "3:cpu:/batch/job7\n");
  write("sys/cpu/batch/job7/cpu.cfs_quota_us", "300000\n");
  write("sys/cpu/batch/job7/cpu.cfs_period_us", "100000\n");
  EXPECT_DOUBLE_EQ(*cgroupCpuQuota(sys(), proc()), 3.0);
}

TEST_F(FakeCgroup, NoCgroupFilesMeansNoQuota) {
  write("proc-self-cgroup", "0::/\n");
  EXPECT_FALSE(cgroupCpuQuota(sys(), proc()));
  EXPECT_FALSE(cgroupCpuQuota(sys(), (root_ / "missing").string()));
  write("sys/cpu.max", "garbage\n");
  EXPECT_FALSE(cgroupCpuQuota(sys(), proc()));
}

TEST(Affinity, CountsTheMask) {
  const std::size_t n = affinityCpus();
  EXPECT_GE(n, 1u);
  EXPECT_LE(n, std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace
}  // namespace lemmm::server
