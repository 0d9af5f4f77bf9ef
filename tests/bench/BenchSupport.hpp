#pragma once
// What the benchmarks measure with and print beside their figures. The machine is shared: a benchmark reports
// this thread's CPU time (what the code costs) next to the wall clock, and the load average it ran under.
#include <time.h>

#include <cstdio>
#include <string>

namespace thermolio::bench {

// This thread's CPU time in seconds (CLOCK_THREAD_CPUTIME_ID).
inline double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The 1, 5 and 15 minute load averages as /proc/loadavg has them ("0.52 0.61 0.70"), or "unknown".
inline std::string load_average() {
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  if (!f) return "unknown";
  char buffer[64] = {};
  const bool ok = std::fgets(buffer, sizeof buffer, f) != nullptr;
  std::fclose(f);
  std::string text = ok ? buffer : "unknown";
  return text.substr(0, text.find(' ', text.find(' ', text.find(' ') + 1) + 1));
}

}  // namespace thermolio::bench
