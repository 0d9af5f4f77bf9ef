#pragma once
// Livox point packets -> scans of a fixed period on the host clock. Scan boundaries are the multiples of the
// period (so two assemblers fed the same stream cut the same scans, whatever packet they start with); a
// packet that straddles a boundary has its points split between the two scans by their own times.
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

#include "common/config/Key.hpp"
#include "common/lio/LioTypes.hpp"
#include "common/livox/DataPacket.hpp"

namespace thermolio::lio {

struct ScanAssemblerConfig {
  // 10 Hz scans, the rate FAST-LIO and Faster-LIO are tuned for
  double scan_period_s = config::key(&scan_period_s, "scan_period_s", 0.1, {0.001, 10.0},
                                     "LiDAR scan period, seconds: packets are cut into scans at multiples of "
                                     "it on the host clock (0.1: 10 Hz scans)");
  double min_range_m =
      config::key(&min_range_m, "min_range_m", 0.5, {0.0, 1000.0},
                  "Returns closer than this, metres, are dropped (the rig itself, the operator)");
  // beyond the Avia's and Mid-70's specified range: noise
  double max_range_m =
      config::key(&max_range_m, "max_range_m", 200, {config::positive, 10000.0},
                  "Returns farther than this, metres, are dropped; above lio.scan.min_range_m");
  bool first_return_only = config::key(&first_return_only, "first_return_only", false,
                                       "Dual-return data types: keep only the first (strongest) return");
  // A packet stamped this much before the last boundary handed out is a host clock step backwards, not a
  // late packet: the assembler hands out what it holds and starts over at the new time.
  double backward_jump_reset_s =
      config::key(&backward_jump_reset_s, "backward_jump_reset_s", 1.0, {0.001, 3600.0},
                  "A packet this much (s) before the last scan handed out is a host clock step back: the "
                  "assembler starts over; at least lio.scan.scan_period_s");

  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key> and its value.
  void validate(const std::string& where) const;
};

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
  void add_packet(int64_t packet_stamp_ns, const livox::DataPacket& packet, std::vector<Scan>& done);

  // The oldest partial scan still held (at the end of a stream); call until nullopt (a packet straddling a
  // boundary can leave two).
  std::optional<Scan> flush();

  const ScanAssemblerConfig& config() const { return config_; }
  const ScanAssemblerStats& stats() const { return stats_; }
  int64_t period_ns() const { return period_ns_; }

 private:
  struct OpenScan {
    int64_t index = 0;   // start_ns / period_ns
    bool sorted = true;  // points still in time order
    Scan scan;
  };
  OpenScan& open_scan(int64_t index);
  void hand_out(OpenScan& open, std::vector<Scan>& done);

  ScanAssemblerConfig config_;
  int64_t period_ns_;
  double min_range_sq_;
  double max_range_sq_;
  std::vector<OpenScan> open_;                // by increasing index; usually one or two
  std::optional<int64_t> handed_out_end_ns_;  // end of the newest scan handed out
  ScanAssemblerStats stats_;
};

}  // namespace thermolio::lio
