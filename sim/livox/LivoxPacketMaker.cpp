#include "sim/livox/LivoxPacketMaker.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace thermolio::sim {
namespace {

constexpr double kCdegPerRad = 18000.0 / std::numbers::pi;

std::int32_t to_mm(float metres) { return static_cast<std::int32_t>(std::lround(static_cast<double>(metres) * 1e3)); }

livox::CartesianSample cartesian_of(const EmulatedReturn& r) {
  if (!r.hit) return {};
  return {to_mm(r.x_m), to_mm(r.y_m), to_mm(r.z_m), r.reflectivity, r.tag};
}

// Direction of a return in the wire's 0.01° units: zenith from +z in [0, 18000], azimuth from +x towards +y
// in [0, 36000).
void direction_cdeg(const EmulatedReturn& r, std::uint16_t& zenith, std::uint16_t& azimuth) {
  const double x = r.x_m, y = r.y_m, z = r.z_m;
  const double range = std::sqrt(x * x + y * y + z * z);
  if (range == 0.0) {
    zenith = azimuth = 0;
    return;
  }
  zenith = static_cast<std::uint16_t>(std::lround(std::acos(std::clamp(z / range, -1.0, 1.0)) * kCdegPerRad));
  double az = std::atan2(y, x) * kCdegPerRad;
  if (az < 0) az += 36000.0;
  long az_cdeg = std::lround(az);
  if (az_cdeg >= 36000) az_cdeg -= 36000;
  azimuth = static_cast<std::uint16_t>(az_cdeg);
}

std::uint32_t depth_mm(const EmulatedReturn& r) {
  if (!r.hit) return 0;
  const double x = r.x_m, y = r.y_m, z = r.z_m;
  return static_cast<std::uint32_t>(std::lround(std::sqrt(x * x + y * y + z * z) * 1e3));
}

}  // namespace

LivoxPacketMaker::LivoxPacketMaker(const LivoxEmulatorConfig& config, LidarPointSource& points, ImuSource* imu)
    : config_(config), points_(points), imu_(imu) {
  validate(config_);
  model_ = *livox_device_model(config_.device_type);
  layout_ = *livox::layout_of(config_.data_type);
  shot_rate_hz_ = config_.shot_rate_hz > 0 ? config_.shot_rate_hz : model_.shot_rate_hz;
  returns_.resize(layout_.firings * layout_.returns);
  cartesian_.resize(returns_.size());
  spherical_.resize(returns_.size());
}

double LivoxPacketMaker::shot_time_s(std::uint64_t k) const { return static_cast<double>(k) / shot_rate_hz_; }

double LivoxPacketMaker::packet_first_shot_time_s(std::uint64_t n) const {
  return shot_time_s(n * layout_.firings);
}

double LivoxPacketMaker::packet_ready_time_s(std::uint64_t n) const {
  return shot_time_s(n * layout_.firings + layout_.firings - 1);
}

double LivoxPacketMaker::imu_time_s(std::uint64_t m) const { return static_cast<double>(m) / config_.imu_rate_hz; }

std::uint64_t LivoxPacketMaker::first_packet_at_or_after(double t_s) const {
  if (t_s <= 0) return 0;
  const double shots = std::ceil(t_s * shot_rate_hz_);
  return static_cast<std::uint64_t>(std::ceil(shots / static_cast<double>(layout_.firings)));
}

std::int64_t LivoxPacketMaker::device_time_ns(double t_s) const {
  return std::llround(t_s * 1e9 * (1.0 + config_.clock_drift_ppm * 1e-6) + config_.clock_offset_s * 1e9);
}

double LivoxPacketMaker::true_time_s(std::int64_t device_ns) const {
  return (static_cast<double>(device_ns) - config_.clock_offset_s * 1e9) / (1.0 + config_.clock_drift_ppm * 1e-6) *
         1e-9;
}

livox::DataPacketHeader LivoxPacketMaker::header(std::int64_t device_ns, std::uint8_t data_type,
                                                 std::uint32_t status) const {
  livox::DataPacketHeader h;
  h.slot = config_.slot;
  h.lidar_id = config_.lidar_id;
  h.status_code = status;
  h.timestamp_type = static_cast<std::uint8_t>(livox::TimestampType::kDeviceClock);
  h.data_type = data_type;
  h.timestamp_raw = static_cast<std::uint64_t>(device_ns);
  return h;
}

livox::Bytes LivoxPacketMaker::point_packet(std::uint64_t n, std::uint32_t status_code) {
  const std::uint64_t first_shot = n * layout_.firings;
  for (auto& r : returns_) r = EmulatedReturn{};
  points_.fill(first_shot, layout_.returns, returns_);
  const livox::DataPacketHeader h = header(device_time_ns(shot_time_s(first_shot)), config_.data_type, status_code);
  const auto type = static_cast<livox::DataType>(config_.data_type);
  const bool spherical = type == livox::DataType::kSpherical || type == livox::DataType::kExtendedSpherical ||
                         type == livox::DataType::kDualExtendedSpherical;
  if (!spherical) {
    for (std::size_t i = 0; i < returns_.size(); ++i) cartesian_[i] = cartesian_of(returns_[i]);
    return livox::encode_data_packet(h, std::span<const livox::CartesianSample>(cartesian_));
  }
  // The spherical types carry one direction per return (two per firing sharing one in type 5): take it from
  // the firing's first return that hit, so both returns of a dual pair agree.
  const std::size_t per_shot = layout_.returns;
  for (std::size_t shot = 0; shot < layout_.firings; ++shot) {
    std::uint16_t zenith = 0, azimuth = 0;
    for (std::size_t r = 0; r < per_shot; ++r) {
      if (returns_[shot * per_shot + r].hit) {
        direction_cdeg(returns_[shot * per_shot + r], zenith, azimuth);
        break;
      }
    }
    for (std::size_t r = 0; r < per_shot; ++r) {
      const EmulatedReturn& ret = returns_[shot * per_shot + r];
      spherical_[shot * per_shot + r] = {depth_mm(ret), zenith, azimuth, ret.hit ? ret.reflectivity : std::uint8_t{0},
                                         ret.hit ? ret.tag : std::uint8_t{0}};
    }
  }
  return livox::encode_data_packet(h, std::span<const livox::SphericalSample>(spherical_));
}

livox::Bytes LivoxPacketMaker::imu_packet(std::uint64_t m, std::uint32_t status_code) {
  if (imu_ == nullptr) throw std::logic_error("LivoxPacketMaker::imu_packet: no ImuSource was given");
  const double t = imu_time_s(m);
  const livox::ImuSample sample = imu_->sample(t);
  return livox::encode_data_packet(header(device_time_ns(t), static_cast<std::uint8_t>(livox::DataType::kImu), status_code),
                                   sample);
}

}  // namespace thermolio::sim
