// thermolio-test-publish: publishes a known number of samples on chosen topics, as given devices, so the
// integration tests can compare what a recorder wrote against what was really sent. Logs one line per
// published sample ("<topic> <device> <sequence> <stamp_ns>") to --log when asked.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>

#include "common/dds/Error.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/Writer.hpp"
#include "common/util/Time.hpp"

using namespace thermolio;

namespace {

template <class W>
void wait_for_readers(const W& writer, uint32_t readers, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (writer.matched_readers() < readers) {
    if (std::chrono::steady_clock::now() > end) {
      std::fprintf(stderr, "thermolio-test-publish: %s: only %u of %u readers matched\n",
                   std::string(writer.spec().name).c_str(), writer.matched_readers(), readers);
      std::exit(3);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// A reliable keep-all write blocks up to the QoS max_blocking_time while a reader is behind (a loaded CI
// machine), then times out: a publisher of reliable data tries again rather than lose the sample, as the
// daemon's RawPublisher does. Gives up (exit 4) after 60 s.
template <class W, class S>
void write_reliably(W& writer, const S& sample, int64_t stamp) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (true) {
    try {
      writer.write(sample, stamp);
      return;
    } catch (const dds::DdsError& e) {
      if (e.code() != DDS_RETCODE_TIMEOUT || std::chrono::steady_clock::now() >= give_up) {
        std::fprintf(stderr, "thermolio-test-publish: %s\n", e.what());
        std::exit(4);
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Publishes known test samples (commands, raw IMU, pose) for integration tests."};
  std::vector<std::string> devices{"rig-a"};
  int count = 100;
  double rate_hz = 200;
  uint32_t readers = 1;
  std::string log_path, site = "default";
  std::vector<std::string> topics{"command", "raw/imu", "pose"};
  size_t payload_bytes = 0;
  app.add_option("--devices", devices, "Device ids to publish as")->delimiter(',');
  app.add_option("--count", count, "Samples per topic and device");
  app.add_option("--rate-hz", rate_hz, "Publication rate per topic and device (0: as fast as possible)");
  app.add_option("--readers", readers, "Wait for this many matched readers per writer first");
  app.add_option("--topics", topics, "command, raw/imu, pose, raw/lidar")->delimiter(',');
  app.add_option("--payload-bytes", payload_bytes, "Size of raw/lidar packets");
  app.add_option("--site", site, "DDS partition");
  app.add_option("--log", log_path, "Write one line per published sample");
  CLI11_PARSE(app, argc, argv);

  dds::ParticipantConfig pc;
  pc.partitions = {site};
  dds::Participant participant(pc);
  const auto has = [&](const char* t) { return std::find(topics.begin(), topics.end(), t) != topics.end(); };
  std::optional<dds::Writer<thermolio_msg_Command>> command;
  std::optional<dds::Writer<thermolio_msg_RawImu>> imu;
  std::optional<dds::Writer<thermolio_msg_Pose>> pose;
  std::optional<dds::Writer<thermolio_msg_RawLidarPacket>> lidar;
  if (has("command")) wait_for_readers(command.emplace(participant), readers, 20);
  if (has("raw/imu")) wait_for_readers(imu.emplace(participant), readers, 20);
  if (has("pose")) wait_for_readers(pose.emplace(participant), readers, 20);
  if (has("raw/lidar")) wait_for_readers(lidar.emplace(participant), readers, 20);

  std::ofstream log;
  if (!log_path.empty()) log.open(log_path);
  std::vector<uint8_t> payload(payload_bytes);
  for (size_t i = 0; i < payload.size(); ++i) payload[i] = uint8_t(i * 31);
  const std::string verb = "noop", frame = "map", model = "test";
  const auto period = rate_hz > 0 ? std::chrono::duration<double>(1.0 / rate_hz) : std::chrono::duration<double>(0);
  auto next = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i) {
    for (const auto& device : devices) {
      const int64_t stamp = util::now_ns();
      const std::string request = "test-" + device + "-" + std::to_string(i);
      if (command) {
        thermolio_msg_Command c{};
        c.device_id = dds::borrow(device);
        c.request_id = dds::borrow(request);
        c.client_id = dds::borrow(verb);
        c.verb = dds::borrow(verb);
        c.stamp_ns = stamp;
        write_reliably(*command, c, stamp);
        if (log) log << "command " << device << " " << i << " " << stamp << "\n";
      }
      if (imu) {
        thermolio_msg_RawImu m{};
        m.device_id = dds::borrow(device);
        m.stamp_ns = stamp;
        m.device_stamp_ns = i;
        m.angular_velocity_rad_s = {0.01 * i, 0, 0};
        m.linear_acceleration_g = {0, 0, 1};
        write_reliably(*imu, m, stamp);
        if (log) log << "raw/imu " << device << " " << i << " " << stamp << "\n";
      }
      if (pose) {
        thermolio_msg_Pose p{};
        p.device_id = dds::borrow(device);
        p.stamp_ns = stamp;
        p.sequence_number = uint64_t(i);
        p.frame_id = dds::borrow(frame);
        p.orientation.w = 1;
        write_reliably(*pose, p, stamp);
        if (log) log << "pose " << device << " " << i << " " << stamp << "\n";
      }
      if (lidar) {
        thermolio_msg_RawLidarPacket l{};
        l.device_id = dds::borrow(device);
        l.stamp_ns = stamp;
        l.sensor_model = dds::borrow(model);
        l.packet = dds::borrow_sequence<dds_sequence_octet>(std::span(payload));
        write_reliably(*lidar, l, stamp);
        if (log) log << "raw/lidar " << device << " " << i << " " << stamp << "\n";
      }
    }
    if (log) log.flush();
    if (rate_hz > 0) {
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
      std::this_thread::sleep_until(next);
    }
  }
  // Reliable samples must reach the readers before the writers go away.
  if (command) command->wait_for_acks(10);
  if (imu) imu->wait_for_acks(10);
  if (lidar) lidar->wait_for_acks(10);
  return 0;
}
