#pragma once
// What every sensor driver gives the daemon: start/stop, its link state for Health, and samples delivered
// through callbacks on the driver's own receive thread. Callbacks must return quickly (copy and queue); a
// driver never blocks on its consumers.
//
// Stamps: host_stamp_ns is the sample time on the host clock (CLOCK_REALTIME, UTC ns), i.e. the device stamp
// mapped through the driver's ClockSync once locked, and the receive time before that (host_stamp_mapped
// says which). device_stamp_ns is the device's own stamp, untouched, for replay and for clock-sync tests.
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/livox/DataPacket.hpp"
#include "common/status/HealthSnapshot.hpp"

namespace thermolio::drivers {

// One Livox point-data datagram as received, parsed.
struct LidarPacket {
  int64_t host_receive_ns = 0;
  int64_t host_stamp_ns = 0;  // first point's time on the host clock
  bool host_stamp_mapped = false;
  int64_t device_stamp_ns = 0;
  std::string_view sensor_model;     // "mid70", "avia", "horizon"
  std::span<const uint8_t> bytes;    // the datagram, for raw/lidar
  const livox::DataPacket* parsed = nullptr;  // points with device-clock timestamps
};

struct ImuReading {
  int64_t host_receive_ns = 0;
  int64_t host_stamp_ns = 0;
  bool host_stamp_mapped = false;
  int64_t device_stamp_ns = 0;
  livox::ImuSample sample;  // rad/s and g, as Livox sends them
};

struct ThermalFrame {
  int64_t host_receive_ns = 0;
  int64_t host_stamp_ns = 0;  // exposure time on the host clock
  bool host_stamp_mapped = false;
  int64_t device_stamp_ns = 0;
  uint64_t frame_number = 0;  // GigE Vision frame (block) id
  uint32_t width = 0;
  uint32_t height = 0;
  std::string pixel_format;  // GenICam name: "Mono16", "Mono14"
  std::vector<uint16_t> pixels;  // row-major DN
};

// Stamps a sample (LidarPacket, ImuReading, ThermalFrame) by the rule above: host_stamp_ns is mapped_ns, the
// device stamp mapped through the clock sync, or the receive time while the sync gives no mapping.
template <typename Sample>
void set_stamps(Sample& sample, int64_t host_receive_ns, int64_t device_stamp_ns,
                std::optional<int64_t> mapped_ns) {
  sample.host_receive_ns = host_receive_ns;
  sample.host_stamp_ns = mapped_ns.value_or(host_receive_ns);
  sample.host_stamp_mapped = mapped_ns.has_value();
  sample.device_stamp_ns = device_stamp_ns;
}

struct LidarCallbacks {
  std::function<void(const LidarPacket&)> on_points;
  std::function<void(const ImuReading&)> on_imu;
};

using ThermalCallback = std::function<void(ThermalFrame&&)>;

// A driver's link state, in the Health vocabulary. rate_hz is left 0: the daemon computes rates from
// `received` over its health period.
using SensorLinkStatus = status::SensorStatus;

class SensorDriver {
 public:
  virtual ~SensorDriver() = default;
  // Starts the driver's threads (searching for the device). Throws on a configuration the driver refuses.
  virtual void start() = 0;
  // Stops streaming and joins the threads; idempotent.
  virtual void stop() = 0;
  // One entry per sensor the driver serves ("lidar" and "imu" for a Livox, "thermal" for a camera).
  virtual std::vector<SensorLinkStatus> status() const = 0;
};

}  // namespace thermolio::drivers
