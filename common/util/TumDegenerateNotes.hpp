#pragma once
// The comments a trajectory file carries around a degenerate stretch (the LIO reported DEGENERATE: geometry
// did not constrain some pose direction, so the poses there are the IMU's prediction along it), written by
// the daemon's TrajectoryRecorder and read back by the analysis (the report's run section, `traj`). TUM
// readers skip them (they are '#' comments), so the file stays plain TUM for evo and others:
//   # degenerate from 1796000029.900000000: <the LIO's detail> (the poses up to the next comment are ...)
//   ...poses...
//   # constrained again from 1796000044.900000000 (degenerate for 15.000 s)
#include <cstdint>
#include <string>
#include <vector>

namespace thermolio::util {

std::string format_degenerate_start(int64_t stamp_ns, const std::string& detail);
std::string format_degenerate_end(int64_t stamp_ns, int64_t since_ns);

struct DegenerateStretch {
  int64_t start_ns = 0;
  int64_t end_ns = 0;      // the first constrained pose after it; the file's last pose when it never ended
  bool ended = false;      // false: the file ends inside it
  std::string detail;      // the LIO's words: which directions were weak
  double duration_s() const { return double(end_ns - start_ns) * 1e-9; }
};

// Every stretch in a TUM file, in order; nothing when it has none or cannot be read (the pose reader reports
// that). A stretch left open at the end closes at the last pose.
std::vector<DegenerateStretch> read_degenerate_stretches(const std::string& tum_path);

}  // namespace thermolio::util
