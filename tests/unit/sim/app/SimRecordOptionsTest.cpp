// The simulator's options for LIO benchmarks, each against what it must do to the recording:
//  - --lidar-packet-loss: the fraction lost is within binomial bounds, the same packets for the same seed,
//    other packets for another; a recording holds exactly the packets not lost, the others byte for byte;
//  - --imu external (a Mid-70): raw/imu at 200 Hz whose gyro and accelerometer are the truth trajectory's
//    angular velocity and specific force at the body origin (the residual is the noise model's bias and
//    white noise, not a time shift or a lever arm);
//  - --thermal-rate-hz 0: no raw/thermal at all;
//  - start_hold_s: the truth trajectory.tum is exactly still over the hold.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "common/dds/Cdr.hpp"
#include "common/dds/Message.hpp"
#include "common/mcap/McapReader.hpp"
#include "sim/app/LivoxSetup.hpp"
#include "sim/app/SimOptions.hpp"
#include "sim/app/SimRuns.hpp"
#include "sim/app/SimulatedWorld.hpp"
#include "sim/livox/PacketLoss.hpp"
#include "sim/sensors/ImuNoiseModel.hpp"
#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::sim {
namespace {

// A scene or trajectory file beside these tests.
std::string options_test_file(const std::string& name) {
  return thermolio::test::source_path("tests/unit/sim/app/" + name);
}

TEST(PacketLoss, FractionWithinBinomialBoundsAndDeterministic) {
  const std::uint64_t n = 200000;
  for (const double p : {0.05, 0.3}) {
    const PacketLoss a(p, 17), b(p, 17), c(p, 18);
    std::uint64_t lost = 0, same = 0, agree_other_seed = 0;
    for (std::uint64_t i = 0; i < n; ++i) {
      lost += a.lost(i);
      same += a.lost(i) == b.lost(i);
      agree_other_seed += a.lost(i) == c.lost(i);
    }
    // Binomial(n, p): 5 standard deviations (a false alarm ~ 1 in 1.7 million).
    const double sigma = std::sqrt(double(n) * p * (1 - p));
    EXPECT_NEAR(double(lost), double(n) * p, 5 * sigma) << "p = " << p;
    EXPECT_EQ(same, n);
    // Another seed loses other packets: independent draws agree with probability p^2 + (1-p)^2.
    const double agree = p * p + (1 - p) * (1 - p);
    EXPECT_NEAR(double(agree_other_seed), double(n) * agree, 5 * std::sqrt(double(n) * agree * (1 - agree)));
    // No clustering in the index: runs of consecutive losses are as long as independent draws make them.
    std::uint64_t pairs = 0;
    for (std::uint64_t i = 0; i + 1 < n; ++i) pairs += a.lost(i) && a.lost(i + 1);
    EXPECT_NEAR(double(pairs), double(n) * p * p, 6 * std::sqrt(double(n) * p * p));
  }
  const PacketLoss none(0.0, 1), all(1.0, 1);
  for (std::uint64_t i = 0; i < 1000; ++i) {
    EXPECT_FALSE(none.lost(i));
    EXPECT_TRUE(all.lost(i));
  }
  EXPECT_THROW(PacketLoss(-0.1, 1), std::invalid_argument);
  EXPECT_THROW(PacketLoss(1.5, 1), std::invalid_argument);
  EXPECT_THROW(PacketLoss(NAN, 1), std::invalid_argument);
}

struct Recording {
  std::map<std::string, std::vector<std::vector<uint8_t>>> messages;  // topic -> CDR bodies in order
  RecordReport report;
  std::string path;
};

Recording record(SimOptions o, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "sim-record-options";
  std::filesystem::create_directories(dir);
  o.record_path = (dir / (name + ".mcap")).string();
  Recording r;
  r.path = o.record_path;
  r.report = record_run(o);
  const mcap::McapReader reader(o.record_path);
  EXPECT_TRUE(reader.status().complete());
  auto cursor = reader.messages();
  while (const mcap::MessageView* m = cursor.next()) {
    const auto* bytes = reinterpret_cast<const uint8_t*>(m->data.data());
    r.messages[reader.channels().at(m->channel_id).topic].emplace_back(bytes, bytes + m->data.size());
  }
  return r;
}

SimOptions wall_options() {
  SimOptions o;
  o.world.scene = options_test_file("wall.yaml");
  o.world.trajectory = options_test_file("start-hold-walk.yaml");
  o.duration_s = 1.0;
  o.thermal_frame_rate_hz = 0.0;
  o.seed = 3;
  return o;
}

TEST(SimRecordOptions, PacketLossDropsThatFractionAndLeavesTheRestAlone) {
  SimOptions o = wall_options();
  o.duration_s = 2.0;
  const Recording full = record(o, "loss-none");
  o.lidar_packet_loss = 0.05;
  const Recording lossy = record(o, "loss-5");
  const auto& all = full.messages.at("thermolio/raw/lidar");
  const auto& kept = lossy.messages.at("thermolio/raw/lidar");
  ASSERT_EQ(all.size(), 5000u);  // 2 s of an Avia: 240 000 shots/s in 96-shot packets
  EXPECT_EQ(lossy.report.lidar_packets, kept.size());
  EXPECT_EQ(lossy.report.lidar_packets + lossy.report.lidar_packets_lost, all.size());
  const double sigma = std::sqrt(5000 * 0.05 * 0.95);
  EXPECT_NEAR(double(lossy.report.lidar_packets_lost), 250.0, 5 * sigma);
  // Exactly the packets PacketLoss names are missing; the kept ones are byte for byte the full run's, in order.
  const PacketLoss loss(0.05, livox_setup(o).emulator.packet_loss_seed);
  std::size_t k = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (loss.lost(i)) continue;
    ASSERT_LT(k, kept.size());
    ASSERT_EQ(kept[k], all[i]) << "packet " << i;
    ++k;
  }
  EXPECT_EQ(k, kept.size());
  // The IMU and the truth are untouched.
  EXPECT_EQ(lossy.messages.at("thermolio/raw/imu"), full.messages.at("thermolio/raw/imu"));
  // Same seed, same losses.
  const Recording again = record(o, "loss-5-again");
  EXPECT_EQ(again.messages.at("thermolio/raw/lidar"), kept);
}

TEST(SimRecordOptions, NoCameraAtRateZero) {
  const Recording r = record(wall_options(), "no-camera");
  EXPECT_EQ(r.messages.count("thermolio/raw/thermal"), 0u);
  EXPECT_EQ(r.report.thermal_frames, 0u);
  EXPECT_EQ(r.messages.at("thermolio/raw/imu").size(), 200u);
  EXPECT_GT(r.messages.at("thermolio/raw/lidar").size(), 2000u);
}

TEST(SimRecordOptions, ImuModesFollowTheModel) {
  SimOptions o = wall_options();
  o.lidar_model = "mid70";
  EXPECT_EQ(livox_setup(o).imu, ImuMode::kExternal);  // auto: the Mid-70 has none of its own
  o.live = true;
  EXPECT_EQ(livox_setup(o).imu, ImuMode::kNone);  // live auto: no external IMU unless asked for
  o.imu = "external";
  EXPECT_EQ(livox_setup(o).imu, ImuMode::kExternal);  // live: a flight controller's MAVLink stream
  o.live = false;
  o.imu = "builtin";
  EXPECT_THROW(livox_setup(o), std::invalid_argument);
  o.lidar_model = "avia";
  o.imu = "auto";
  EXPECT_EQ(livox_setup(o).imu, ImuMode::kBuiltin);
  o.imu = "none";
  const Recording r = record(o, "avia-no-imu");
  EXPECT_EQ(r.messages.count("thermolio/raw/imu"), 0u);
}

// One 3-vector of the truth and of the measurement per sample, residual statistics per axis.
struct Residuals {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  int n = 0;
  void add(const Eigen::Vector3d& d) {
    sum += d;
    sum2 += d.cwiseProduct(d);
    ++n;
  }
  Eigen::Vector3d mean() const { return sum / n; }
  Eigen::Vector3d sigma() const { return (sum2 / n - mean().cwiseProduct(mean())).cwiseSqrt(); }
};

TEST(SimRecordOptions, ExternalImuMeasuresTheTruthTrajectoryAtTheBodyOrigin) {
  SimOptions o = wall_options();
  o.lidar_model = "mid70";
  o.duration_s = 6.0;  // the 2 s hold and 4 s of swinging walk
  const Recording r = record(o, "mid70-external-imu");
  const auto& imu = r.messages.at("thermolio/raw/imu");
  ASSERT_EQ(imu.size(), 1200u);  // 200 Hz
  EXPECT_EQ(r.report.imu_samples, 1200u);
  const SimulatedWorld world(o.world, simulated_rig(o));
  const int64_t epoch_ns = record_epoch_ns(world);
  const ImuNoiseModelConfig noise;  // the model the simulator uses
  const double gyro_white = noise.gyro_noise_density_deg_s_per_sqrt_hz * M_PI / 180 * std::sqrt(200.0);
  const double accel_white = noise.accel_noise_density_ug_per_sqrt_hz * 1e-6 * 9.80665 * std::sqrt(200.0);
  Residuals gyro, accel, accel_at_lidar;
  double max_rate = 0;
  const Eigen::Vector3d lidar_offset = world.rig().T_imu_lidar.translation();
  for (std::size_t i = 0; i < imu.size(); ++i) {
    const auto m = dds::decode_cdr<thermolio_msg_RawImu>(imu[i], "raw/imu #" + std::to_string(i));
    EXPECT_EQ(m->stamp_ns, epoch_ns + std::llround(double(i) / 200.0 * 1e9));
    const double t = double(m->stamp_ns - epoch_ns) * 1e-9;
    const TrajectorySample truth = world.trajectory().at(t);
    const Eigen::Vector3d w(m->angular_velocity_rad_s.x, m->angular_velocity_rad_s.y, m->angular_velocity_rad_s.z);
    const Eigen::Vector3d f = 9.80665 * Eigen::Vector3d(m->linear_acceleration_g.x, m->linear_acceleration_g.y,
                                                        m->linear_acceleration_g.z);
    gyro.add(w - truth.angular_velocity_body_rad_s);
    accel.add(f - truth.specific_force_body_m_s2);
    accel_at_lidar.add(f - motion_of_point(truth, lidar_offset).specific_force_body_m_s2);
    max_rate = std::max(max_rate, truth.angular_velocity_body_rad_s.norm());
  }
  ASSERT_GT(max_rate, 0.5);  // it does turn (> 29 deg/s): a time shift or lever arm would show
  // What is left is white noise (sigma as configured, +-10 % over 1200 draws with room for the bias walk) on
  // top of a constant turn-on bias (3 sigma of the model's).
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(gyro.sigma()[a], gyro_white, 0.12 * gyro_white) << "gyro axis " << a;
    EXPECT_NEAR(accel.sigma()[a], accel_white, 0.12 * accel_white) << "accel axis " << a;
    EXPECT_LT(std::abs(gyro.mean()[a]), 3 * noise.gyro_turn_on_bias_sigma_deg_s * M_PI / 180);
    EXPECT_LT(std::abs(accel.mean()[a]), 3 * noise.accel_turn_on_bias_sigma_mg * 1e-3 * 9.80665);
  }
  // Sampled at the body origin, not at the LiDAR: the LiDAR's accelerations fit worse.
  EXPECT_GT(accel_at_lidar.sigma().norm(), accel.sigma().norm());
}

TEST(SimRecordOptions, TruthIsStillOverTheStartHold) {
  SimOptions o = wall_options();
  o.duration_s = 3.0;
  const Recording r = record(o, "start-hold");
  std::ifstream tum(r.path + ".truth/trajectory.tum");
  ASSERT_TRUE(tum);
  std::string line, first;
  int still = 0, moved_after = 0, after = 0, rows = 0;
  double t0 = -1;
  while (std::getline(tum, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    double t = 0;
    in >> t;
    const std::string pose = line.substr(line.find(' ') + 1);
    if (t0 < 0) {
      t0 = t;
      first = pose;
    }
    ++rows;
    if (t - t0 <= 2.0) {
      still += pose == first;
    } else if (t - t0 > 2.25) {
      ++after;
      moved_after += pose != first;
    }
  }
  EXPECT_EQ(rows, 600);
  EXPECT_EQ(still, 401);  // t = 0 .. 2.0 s at 200 Hz: every pose the same to the last printed digit
  EXPECT_GT(after, 140);
  EXPECT_EQ(moved_after, after);  // and from 0.25 s after it, every pose differs from the start
}

}  // namespace
}  // namespace thermolio::sim
