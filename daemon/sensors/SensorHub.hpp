#pragma once
// Where the sensor drivers meet the rest of the daemon: owns the drivers (or the replay source), hands them
// the callbacks that copy their samples into the raw-topic publisher, the LIO stage's queue, the fusion
// stage's and the thermal preview (thermal frames), starts and stops them with the daemon's `start` /
// `stop`, and turns their link states and counters into the per-sensor part of Health, with rates measured
// over the health period.
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "common/status/HealthSnapshot.hpp"
#include "daemon/drivers/SensorDriver.hpp"

namespace thermolio::daemon {

class RawPublisher;
class LioStage;
class FusionStage;
class ThermalPreviewPublisher;
class OnlineRefinementStage;

class SensorHub {
 public:
  // `raw` may be null: raw topics off; `lio` may be null: LIO off; `fusion` may be null: fusion off;
  // `preview` may be null: no thermal preview; `online_calibration` may be null: no online refinement of
  // T_cam_lidar. All must outlive the hub's drivers.
  explicit SensorHub(RawPublisher* raw, LioStage* lio = nullptr, FusionStage* fusion = nullptr,
                     ThermalPreviewPublisher* preview = nullptr, OnlineRefinementStage* online_calibration = nullptr);
  ~SensorHub();
  SensorHub(const SensorHub&) = delete;
  SensorHub& operator=(const SensorHub&) = delete;

  // Callbacks for drivers built before add(); they stay valid for the hub's lifetime.
  drivers::LidarCallbacks lidar_callbacks();
  drivers::ThermalCallback thermal_callback();

  void add(std::unique_ptr<drivers::SensorDriver> driver);
  // A sensor with no driver, reported as "not configured" with this detail.
  void add_not_configured(std::string name, std::string detail);

  // Start and stop every driver; idempotent. Throws what a driver's start() throws (then nothing runs).
  void start();
  void stop();
  bool running() const { return running_.load(); }

  // Called once per health period by the health thread: measures rates since the previous call.
  void update_rates(int64_t now_mono_ns);
  // The latest states, counters and rates (any thread).
  std::vector<status::SensorStatus> status() const;

  uint64_t lidar_packets() const { return lidar_packets_.load(); }
  uint64_t imu_samples() const { return imu_samples_.load(); }
  uint64_t thermal_frames() const { return thermal_frames_.load(); }
  // LiDAR packets and IMU readings kept from the LIO stage because their stamps were not yet mapped onto the
  // host clock (the clock sync locks within a second or two of connecting; receive times would jump then).
  uint64_t lio_unmapped() const { return lio_unmapped_.load(); }

 private:
  RawPublisher* raw_;
  LioStage* lio_;
  FusionStage* fusion_;
  ThermalPreviewPublisher* preview_;
  OnlineRefinementStage* online_calibration_;
  std::vector<std::unique_ptr<drivers::SensorDriver>> drivers_;
  std::vector<status::SensorStatus> not_configured_;
  std::atomic<bool> running_{false};
  std::atomic<uint64_t> lidar_packets_{0}, imu_samples_{0}, thermal_frames_{0}, lio_unmapped_{0};

  struct RateWindow {
    uint64_t received = 0;
    int64_t at_mono_ns = 0;
    double rate_hz = 0;
  };
  mutable std::mutex mutex_;  // guards rates_ and drivers_ against concurrent start/stop/status
  std::map<std::string, RateWindow> rates_;
};

}  // namespace thermolio::daemon
