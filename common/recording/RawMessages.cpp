#include "common/recording/RawMessages.hpp"

namespace thermolio::recording {

thermolio_msg_RawLidarPacket raw_lidar_message(const std::string& device_id, const RawStamps& stamps,
                                               const std::string& sensor_model,
                                               std::span<const std::uint8_t> packet) {
  thermolio_msg_RawLidarPacket m{};
  m.device_id = dds::borrow(device_id);
  m.stamp_ns = stamps.stamp_ns;
  m.device_stamp_ns = stamps.device_stamp_ns;
  m.receive_ns = stamps.receive_ns;
  m.sensor_model = dds::borrow(sensor_model);
  m.packet = dds::borrow_sequence<dds_sequence_octet>(packet);
  return m;
}

thermolio_msg_RawImu raw_imu_message(const std::string& device_id, const RawStamps& stamps,
                                     const livox::ImuSample& sample) {
  thermolio_msg_RawImu m{};
  m.device_id = dds::borrow(device_id);
  m.stamp_ns = stamps.stamp_ns;
  m.device_stamp_ns = stamps.device_stamp_ns;
  m.receive_ns = stamps.receive_ns;
  m.angular_velocity_rad_s = {sample.gyro_x_rad_s, sample.gyro_y_rad_s, sample.gyro_z_rad_s};
  m.linear_acceleration_g = {sample.acc_x_g, sample.acc_y_g, sample.acc_z_g};
  return m;
}

thermolio_msg_RawThermalFrame raw_thermal_message(const std::string& device_id, const RawStamps& stamps,
                                                  std::uint64_t frame_number, std::uint32_t width,
                                                  std::uint32_t height, const std::string& pixel_format,
                                                  std::span<const std::uint16_t> pixels) {
  thermolio_msg_RawThermalFrame m{};
  m.device_id = dds::borrow(device_id);
  m.stamp_ns = stamps.stamp_ns;
  m.device_stamp_ns = stamps.device_stamp_ns;
  m.receive_ns = stamps.receive_ns;
  m.frame_number = frame_number;
  m.width = width;
  m.height = height;
  m.pixel_format = dds::borrow(pixel_format);
  m.pixels = dds::borrow_sequence<dds_sequence_uint16>(pixels);
  return m;
}

}  // namespace thermolio::recording
