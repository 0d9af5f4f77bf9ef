// bench_view_publisher: a stand-in rig for the gateway benchmarks (tests/bench/view/run.sh), writing the real
// message types through common/dds on their catalogue topics.
//
//   stream   poses (50 Hz) and Draco thermal scans of a Mid-70 (10 Hz, ~10 000 points, common/codec with the
//            daemon's scan options) with the DDS source timestamp = the host clock at the write, so that a
//            client's receipt time minus `source_ns` is the whole publish -> page latency. (The daemon stamps
//            its clouds with the scan's time, which is up to a scan period older than the write.)
//   model    a site model of --voxels 2 cm voxels as transient-local map tiles (4 m tiles, the daemon's light
//            tile encoding: position + temperature + voxel size), then stays until SIGINT/SIGTERM so that the
//            samples stay available to late readers, as a rig's writer does.
//   ddsperf  the DDS baseline of the same run: Cyclone's ddsperf ping/pong at --size bytes (one-way = half a
//            round trip), through tests/bench/dds's runner.
// Each mode prints one JSON line on stdout with what it wrote (sizes, counts), for run.sh's table.
#include <signal.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "common/codec/ThermalCloudCodec.hpp"
#include "common/dds/Message.hpp"
#include "common/dds/Participant.hpp"
#include "common/dds/Writer.hpp"
#include "common/fusion/TileCodec.hpp"
#include "tests/bench/dds/Ddsperf.hpp"
#include "tests/bench/render/SyntheticMap.hpp"
#include "tests/bench/view/SyntheticScan.hpp"

namespace thermolio::bench::view {
namespace {

using Clock = std::chrono::steady_clock;

int64_t realtime_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// SIGINT/SIGTERM end the run at the next write (stream) or wake the wait (model).
volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

struct StreamOptions {
  double seconds = 30;
  double scan_rate_hz = 10;
  double pose_rate_hz = 50;
  int distinct_scans = 20;  // encoded before the run and cycled, so the publisher costs no CPU while timed
};

nlohmann::json run_stream(dds::Participant& participant, const std::string& device_id,
                          const StreamOptions& o) {
  codec::EncodeOptions encoding;
  encoding.keep_order = true;  // as the daemon's FusedCloudPublisher: scans in acquisition order
  struct Scan {
    std::vector<uint8_t> bytes;
    uint32_t points = 0;
    double x_m = 0;
  };
  std::vector<Scan> scans;
  std::size_t payload_bytes = 0, points = 0;
  for (int i = 0; i < o.distinct_scans; ++i) {
    const double x = 0.1 * i;  // walking at 1 m/s
    const codec::ThermalCloud cloud = synthetic_scan({}, x, 0.1 * i, static_cast<uint32_t>(i + 1));
    Scan s{codec::encode(cloud, encoding).bytes, static_cast<uint32_t>(cloud.size()), x};
    payload_bytes += s.bytes.size();
    points += s.points;
    scans.push_back(std::move(s));
  }
  dds::Writer<thermolio_msg_Cloud> cloud_writer(participant);
  dds::Writer<thermolio_msg_Pose> pose_writer(participant);
  const std::string frame_id = "world";
  // The first samples only once the gateway listens, so none is lost to discovery.
  const auto match_deadline = Clock::now() + std::chrono::seconds(20);
  while ((cloud_writer.matched_readers() == 0 || pose_writer.matched_readers() == 0) && !g_stop &&
         Clock::now() < match_deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));

  const auto start = Clock::now();
  const auto pose_period = std::chrono::duration<double>(1.0 / o.pose_rate_hz);
  const int poses_per_scan = std::max(1, static_cast<int>(std::lround(o.pose_rate_hz / o.scan_rate_hz)));
  uint64_t pose_seq = 0, scan_seq = 0;
  for (uint64_t tick = 0; !g_stop; ++tick) {
    const auto due =
        start + std::chrono::duration_cast<Clock::duration>(pose_period * static_cast<double>(tick));
    if (due - start > std::chrono::duration<double>(o.seconds)) break;
    std::this_thread::sleep_until(due);
    const int64_t now_ns = realtime_ns();
    const Scan& scan = scans[scan_seq % scans.size()];
    thermolio_msg_Pose pose{};
    pose.device_id = dds::borrow(device_id);
    pose.stamp_ns = now_ns;
    pose.sequence_number = pose_seq++;
    pose.frame_id = dds::borrow(frame_id);
    pose.position_m = {scan.x_m, 0, 1.2};
    pose.orientation = {1, 0, 0, 0};
    pose.velocity_m_s = {1, 0, 0};
    pose.status = thermolio_msg_LIO_TRACKING;
    pose_writer.write(pose, now_ns);
    if (tick % poses_per_scan != 0) continue;
    thermolio_msg_Cloud cloud{};
    cloud.device_id = dds::borrow(device_id);
    cloud.stamp_ns = now_ns;
    cloud.sequence_number = scan_seq++;
    cloud.frame_id = dds::borrow(frame_id);
    cloud.body_to_world.rotation = {1, 0, 0, 0};
    cloud.body_to_world.translation_m = pose.position_m;
    cloud.point_count = scan.points;
    cloud.has_temperature = true;
    cloud.has_point_time = true;
    cloud.draco = dds::borrow_sequence<dds_sequence_octet>(std::span(scan.bytes));
    // Stamped at the write itself (not the scan's time): receipt - source_ns is the path's latency.
    cloud_writer.write(cloud, realtime_ns());
  }
  return {{"mode", "stream"},
          {"scans_written", scan_seq},
          {"poses_written", pose_seq},
          {"seconds", std::chrono::duration<double>(Clock::now() - start).count()},
          {"scan_points_mean", static_cast<double>(points) / scans.size()},
          {"scan_bytes_mean", static_cast<double>(payload_bytes) / scans.size()},
          {"scan_bytes_per_point", static_cast<double>(payload_bytes) / static_cast<double>(points)}};
}

struct ModelOptions {
  std::size_t voxels = 1'500'000;
  float voxel_size_m = 0.02f;  // the daemon's fusion.voxel_size_m
  float tile_size_m = 4.0f;    // the daemon's map.tile_size_m
};

// The synthetic site of tests/bench/render at 2 cm (5.3 M voxels), cut to the first `voxels` of them in x:
// whole surfaces (ground, facade, deck, pillars) over a strip of the street, as a walk along it would map.
std::vector<fusion::VoxelRecord> site_model(const ModelOptions& o) {
  std::vector<fusion::VoxelRecord> all = render::bench::site_map(o.voxel_size_m);
  if (all.size() <= o.voxels) return all;
  std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(o.voxels), all.end(),
                   [](const auto& a, const auto& b) { return a.position_m.x() < b.position_m.x(); });
  all.resize(o.voxels);
  return all;
}

nlohmann::json run_model(dds::Participant& participant, const std::string& device_id, const ModelOptions& o) {
  const auto t0 = Clock::now();
  std::map<fusion::TileKey, std::vector<fusion::VoxelRecord>> tiles;
  const int64_t stamp_ns = realtime_ns();
  for (fusion::VoxelRecord& v : site_model(o)) {
    v.first_ns = v.last_ns = stamp_ns;
    const auto index = [&](float p) { return static_cast<int32_t>(std::floor(p / o.tile_size_m)); };
    tiles[{index(v.position_m.x()), index(v.position_m.y()), index(v.position_m.z())}].push_back(v);
  }
  fusion::TileCodecConfig codec;  // the daemon's live tiles (map.tile_statistics false)
  codec.include_statistics = false;
  codec.include_times = false;
  dds::Writer<thermolio_msg_MapTile> writer(participant);
  const std::string session_id = "bench-" + std::to_string(stamp_ns);
  std::size_t voxel_count = 0, bytes = 0;
  for (const auto& [key, voxels] : tiles) {
    const std::vector<uint8_t> draco = fusion::encode_tile(voxels, stamp_ns, codec);
    thermolio_msg_MapTile m{};
    m.device_id = dds::borrow(device_id);
    m.session_id = dds::borrow(session_id);
    m.tile_ix = key.ix, m.tile_iy = key.iy, m.tile_iz = key.iz;
    m.stamp_ns = stamp_ns;
    m.revision = 1;
    m.tile_size_m = o.tile_size_m;
    m.voxel_size_m = o.voxel_size_m;
    m.voxel_count = static_cast<uint32_t>(voxels.size());
    m.draco = dds::borrow_sequence<dds_sequence_octet>(std::span(draco));
    writer.write(m, realtime_ns());
    voxel_count += voxels.size();
    bytes += draco.size();
  }
  nlohmann::json j{{"mode", "model"},
                   {"session_id", session_id},
                   {"tiles", tiles.size()},
                   {"voxels", voxel_count},
                   {"tile_bytes", bytes},
                   {"bytes_per_voxel", static_cast<double>(bytes) / static_cast<double>(voxel_count)},
                   {"prepare_s", std::chrono::duration<double>(Clock::now() - t0).count()}};
  std::printf("%s\n", j.dump().c_str());
  std::fflush(stdout);
  while (!g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return nullptr;
}

nlohmann::json run_ddsperf_baseline(uint32_t size_bytes, double seconds, uint32_t domain) {
  DdsperfRun run;
  run.domain_id = domain;
  run.sample_bytes = size_bytes;
  run.seconds = seconds;
  const char* uri = std::getenv("CYCLONEDDS_URI");
  run.cyclonedds_uri = uri ? uri : "";
  const DdsperfResult r = combine(run_ddsperf(run));
  // ddsperf's round trips (already doubled by combine); one way is half of them.
  return {{"mode", "ddsperf"},
          {"size_bytes", size_bytes},
          {"round_trips", r.count},
          {"one_way_p50_us", r.p50_us / 2},
          {"one_way_p99_us", r.p99_us / 2},
          {"one_way_max_us", r.max_us / 2}};
}

}  // namespace
}  // namespace thermolio::bench::view

int main(int argc, char** argv) {
  using namespace thermolio::bench::view;
  CLI::App app{
      "bench_view_publisher: a stand-in rig for tests/bench/view/run.sh (DDS domain from CYCLONEDDS_URI)"};
  std::string device_id = "bench-rig";
  app.add_option("--device-id", device_id, "device_id of the samples")->capture_default_str();
  app.require_subcommand(1);
  StreamOptions stream;
  CLI::App* s = app.add_subcommand("stream", "poses + Mid-70 scans stamped at the write");
  s->add_option("--seconds", stream.seconds, "how long to publish")->capture_default_str();
  s->add_option("--scan-rate-hz", stream.scan_rate_hz, "scans per second")->capture_default_str();
  s->add_option("--pose-rate-hz", stream.pose_rate_hz, "poses per second")->capture_default_str();
  ModelOptions model;
  CLI::App* m = app.add_subcommand("model", "a site model as transient-local map tiles; stays until SIGINT");
  m->add_option("--voxels", model.voxels, "voxels of the model")->capture_default_str();
  uint32_t size_bytes = 40000, domain = 0;
  double ddsperf_seconds = 6;
  CLI::App* d = app.add_subcommand("ddsperf", "Cyclone's ddsperf ping/pong: the DDS one-way baseline");
  d->add_option("--size", size_bytes, "sample bytes (ddsperf 'size')")->capture_default_str();
  d->add_option("--seconds", ddsperf_seconds, "ping seconds (the first is dropped)")->capture_default_str();
  d->add_option("--domain", domain, "DDS domain id of both ddsperf processes")->required();
  CLI11_PARSE(app, argc, argv);
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  try {
    nlohmann::json result;
    if (*d) {
      result = run_ddsperf_baseline(size_bytes, ddsperf_seconds, domain);
    } else {
      thermolio::dds::Participant participant(thermolio::dds::ParticipantConfig{});
      result = *s ? run_stream(participant, device_id, stream) : run_model(participant, device_id, model);
    }
    if (!result.is_null()) std::printf("%s\n", result.dump().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_view_publisher: %s\n", e.what());
    return 1;
  }
}
