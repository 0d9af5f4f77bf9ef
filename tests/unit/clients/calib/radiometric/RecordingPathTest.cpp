// The radiometric calibration from a recording (thermolio-calib radiometric --recording): thermolio-sim's
// blackbody mode recorded in-process by sim::record_run (raw/thermal into an MCAP beside the LiDAR and IMU,
// the controller's schedule in the truth folder), cut into set points by that schedule, and the same
// set-point analysis as the other inputs. Scored against the imager's truth: the camera's true response and
// K, B (sim::ThermalImager::truth_model / ideal_dn), independent of the recording path.
//
// A short series keeps it fast: a source with a 0.5 s time constant held 10 s per set point, frames at 2 Hz
// (the settle test's window shrinks to 2 s); 640x512 frames, the ROI still averages ~180 000 pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "clients/calib/radiometric/RecordingInput.hpp"
#include "common/calib/radiometric/BlackbodyMeasurement.hpp"
#include "common/calib/radiometric/LinearBandFit.hpp"
#include "common/calib/radiometric/TruthComparison.hpp"
#include "common/rig/RigCalibration.hpp"
#include "sim/app/BlackbodySchedule.hpp"
#include "sim/app/SimRuns.hpp"
#include "sim/app/SimulatedSensors.hpp"
#include "sim/thermal/PixelRays.hpp"

namespace thermolio::calib_cli {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path dir;
  explicit TempDir(const std::string& name) : dir(fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~TempDir() { fs::remove_all(dir); }
};

sim::SimOptions blackbody_run(const fs::path& dir) {
  sim::SimOptions o;
  o.record_path = (dir / "blackbody.mcap").string();
  o.world.trajectory = "hold";
  o.lidar_model = "mid70";  // the lightest LiDAR: the test is about the camera
  o.thermal_frame_rate_hz = 2.0;
  o.seed = 3;
  o.blackbody.set_points_c = {30, 34, 38, 42, 46, 50};
  o.blackbody.dwell_s = 10.0;
  o.blackbody.time_constant_s = 0.5;
  o.duration_s = sim::blackbody_schedule_end_s(o.blackbody);
  return o;
}

calib::BlackbodyMeasurementConfig short_series_config() {
  calib::BlackbodyMeasurementConfig c;
  c.settle.window_s = 3.0;
  c.settle.min_settled_frames = 5;
  return c;
}

TEST(BlackbodySchedule, SetPointListsAndTheCsvReadBack) {
  EXPECT_EQ(sim::parse_blackbody_set_points("30:2:50").size(), 11u);
  EXPECT_EQ(sim::parse_blackbody_set_points("-10:40:70,25"), (std::vector<double>{-10, 30, 70, 25}));
  for (const char* bad : {"", "30:0:50", "50:2:30", "x", "1:2", "0:1e-6:1"})
    EXPECT_THROW(sim::parse_blackbody_set_points(bad), std::invalid_argument) << bad;
  sim::BlackbodyOptions b;
  b.set_points_c = {30, 40};
  b.dwell_s = 7.5;
  EXPECT_EQ(sim::blackbody_set_point_at(b, -1.0), 30.0);
  EXPECT_EQ(sim::blackbody_set_point_at(b, 7.49), 30.0);
  EXPECT_EQ(sim::blackbody_set_point_at(b, 7.5), 40.0);
  EXPECT_EQ(sim::blackbody_set_point_at(b, 100.0), 40.0);

  TempDir t("thermolio_bb_schedule");
  const fs::path csv = t.dir / "schedule.csv";
  std::ofstream(csv) << sim::blackbody_schedule_csv(b, 1'000'000'000'000);
  const auto windows = read_schedule(csv.string());
  ASSERT_EQ(windows.size(), 2u);
  EXPECT_EQ(windows[1].start_s, 7.5);
  EXPECT_EQ(windows[1].end_s, 15.0);
  EXPECT_EQ(windows[1].temperature_c, 40.0);
  EXPECT_EQ(*windows[1].start_utc_ns, 1'000'000'000'000 + 7'500'000'000);
  EXPECT_EQ(*windows[1].end_utc_ns, 1'000'000'000'000 + 15'000'000'000);
}

TEST(BlackbodySchedule, BadSchedulesNameTheLine) {
  TempDir t("thermolio_bb_bad_schedule");
  const auto refused = [&](const std::string& text, const std::string& why) {
    const fs::path csv = t.dir / "s.csv";
    std::ofstream(csv) << text;
    try {
      read_schedule(csv.string());
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  refused("", "empty");
  refused("file,temperature_c\na.png,30\n", "line 1");
  refused("start_s,end_s,temperature_c\n", "no set point");
  refused("start_s,end_s,temperature_c\n0,10,30\n5,20,40\n", "line 3");
  refused("start_s,end_s,temperature_c\n0,10,30\n10,5,40\n", "line 3: end_s");
  refused("start_s,end_s,temperature_c\n0,10,hot\n", "'hot'");
  refused("start_s,end_s,temperature_c,start_utc_ns,end_utc_ns\n0,10,30,100\n", "columns");
  EXPECT_THROW(read_schedule((t.dir / "missing.csv").string()), std::invalid_argument);
}

TEST(RecordingPath, BlackbodyRecordingCalibratesAgainstTheImagersTruth) {
  TempDir t("thermolio_bb_recording");
  const sim::SimOptions o = blackbody_run(t.dir);
  const sim::RecordReport report = sim::record_run(o);
  EXPECT_EQ(report.thermal_frames, 120u);
  EXPECT_GT(report.lidar_packets, 1000u);  // the LiDAR goes on in the scene

  // The schedule the controller followed, as an operator would have it.
  const std::string truth = o.record_path + ".truth";
  const auto schedule = read_schedule(truth + "/blackbody-schedule.csv");
  ASSERT_EQ(schedule.size(), 6u);
  EXPECT_EQ(schedule[2].temperature_c, 38.0);
  EXPECT_EQ(schedule[2].start_s, 20.0);

  const std::vector<double> validation{38, 46};
  calib::BlackbodyMeasurement measurement(short_series_config());
  RecordingInputConfig input;
  input.bin_s = 0.5;
  std::size_t windows_seen = 0;
  const RecordingInputSummary summary =
      read_recording_set_points(o.record_path, schedule, input, [&](calib::SetPointCapture c, const ScheduleWindow& w) {
        EXPECT_EQ(c.frames.size(), 20u) << w.temperature_c;  // 10 s at 2 Hz, one frame per 0.5 s bin
        c.validation = std::find(validation.begin(), validation.end(), w.temperature_c) != validation.end();
        measurement.add(std::move(c));
        ++windows_seen;
      });
  EXPECT_EQ(windows_seen, 6u);
  EXPECT_TRUE(summary.absolute);
  EXPECT_EQ(summary.frames_used, 120u);
  EXPECT_EQ(summary.malformed, 0u);
  EXPECT_TRUE(summary.truncated.empty()) << summary.truncated;
  const calib::BlackbodySource source{o.blackbody.source_emissivity, o.blackbody.ambient_temperature_c};
  const calib::BlackbodyMeasurementResult r = measurement.finish(source);
  ASSERT_TRUE(r.all_settled) << r.verdict;
  EXPECT_GE(r.roi.roi_fraction_of_source, 0.8);

  // The truth: the imager of this run (the camera's true response, K and B), built apart from the recording.
  const sim::ThermalImager imager(sim::imager_config(o, sim::simulated_thermal_camera_intrinsics()));
  for (const calib::SetPointMeasurement& m : r.set_points) {
    // The first frames after each step are rejected (the source is still on its way).
    EXPECT_GE(m.frames - m.settled_frames, 8u) << m.reference_temperature_c;
    // The settled mean is the source at its set point, as the truth renders it (within 10 mK).
    const double ideal = imager.ideal_dn({m.reference_temperature_c, source.emissivity, source.ambient_temperature_c});
    EXPECT_NEAR(m.mean_dn, ideal, 0.01 * m.dn_per_kelvin) << m.reference_temperature_c;
  }
  const calib::LinearBandFit fit = calib::fit_linear_band(r.samples(), source, radiometry::RadiometricParameters{});
  EXPECT_EQ(fit.evaluation.validation_count, 2u);
  EXPECT_LE(fit.evaluation.max_abs_error_validation_c, 0.1);
  const auto truth_dn = [&](double temperature) { return imager.truth_model().dn_from_temperature_c(temperature); };
  const calib::TruthComparison inside = calib::compare_with_truth(fit.parameters, truth_dn, 30, 50, 0.5, "");
  EXPECT_LE(inside.max_abs_error_c, 0.1);

  // K and B against the noise-free fit of the same band to the truth's own DN at the set points.
  std::vector<calib::CalibrationSample> ideal;
  for (const auto& s : r.samples())
    ideal.push_back({s.temperature_c, imager.ideal_dn({s.temperature_c, source.emissivity, source.ambient_temperature_c}),
                     s.validation});
  const calib::LinearBandFit reference = calib::fit_linear_band(ideal, source, radiometry::RadiometricParameters{});
  EXPECT_NEAR(fit.parameters.gain_k, reference.parameters.gain_k, 1e-3 * reference.parameters.gain_k);
  EXPECT_NEAR(fit.parameters.offset_b, reference.parameters.offset_b, 2.0);
  std::printf("  recording: K %.3f (noise-free %.3f), B %.2f (%.2f); validation max |dT| %.4f C, against the truth "
              "over 30..50 C %.4f C\n",
              fit.parameters.gain_k, reference.parameters.gain_k, fit.parameters.offset_b, reference.parameters.offset_b,
              fit.evaluation.max_abs_error_validation_c, inside.max_abs_error_c);

  // The same windows placed from the recording's start (no UTC columns) find the same frames.
  RecordingInputConfig relative = input;
  relative.relative = true;
  std::size_t relative_frames = 0;
  const auto rs = read_recording_set_points(o.record_path, schedule, relative,
                                            [&](calib::SetPointCapture c, const ScheduleWindow&) {
                                              relative_frames += c.frames.size();
                                            });
  EXPECT_FALSE(rs.absolute);
  EXPECT_EQ(rs.origin_ns, summary.origin_ns);
  EXPECT_EQ(relative_frames, 120u);

  // The schedule 5 s later: its last window runs past the recording's end and is skipped as partial.
  std::vector<ScheduleWindow> shifted = schedule;
  for (auto& w : shifted) *w.start_utc_ns += 5'000'000'000, *w.end_utc_ns += 5'000'000'000;
  std::vector<double> delivered;
  const auto ss = read_recording_set_points(o.record_path, shifted, input, [&](calib::SetPointCapture c, const ScheduleWindow& w) {
    EXPECT_EQ(c.frames.size(), 20u) << w.temperature_c;
    delivered.push_back(w.temperature_c);
  });
  EXPECT_EQ(delivered, (std::vector<double>{30, 34, 38, 42, 46}));
  ASSERT_EQ(ss.windows.size(), 6u);
  EXPECT_TRUE(ss.windows[5].partial);
  EXPECT_EQ(ss.windows[5].frames, 10u);  // 55 .. 60 s recorded
  EXPECT_FALSE(ss.windows[0].partial);

  // A schedule that does not meet the recording: refused with both time spans.
  std::vector<ScheduleWindow> later = schedule;
  for (auto& w : later) *w.start_utc_ns += 3'600'000'000'000, *w.end_utc_ns += 3'600'000'000'000;
  try {
    read_recording_set_points(o.record_path, later, input, [](calib::SetPointCapture, const ScheduleWindow&) {});
    ADD_FAILURE() << "a schedule an hour later was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("inside a window"), std::string::npos) << e.what();
  }
}

TEST(RecordingPath, ARecordingWithoutThermalFramesIsRefused) {
  TempDir t("thermolio_bb_no_camera");
  sim::SimOptions o = blackbody_run(t.dir);
  o.thermal_frame_rate_hz = 0;  // no camera
  o.blackbody = {};
  o.duration_s = 1.0;
  sim::record_run(o);
  const std::vector<ScheduleWindow> schedule{{0.0, 1.0, 30.0, std::nullopt, std::nullopt}};
  try {
    read_recording_set_points(o.record_path, schedule, {}, [](calib::SetPointCapture, const ScheduleWindow&) {});
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("raw/thermal"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_recording_set_points((t.dir / "none.mcap").string(), schedule, {},
                                         [](calib::SetPointCapture, const ScheduleWindow&) {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::calib_cli
