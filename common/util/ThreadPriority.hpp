#pragma once
// Lowers the calling thread's scheduling priority (Linux: a thread's niceness is its own, set with
// setpriority on its thread id), so background work (live anomaly detection, online calibration) yields to
// the LIO and the fusion on a busy rig. Header-only: a few lines of system calls.
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace thermolio::util {

// False when the niceness could not be set (the caller logs it; the thread runs on at its priority).
inline bool lower_this_thread_priority(int nice) {
  return setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), nice) == 0;
}

}  // namespace thermolio::util
