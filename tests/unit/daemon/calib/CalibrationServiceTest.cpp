// The calib-* verbs over real DDS on a private loopback domain: thermolio/calibration carries the rig in
// force from the start and after every change (a late subscriber gets the latest), a rig file in several
// rig_yaml parts is joined, refusals keep the revision and publish nothing new, and a capture replies at once
// while other verbs keep being answered, then reports its counts and a registered solver's proposal.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/dds/Reader.hpp"
#include "common/dds/Writer.hpp"
#include "daemon/calib/CalibrationService.hpp"
#include "sim/rig/DefaultRig.hpp"
#include "tests/unit/common/dds/LoopbackDomain.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::daemon {
namespace {

namespace fs = std::filesystem;
using dds::testing::eventually;
using dds::testing::take_valid;

class CalibrationServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    config_.store.rig_path = dir_ / "rig.yaml";
    config_.rig_file_configured = true;
    config_.capture_directory = dir_ / "captures";
  }
  std::unique_ptr<CalibrationService> make(const CaptureSolvers& solvers) {
    auto s = std::make_unique<CalibrationService>(daemon_side_, "rig-a", config_, sim::default_rig(),
                                                  std::nullopt, solvers);
    CalibrationHooks hooks;
    hooks.on_change = [this](const rig::RigCalibration& r) {
      fused_revisions_.push_back(r.calibration.revision);
    };
    hooks.consumers = [] { return nlohmann::json{{"fusion_revision", 42}}; };
    hooks.sensors_running = [] { return true; };
    s->set_hooks(hooks);
    return s;
  }
  // The latest thermolio/calibration sample a new subscriber receives (transient local).
  std::pair<std::string, rig::RigCalibration> latest_published() {
    dds::Reader<thermolio_msg_Calibration> reader(client_side_);
    auto got = take_valid(reader, 1);
    EXPECT_EQ(got.size(), 1u);
    if (got.empty()) return {};
    EXPECT_EQ(dds::view(got[0].sample->device_id), "rig-a");
    return {std::string(dds::view(got[0].sample->version)),
            rig::RigCalibration::from_yaml(std::string(dds::view(got[0].sample->rig_yaml)), "sample")};
  }
  static CommandRequest apply_request(const std::string& yaml, std::size_t part_chars = 4000) {
    CommandRequest r{"calib-apply", {}};
    for (std::size_t at = 0; at < yaml.size(); at += part_chars)
      r.arguments.emplace_back("rig_yaml", yaml.substr(at, part_chars));
    r.arguments.emplace_back("by", "test-client");
    return r;
  }

  thermolio::test::ScratchDir scratch_{"thermolio-calib-service"};
  const fs::path dir_ = scratch_ / "service";  // not there yet: the service creates what it writes
  CalibrationServiceConfig config_;
  dds::Participant daemon_side_{dds::ParticipantConfig{}};
  dds::Participant client_side_{dds::ParticipantConfig{}};
  std::vector<int64_t> fused_revisions_;
};

TEST_F(CalibrationServiceTest, PublishesAtStartAndAfterEveryChange) {
  CaptureSolvers none;
  auto service = make(none);
  {
    const auto [version, rig] = latest_published();
    EXPECT_EQ(version, "r0");
    EXPECT_EQ(rig.calibration.revision, 0);
  }
  rig::RigCalibration next = sim::default_rig();
  next.camera.intrinsics.fx_px = 331.25;
  next.T_cam_lidar.translation().y() -= 0.02;
  // A tabulated response makes the file longer than one command argument: it goes in parts.
  for (int i = 0; i <= 200; ++i) {
    next.camera.radiometry.response_wavelengths_um.push_back(7.0 + 0.04 * i + 1e-9 * i);
    next.camera.radiometry.response_relative.push_back(i == 0 || i == 200 ? 0.0 : 1.0 / 3.0);
  }
  const std::string yaml = next.to_yaml();
  ASSERT_GT(yaml.size(), 4096u);
  const CommandResult applied = service->apply(apply_request(yaml));
  ASSERT_TRUE(applied.ok) << applied.message;
  const nlohmann::json payload = nlohmann::json::parse(applied.payload_json);
  EXPECT_EQ(payload["revision"], 1);
  EXPECT_EQ(payload["replaces_revision"], 0);
  EXPECT_EQ(fused_revisions_, std::vector<int64_t>{1}) << "the fusion is handed the new rig at once";
  {
    const auto [version, rig] = latest_published();
    EXPECT_EQ(version, "r1");
    EXPECT_EQ(rig.calibration.revision, 1);
    EXPECT_EQ(rig.calibration.applied_by, "test-client");
    EXPECT_DOUBLE_EQ(rig.camera.intrinsics.fx_px, 331.25);
    EXPECT_EQ(rig.camera.radiometry.response_relative.size(), 201u);
  }
  const CommandResult shown = service->show({"calib-show", {}});
  ASSERT_TRUE(shown.ok);
  const nlohmann::json show = nlohmann::json::parse(shown.payload_json);
  EXPECT_EQ(show["revision"], 1);
  EXPECT_EQ(show["previous_revision"], 0);
  EXPECT_EQ(show["fusion_revision"], 42);
  EXPECT_EQ(rig::RigCalibration::from_yaml(show["rig_yaml"].get<std::string>(), "show").calibration.revision,
            1);

  const CommandResult back = service->rollback({"calib-rollback", {{"by", "test-client"}}});
  ASSERT_TRUE(back.ok) << back.message;
  const auto [version, rig] = latest_published();
  EXPECT_EQ(version, "r2");
  EXPECT_DOUBLE_EQ(rig.camera.intrinsics.fx_px, sim::default_rig().camera.intrinsics.fx_px);
  EXPECT_EQ(fused_revisions_, (std::vector<int64_t>{1, 2}));
}

// The online refinement's proposals (OnlineRefinementStage -> offer_online): held for calib-accept-online,
// shown by calib-show; accepted, they are a new revision whose provenance is the refinement's summary and
// only T_cam_lidar changes; with `apply` they go in force at once; one for a revision no longer in force is
// dropped; accepting nothing is refused by name.
TEST_F(CalibrationServiceTest, OnlineProposalsAreHeldUntilAcceptedOrAppliedAtOnce) {
  CaptureSolvers none;
  auto service = make(none);
  const CommandResult nothing = service->accept_online({"calib-accept-online", {}});
  EXPECT_FALSE(nothing.ok);
  EXPECT_NE(nothing.message.find("no online proposal"), std::string::npos) << nothing.message;

  Eigen::Isometry3d corrected = sim::default_rig().T_cam_lidar;
  corrected.linear() = Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY()).toRotationMatrix() * corrected.linear();
  service->offer_online({corrected, "online refinement from 6 views", {{"views", 6}}, 0}, false);
  nlohmann::json show = nlohmann::json::parse(service->show({"calib-show", {}}).payload_json);
  EXPECT_EQ(show["revision"], 0) << "held, not applied";
  ASSERT_TRUE(show["online_proposal"].is_object());
  EXPECT_EQ(show["online_proposal"]["summary"], "online refinement from 6 views");
  EXPECT_EQ(show["online_proposal"]["details"]["views"], 6);
  EXPECT_TRUE(fused_revisions_.empty());

  const CommandResult accepted = service->accept_online({"calib-accept-online", {{"by", "inspector"}}});
  ASSERT_TRUE(accepted.ok) << accepted.message;
  const auto [version, rig] = latest_published();
  EXPECT_EQ(version, "r1");
  EXPECT_EQ(rig.calibration.source, "online refinement from 6 views");
  EXPECT_EQ(rig.calibration.applied_by, "inspector");
  EXPECT_TRUE(rig.T_cam_lidar.isApprox(corrected, 1e-9));
  EXPECT_TRUE(rig.T_imu_lidar.isApprox(sim::default_rig().T_imu_lidar, 1e-12));
  EXPECT_DOUBLE_EQ(rig.camera.intrinsics.fx_px, sim::default_rig().camera.intrinsics.fx_px);
  EXPECT_EQ(fused_revisions_, std::vector<int64_t>{1});
  show = nlohmann::json::parse(service->show({"calib-show", {}}).payload_json);
  EXPECT_TRUE(show["online_proposal"].is_null()) << "an accepted proposal is no longer held";
  EXPECT_FALSE(service->accept_online({"calib-accept-online", {}}).ok) << "accepted once only";

  // A proposal computed against revision 0 arrives after revision 1 went in force: dropped.
  service->offer_online({sim::default_rig().T_cam_lidar, "stale", {}, 0}, true);
  show = nlohmann::json::parse(service->show({"calib-show", {}}).payload_json);
  EXPECT_EQ(show["revision"], 1);
  EXPECT_TRUE(show["online_proposal"].is_null());

  // calibration.online.mode apply: in force at once, by the refinement; calib-rollback undoes it.
  service->offer_online({sim::default_rig().T_cam_lidar, "online refinement, back", {}, 1}, true);
  {
    const auto [v2, r2] = latest_published();
    EXPECT_EQ(v2, "r2");
    EXPECT_EQ(r2.calibration.applied_by, "calibration.online");
    EXPECT_TRUE(r2.T_cam_lidar.isApprox(sim::default_rig().T_cam_lidar, 1e-9));
  }
  ASSERT_TRUE(service->rollback({"calib-rollback", {{"by", "inspector"}}}).ok);
  const auto [v3, r3] = latest_published();
  EXPECT_EQ(v3, "r3");
  EXPECT_TRUE(r3.T_cam_lidar.isApprox(corrected, 1e-9)) << "the rollback brings the accepted one back";
}

TEST_F(CalibrationServiceTest, RefusedRigsKeepTheRevisionAndPublishNothing) {
  CaptureSolvers none;
  auto service = make(none);
  ASSERT_TRUE(service->apply(apply_request(sim::default_rig().to_yaml())).ok);
  rig::RigCalibration other_size = sim::default_rig();
  other_size.camera.intrinsics.width_px = 320;
  for (const auto& [request, expected] : std::vector<std::pair<CommandRequest, std::string>>{
           {apply_request("version: \"1\"\nlidar: {model: [avia"), "rig_yaml"},
           {apply_request(sim::default_rig().to_yaml() + "extra_key: 1\n"), "extra_key"},
           {apply_request(other_size.to_yaml()), "320 x 512"},
           {CommandRequest{"calib-apply", {{"by", "x"}}}, "needs rig_yaml"},
           {apply_request(std::string(64 * 4000 + 10, '#')), "parts"},
       }) {
    const CommandResult r = service->apply(request);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find(expected), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("revision 1 stays in force"), std::string::npos) << r.message;
  }
  EXPECT_EQ(fused_revisions_, std::vector<int64_t>{1});
  EXPECT_EQ(latest_published().first, "r1");
  EXPECT_EQ(rig::RigCalibration::load_file(config_.store.rig_path.string()).calibration.revision, 1);
}

TEST_F(CalibrationServiceTest, CaptureArgumentsAreCheckedAndNeedTheRawTopics) {
  CaptureSolvers none;
  auto service = make(none);
  auto capture = [&](const std::string& procedure, const std::string& duration) {
    return service->capture({"calib-capture", {{"procedure", procedure}, {"duration_s", duration}}});
  };
  EXPECT_NE(capture("extrinsic", "5").message.find("raw.publish"), std::string::npos);
  config_.raw_published = true;
  service = make(none);
  EXPECT_NE(capture("thermal", "5").message.find("procedure must be"), std::string::npos);
  for (const std::string& bad :
       std::vector<std::string>{"", "abc", "5s", "-1", "0", "1e9", "nan", "inf", std::string(5000, '9')}) {
    const CommandResult r = capture("extrinsic", bad);
    EXPECT_FALSE(r.ok) << bad;
    EXPECT_NE(r.message.find("duration_s must be a number"), std::string::npos) << r.message;
  }
  EXPECT_FALSE(service->capture_status({"calib-capture-status", {}}).ok) << "no capture yet";
}

TEST_F(CalibrationServiceTest, CaptureRepliesAtOnceAndASolverProposesARig) {
  config_.raw_published = true;
  CaptureSolvers solvers;
  std::atomic<int> solved{0};
  solvers.add("intrinsic", [&](const fs::path& mcap, const rig::RigCalibration& in_force) {
    EXPECT_TRUE(fs::exists(mcap));
    CaptureSolution s;
    s.ok = true;
    s.verdict = "test solver";
    s.result_json = R"({"fx_px": 330.0})";
    rig::RigCalibration proposed = in_force;
    proposed.camera.intrinsics.fx_px = 330.0;
    s.proposed_rig = proposed;
    ++solved;
    return s;
  });
  EXPECT_THROW(
      solvers.add("lens", [](const fs::path&, const rig::RigCalibration&) { return CaptureSolution{}; }),
      std::invalid_argument);
  auto service = make(solvers);
  dds::Writer<thermolio_msg_RawThermalFrame> thermal(daemon_side_);
  const CommandResult started =
      service->capture({"calib-capture", {{"procedure", "intrinsic"}, {"duration_s", "2.5"}}});
  ASSERT_TRUE(started.ok) << started.message;
  EXPECT_EQ(nlohmann::json::parse(started.payload_json)["state"], "recording");
  // While it records, the other verbs answer, and a second capture is refused.
  EXPECT_TRUE(service->show({"calib-show", {}}).ok);
  const CommandResult second =
      service->capture({"calib-capture", {{"procedure", "intrinsic"}, {"duration_s", "1"}}});
  EXPECT_FALSE(second.ok);
  EXPECT_NE(second.message.find("still recording"), std::string::npos) << second.message;
  ASSERT_TRUE(eventually([&] { return thermal.matched_readers() >= 1; }));
  const std::string device = "rig-a", format = "Mono16";
  std::vector<uint16_t> pixels(640 * 512, 5000);
  for (int i = 0; i < 5; ++i) {
    thermolio_msg_RawThermalFrame f{};
    f.device_id = dds::borrow(device);
    f.stamp_ns = 1'766'000'000'000'000'000 + i * 20'000'000;
    f.width = 640;
    f.height = 512;
    f.pixel_format = dds::borrow(format);
    f.pixels = dds::borrow_sequence<dds_sequence_uint16>(std::span(pixels));
    thermal.write(f, f.stamp_ns);
  }
  nlohmann::json status;
  ASSERT_TRUE(eventually(
      [&] {
        status = nlohmann::json::parse(service->capture_status({"calib-capture-status", {}}).payload_json);
        return status["state"] == "done" || status["state"] == "failed";
      },
      std::chrono::seconds(20)));
  EXPECT_EQ(status["state"], "done") << status.dump();
  EXPECT_EQ(status["counts"]["raw/thermal"], 5);
  EXPECT_EQ(status["counts"]["raw/lidar"], 0);
  EXPECT_EQ(status["first_stamp_ns"], 1'766'000'000'000'000'000);
  EXPECT_TRUE(fs::exists(status["file"].get<std::string>()));
  EXPECT_EQ(solved.load(), 1);
  ASSERT_TRUE(status["solution"].is_object());
  EXPECT_EQ(status["solution"]["ok"], true);
  EXPECT_EQ(status["solution"]["result"]["fx_px"], 330.0);
  const rig::RigCalibration proposed =
      rig::RigCalibration::from_yaml(status["solution"]["proposed_rig_yaml"].get<std::string>(), "proposed");
  EXPECT_DOUBLE_EQ(proposed.camera.intrinsics.fx_px, 330.0);
  EXPECT_EQ(service->in_force().calibration.revision, 0) << "a proposal is never applied by itself";

  // An extrinsic capture without LiDAR data fails with a verdict.
  ASSERT_TRUE(service->capture({"calib-capture", {{"procedure", "extrinsic"}, {"duration_s", "0.3"}}}).ok);
  ASSERT_TRUE(eventually(
      [&] {
        status = nlohmann::json::parse(service->capture_status({"calib-capture-status", {}}).payload_json);
        return status["state"] == "done" || status["state"] == "failed";
      },
      std::chrono::seconds(20)));
  EXPECT_EQ(status["state"], "failed");
  EXPECT_NE(status["error"].get<std::string>().find("no raw/lidar"), std::string::npos) << status.dump();
}

}  // namespace
}  // namespace thermolio::daemon
