#pragma once
// An external IMU read over MAVLink 2 from a flight controller (PX4 or ArduPilot) streaming to this companion
// computer over UDP: the IMU of a drone rig whose LiDAR has none (the paper's Mid-70). Written by hand on
// common/mavlink (no MAVLink library is packaged for Debian).
//
//   MavlinkImuDriver imu(config, [&](const ImuReading& r) { ... });
//   imu.start();   // listening on listen_port; "imu" in Health
//
// What it does: takes HIGHRES_IMU (m/s^2, rad/s, us since boot) or SCALED_IMU (mG, mrad/s, ms since boot)
// from the first autopilot heard (or system_id), converts to the ImuReading units (g, rad/s), stamps each
// sample on the host clock through a ClockSync fed with (FC stamp, kernel receive time), as the Livox driver
// does; sends TIMESYNC requests to the flight controller and keeps the round-trip offset of the best recent
// answer, which Health reports beside the stream's own mapping (the two agree to the loopback's or the
// link's jitter). Lost samples are counted from stamp gaps; bad checksums and undecodable frames as
// malformed. A flight controller silent for lost_after_s is LOST; when it comes back (or reboots: its
// clock jumps) the mapping restarts.
#include <functional>
#include <memory>

#include "daemon/drivers/SensorDriver.hpp"
#include "daemon/drivers/imu/MavlinkImuConfig.hpp"

namespace thermolio::drivers {

// The flight controller's clock against the host's, from TIMESYNC round trips.
struct MavlinkTimesyncFigures {
  int answers = 0;
  double offset_s = 0;  // host (CLOCK_REALTIME) minus FC time, from the answer with the shortest round trip
  double round_trip_s = 0;  // of that answer: the offset is good to half of it
  double stream_offset_s = 0;  // the same offset from the IMU stream's ClockSync (0 until it locks)
};

class MavlinkImuDriver : public SensorDriver {
 public:
  // Throws std::invalid_argument for a config validate() refuses.
  MavlinkImuDriver(const MavlinkImuConfig& config, std::function<void(const ImuReading&)> on_imu);
  ~MavlinkImuDriver() override;
  void start() override;
  void stop() override;
  std::vector<SensorLinkStatus> status() const override;  // {"imu"}
  std::uint16_t port() const;  // the bound port, once started
  MavlinkTimesyncFigures timesync() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace thermolio::drivers
