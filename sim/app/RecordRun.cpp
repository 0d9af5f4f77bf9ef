// thermolio-sim --record: as fast as possible, every sensor's samples in time order into one MCAP file.
#include <spdlog/spdlog.h>
#include <time.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/livox/DataPacket.hpp"
#include "common/mcap/McapWriter.hpp"
#include "common/recording/RawMessages.hpp"
#include "common/recording/TopicChannels.hpp"
#include "common/util/Nanoseconds.hpp"
#include "sim/app/SimRuns.hpp"
#include "sim/app/SimulatedSensors.hpp"
#include "sim/app/TruthFolder.hpp"
#include "sim/gige/DeviceClock.hpp"
#include "sim/livox/LivoxPacketMaker.hpp"
#include "sim/livox/PacketLoss.hpp"

namespace thermolio::sim {
namespace {

double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

using util::ns_of;

}  // namespace

RecordReport record_run(const SimOptions& o) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_s();
  const SimulatedWorld world(o.world, simulated_rig(o));
  SimulatedSensors sensors(world, o);
  const LivoxSetup& livox = sensors.livox;
  LivoxPacketMaker maker(livox.emulator, sensors.points, sensors.livox_imu());
  ThermalRenderer& thermal = sensors.thermal;

  const int64_t epoch_ns = record_epoch_ns(world);
  const gige::DeviceClock camera_clock({o.camera_clock_offset_s, o.camera_clock_drift_ppm}, epoch_ns);
  TruthFolder truth(o.truth_directory.empty() ? o.record_path + ".truth" : o.truth_directory, world, o, epoch_ns);

  mcap::McapWriter writer;
  mcap::WriterOptions writer_options;
  writer_options.fsync_on_chunk_close = false;  // a file written in one go: synced once at close
  writer_options.chunk_size_bytes = 4 << 20;
  writer.open(o.record_path, writer_options);
  recording::TopicChannels channels(writer);

  const double duration_s = o.duration_s;
  // Frame rate 0: no camera.
  const bool camera = o.thermal_frame_rate_hz > 0;
  const double frame_period_s = camera ? 1.0 / o.thermal_frame_rate_hz : 0.0;
  ImuSource* external_imu = sensors.external_imu();
  const double external_imu_rate_hz = sensors.imu.noise().config().sample_rate_hz;
  const PacketLoss loss(o.lidar_packet_loss, livox.emulator.packet_loss_seed);
  const double point_interval_ns = 1e9 / maker.shot_rate_hz();
  const std::string model(livox.model.name);
  RecordReport report;
  uint64_t packet = 0, imu_index = 0, frame = 0, pose = 0, lost = 0;
  std::vector<uint16_t> pixels(camera ? std::size_t(thermal.width_px()) * thermal.height_px() : 0);
  livox::DataPacket parsed;
  double next_progress_s = 1.0;
  // An IMU sample received by the host at stamp_ns (the Livox's own or a separate IMU's).
  const auto write_imu = [&](const livox::ImuSample& s, int64_t stamp_ns, int64_t device_stamp_ns) {
    channels.write(recording::raw_imu_message(o.device_id, {stamp_ns, device_stamp_ns, stamp_ns}, s),
                   o.device_id, stamp_ns);
  };
  while (true) {
    // The next sample of each stream by its time; write the earliest.
    const double t_lidar = maker.packet_first_shot_time_s(packet);
    const double t_imu = maker.has_imu_source() ? maker.imu_time_s(imu_index)
                         : external_imu      ? double(imu_index) / external_imu_rate_hz
                                             : INFINITY;
    const double t_frame = camera ? double(frame) * frame_period_s : INFINITY;
    const double t_pose = double(pose) / 200.0;
    const double t = std::min({t_lidar, t_imu, t_frame, t_pose});
    if (t >= duration_s) break;
    if (t == t_pose) {
      truth.add_pose(epoch_ns + ns_of(t), world.T_world_body(t));
      ++pose;
    } else if (t == t_lidar && loss.lost(packet)) {
      ++lost;  // never reaches the host: not made, not recorded
      ++packet;
    } else if (t == t_lidar) {
      const livox::Bytes bytes = maker.point_packet(packet, 0);
      const recording::RawStamps stamps{epoch_ns + ns_of(t), maker.device_time_ns(t),
                                        epoch_ns + ns_of(maker.packet_ready_time_s(packet))};
      channels.write(recording::raw_lidar_message(
                         o.device_id, stamps, model,
                         std::span(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size())),
                     o.device_id, stamps.stamp_ns);
      ++packet;
    } else if (t == t_imu && external_imu) {
      // A separate IMU (e.g. beside a Mid-70), read and stamped by the host: no device clock of its own.
      const int64_t stamp_ns = epoch_ns + ns_of(t);
      write_imu(external_imu->sample(t), stamp_ns, stamp_ns);
      ++imu_index;
    } else if (t == t_imu) {
      const livox::Bytes bytes = maker.imu_packet(imu_index, 0);
      livox::parse_data_packet(bytes, point_interval_ns, parsed);
      write_imu(*parsed.imu, epoch_ns + ns_of(t), parsed.timestamp_ns);
      ++imu_index;
    } else {
      sensors.render_thermal(t, pixels);
      const int64_t stamp_ns = epoch_ns + ns_of(t);
      channels.write(
          recording::raw_thermal_message(o.device_id, {stamp_ns, camera_clock.device_ns(stamp_ns), stamp_ns},
                                         frame, uint32_t(thermal.width_px()), uint32_t(thermal.height_px()),
                                         o.thermal_pixel_format, pixels),
          o.device_id, stamp_ns);
      ++frame;
    }
    if (t >= next_progress_s) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      spdlog::info("recorded {:.0f} of {:.0f} s ({:.1f}x real time): {} LiDAR packets ({} lost), {} IMU, {} frames",
                   t, duration_s, t / std::max(wall, 1e-9), packet - lost, lost, imu_index, frame);
      next_progress_s += 5.0;
    }
  }
  writer.close();
  truth.close();
  report.lidar_packets = packet - lost;
  report.lidar_packets_lost = lost;
  report.imu_samples = imu_index;
  report.thermal_frames = frame;
  report.truth_poses = pose;
  report.simulated_s = duration_s;
  report.file_bytes = std::filesystem::file_size(o.record_path);
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  report.cpu_s = process_cpu_s() - cpu0;
  return report;
}

}  // namespace thermolio::sim
