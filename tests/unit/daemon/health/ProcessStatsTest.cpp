// ProcessStats: the resource figures of Health, checked against what the process demonstrably did (touched
// memory, burnt CPU) and against the kernel's figures read independently.
#include <gtest/gtest.h>
#include <sys/statvfs.h>
#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "daemon/health/ProcessStats.hpp"

namespace thermolio::daemon {
namespace {

constexpr uint64_t kMiB = 1024 * 1024;

// VmRSS from /proc/self/status (kB), a second source for the resident set.
uint64_t vm_rss_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
  }
  return 0;
}

uint64_t statvfs_free(const std::string& path) {
  struct statvfs vfs {};
  if (statvfs(path.c_str(), &vfs) != 0) return 0;
  return static_cast<uint64_t>(vfs.f_bavail) * vfs.f_frsize;
}

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Keeps the optimiser from dropping the memory and loops below.
char* volatile g_escape = nullptr;
volatile uint64_t g_spin = 0;

TEST(ProcessStats, RssAgreesWithTheKernelsVmRss) {
  const uint64_t rss = ProcessStats::rss_bytes();
  const uint64_t vm_rss = vm_rss_bytes();
  EXPECT_GT(rss, 0u);
  ASSERT_GT(vm_rss, 0u);
  EXPECT_NEAR(double(rss), double(vm_rss), double(4 * kMiB));
}

TEST(ProcessStats, RssGrowsByTheMemoryTouched) {
  constexpr size_t kTouched = 50 * kMiB;
  const uint64_t before = ProcessStats::rss_bytes();
  std::unique_ptr<char[]> block(new char[kTouched]);
  g_escape = block.get();
  const long page = sysconf(_SC_PAGESIZE);
  for (size_t i = 0; i < kTouched; i += static_cast<size_t>(page)) g_escape[i] = static_cast<char>(i);
  const uint64_t after = ProcessStats::rss_bytes();
  EXPECT_GE(after, before + 45 * kMiB) << "before " << before << " after " << after;
  EXPECT_LE(after, before + 70 * kMiB) << "before " << before << " after " << after;
  g_escape = nullptr;
}

TEST(ProcessStats, CpuPercentOfABusyLoopIsAboutOneCore) {
  ProcessStats stats;
  const double cpu_start = thread_cpu_s();
  const auto wall_start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - wall_start < std::chrono::milliseconds(300)) g_spin = g_spin + 1;
  const double percent = stats.cpu_percent();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double own_percent = 100.0 * (thread_cpu_s() - cpu_start) / wall_s;
  // The reference is what this (the only) thread got from the scheduler, so the check holds on a busy
  // machine too; the absolute window applies when the thread did get most of a core.
  EXPECT_NEAR(percent, own_percent, 10.0);
  EXPECT_LE(percent, 110.0);
  if (own_percent >= 60.0) {
    EXPECT_GE(percent, 50.0);
  } else {
    std::printf("note: machine loaded, the spinning thread got only %.0f %% of a core\n", own_percent);
  }
}

TEST(ProcessStats, CpuPercentCountsEveryThread) {
  // 100 = one core: two spinning threads count twice.
  ProcessStats stats;
  const auto wall_start = std::chrono::steady_clock::now();
  double spent_s[2] = {0, 0};
  const auto spin = [&](double* spent) {
    const double start = thread_cpu_s();
    uint64_t local = 0;
    while (std::chrono::steady_clock::now() - wall_start < std::chrono::milliseconds(300)) local = local + 1;
    g_spin = local;
    *spent = thread_cpu_s() - start;
  };
  const double main_start = thread_cpu_s();
  std::thread a(spin, &spent_s[0]), b(spin, &spent_s[1]);
  a.join();
  b.join();
  const double percent = stats.cpu_percent();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double expected = 100.0 * (spent_s[0] + spent_s[1] + thread_cpu_s() - main_start) / wall_s;
  EXPECT_NEAR(percent, expected, 15.0);
  EXPECT_LE(percent, 100.0 * std::thread::hardware_concurrency() + 10.0);
}

TEST(ProcessStats, CpuPercentOfASleepIsNearZero) {
  ProcessStats stats;
  stats.cpu_percent();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double percent = stats.cpu_percent();
  EXPECT_GE(percent, 0.0);
  EXPECT_LT(percent, 10.0);
}

TEST(ProcessStats, CpuPercentCoversOnlyTheTimeSinceThePreviousCall) {
  ProcessStats stats;
  const double cpu_start = thread_cpu_s();
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(200)) g_spin = g_spin + 1;
  const double busy = stats.cpu_percent();
  const double busy_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NEAR(busy, 100.0 * (thread_cpu_s() - cpu_start) / busy_wall_s, 10.0);
  EXPECT_GT(busy, 10.0);  // even a loaded machine gives a spinning thread a tenth of a core
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_LT(stats.cpu_percent(), 10.0);  // the busy period before the previous call no longer counts
}

TEST(ProcessStats, DiskFreeOfTmpIsWhatStatvfsSays) {
  uint64_t a = 0, b = 0, c = 0;
  for (int attempt = 0; attempt < 20; ++attempt) {  // other processes write to /tmp too: take a quiet moment
    a = statvfs_free("/tmp");
    b = ProcessStats::disk_free_bytes("/tmp");
    c = statvfs_free("/tmp");
    if (a == c) break;
  }
  EXPECT_GT(b, 0u);
  EXPECT_EQ(b, a);
}

TEST(ProcessStats, DiskFreeOfANonExistentFolderIsThatOfItsExistingParent) {
  const std::string missing = "/tmp/thermolio-no-such-dir-" + std::to_string(::getpid()) + "/sub/folder";
  uint64_t a = 0, b = 0, c = 0;
  for (int attempt = 0; attempt < 20; ++attempt) {
    a = ProcessStats::disk_free_bytes("/tmp");
    b = ProcessStats::disk_free_bytes(missing);
    c = ProcessStats::disk_free_bytes("/tmp");
    if (a == c) break;
  }
  EXPECT_GT(a, 0u);
  EXPECT_EQ(b, a);
  EXPECT_EQ(ProcessStats::disk_free_bytes(missing + "/"), ProcessStats::disk_free_bytes("/tmp"));
}

TEST(ProcessStats, DiskFreeOfARelativeFolderIsThatOfTheWorkingDirectory) {
  const std::string missing = "thermolio-no-such-output-" + std::to_string(::getpid());
  uint64_t a = 0, b = 0, c = 0;
  for (int attempt = 0; attempt < 20; ++attempt) {
    a = statvfs_free(".");
    b = ProcessStats::disk_free_bytes(missing);
    c = statvfs_free(".");
    if (a == c) break;
  }
  EXPECT_EQ(b, a);
}

TEST(ProcessStats, DiskFreeOfAnEmptyPathDoesNotThrow) {
  // output.directory is a free string in the config: "" must not take the health loop down.
  EXPECT_NO_THROW(ProcessStats::disk_free_bytes(""));
}

}  // namespace
}  // namespace thermolio::daemon
