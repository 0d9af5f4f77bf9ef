#pragma once
// Livox point packets -> the estimator's scans (lio::Scan) of a fixed period on the host clock: the driver
// side of the LIO, so that common/lio takes points with times and knows no Livox type. Scan boundaries are
// the multiples of the period (so two assemblers fed the same stream cut the same scans, whatever packet they
// start with); a packet that straddles a boundary has its points split between the two scans by their own
// times.
//
// Per-point host time = packet_stamp_ns + (point.timestamp_ns - packet.timestamp_ns): the packet's host
// stamp is the mapped time of its first point, and the device clock's drift over one packet (<= 1 ms) is
// far below a microsecond.
//
// Dropped (and counted): points with zero xyz (Livox "no return"), points closer than min_range_m or
// farther than max_range_m (or not finite), second returns when first_return_only, and points that arrive
// after their scan was already handed out (a packet late by more than a period).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/lio/LioTypes.hpp"
#include "common/lio/ScanAssemblerConfig.hpp"
#include "common/livox/DataPacket.hpp"

namespace thermolio::livox {

using lio::ScanAssemblerConfig;

struct ScanAssemblerStats {
  uint64_t packets = 0;        // point packets added (IMU packets are ignored, not counted)
  uint64_t points_in = 0;      // every point of those packets
  uint64_t points_kept = 0;    // points put into scans
  uint64_t dropped_zero = 0;   // "no return" (0, 0, 0)
  uint64_t dropped_range = 0;  // outside [min_range_m, max_range_m] or not finite
  uint64_t dropped_second_return = 0;
  uint64_t dropped_late = 0;  // for a scan already handed out
  uint64_t scans = 0;         // scans handed out (add_packet and flush)
  uint64_t clock_resets = 0;  // backward host clock steps (see backward_jump_reset_s)
};

class ScanAssembler {
 public:
  // Throws std::invalid_argument for a config validate() refuses.
  explicit ScanAssembler(ScanAssemblerConfig config);

  // Appends completed scans (those whose period ended at or before this packet's first point) to `done`,
  // oldest first. Periods with no kept point produce no scan. IMU packets (packet.imu set) are ignored.
  void add_packet(int64_t packet_stamp_ns, const DataPacket& packet, std::vector<lio::Scan>& done);

  // The oldest partial scan still held (at the end of a stream); call until nullopt (a packet straddling a
  // boundary can leave two).
  std::optional<lio::Scan> flush();

  const ScanAssemblerConfig& config() const { return config_; }
  const ScanAssemblerStats& stats() const { return stats_; }
  int64_t period_ns() const { return period_ns_; }

 private:
  struct OpenScan {
    int64_t index = 0;   // start_ns / period_ns
    bool sorted = true;  // points still in time order
    lio::Scan scan;
  };
  OpenScan& open_scan(int64_t index);
  void hand_out(OpenScan& open, std::vector<lio::Scan>& done);

  ScanAssemblerConfig config_;
  int64_t period_ns_;
  double min_range_sq_;
  double max_range_sq_;
  std::vector<OpenScan> open_;                // by increasing index; usually one or two
  std::optional<int64_t> handed_out_end_ns_;  // end of the newest scan handed out
  ScanAssemblerStats stats_;
};

}  // namespace thermolio::livox
