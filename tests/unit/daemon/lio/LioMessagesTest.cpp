// The LIO results in the IDL's shapes: the Pose's covariance row-major (a non-symmetric matrix shows a
// transposition), the quaternion in the IDL's w x y z order, the status enum 1:1, and the Cloud's columns,
// which decode through the codec to what the estimator produced.
#include <gtest/gtest.h>

#include <cmath>

#include "common/codec/ThermalCloudCodec.hpp"
#include "daemon/lio/LioMessages.hpp"

namespace thermolio::daemon {
namespace {

TEST(LioMessages, StatusMapsOneToOneOntoTheIdl) {
  EXPECT_EQ(to_message(lio::LioStatus::NotStarted), thermolio_msg_LIO_NOT_STARTED);
  EXPECT_EQ(to_message(lio::LioStatus::Initialising), thermolio_msg_LIO_INITIALISING);
  EXPECT_EQ(to_message(lio::LioStatus::Tracking), thermolio_msg_LIO_TRACKING);
  EXPECT_EQ(to_message(lio::LioStatus::Degenerate), thermolio_msg_LIO_DEGENERATE);
  EXPECT_EQ(to_message(lio::LioStatus::Diverged), thermolio_msg_LIO_DIVERGED);
}

TEST(LioMessages, PoseCarriesTheStateWithARowMajorCovariance) {
  lio::LioState s;
  s.stamp_ns = 1'796'000'000'123'456'789;
  s.R_world_body = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  s.p_world_body_m = {1.5, -2.25, 0.125};
  s.v_world_m_s = {0.5, 0.25, -0.125};
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) s.covariance_rot_pos(r, c) = 10 * r + c;  // not symmetric on purpose
  s.status = lio::LioStatus::Degenerate;
  s.stationary = true;
  const std::string device = "rig-1", frame = "world";
  const thermolio_msg_Pose m = pose_message(s, device, frame, 42);
  EXPECT_STREQ(m.device_id, "rig-1");
  EXPECT_STREQ(m.frame_id, "world");
  EXPECT_EQ(m.stamp_ns, s.stamp_ns);
  EXPECT_EQ(m.sequence_number, 42u);
  EXPECT_EQ(m.position_m.x, 1.5);
  EXPECT_EQ(m.position_m.y, -2.25);
  EXPECT_EQ(m.position_m.z, 0.125);
  EXPECT_EQ(m.velocity_m_s.z, -0.125);
  EXPECT_DOUBLE_EQ(m.orientation.w, s.R_world_body.w());
  EXPECT_DOUBLE_EQ(m.orientation.x, s.R_world_body.x());
  EXPECT_DOUBLE_EQ(m.orientation.y, s.R_world_body.y());
  EXPECT_DOUBLE_EQ(m.orientation.z, s.R_world_body.z());
  EXPECT_EQ(m.covariance[1], 1.0);    // row 0, column 1
  EXPECT_EQ(m.covariance[6], 10.0);   // row 1, column 0
  EXPECT_EQ(m.covariance[35], 55.0);
  EXPECT_EQ(m.status, thermolio_msg_LIO_DEGENERATE);
  EXPECT_TRUE(m.stationary);
}

TEST(LioMessages, CloudDecodesToTheScanWithinTheCodecPrecision) {
  lio::ScanResult r;
  r.state.stamp_ns = 5;
  for (int i = 0; i < 500; ++i) {
    r.world_points_m.emplace_back(0.01f * i, std::sin(0.1f * i), 2.0f);
    r.intensity.push_back(float(i % 256));
    r.point_time_s.push_back(-0.1f + 0.0002f * i);
  }
  r.world_points_m[7] = Eigen::Vector3f(NAN, 0, 0);  // left out
  const codec::ThermalCloud cloud = cloud_of(r);
  ASSERT_EQ(cloud.size(), 499u);
  EXPECT_FALSE(cloud.has_temperature());
  codec::EncodeOptions o;
  o.keep_order = true;
  const codec::ThermalCloud back = codec::decode(codec::encode(cloud, o).bytes);
  ASSERT_EQ(back.size(), 499u);
  ASSERT_TRUE(back.has_intensity() && back.has_time());
  for (std::size_t i = 0; i < back.size(); ++i) {
    const std::size_t src = i < 7 ? i : i + 1;  // index in the scan
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(back.position_m[i][a], r.world_points_m[src][a], 0.0021) << i;
    EXPECT_NEAR(back.intensity[i], r.intensity[src], 1.01) << i;
    EXPECT_NEAR(back.time_s[i], r.point_time_s[src], 1.01e-6) << i;
  }
}

TEST(LioMessages, TransformIsBodyToWorld) {
  lio::LioState s;
  s.R_world_body = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  s.p_world_body_m = {1, 2, 3};
  const thermolio_msg_Transform t = transform_of(s);
  // p_world = R p_body + t: the body's x axis points along world y.
  const Eigen::Quaterniond q(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z);
  const Eigen::Vector3d p = q * Eigen::Vector3d(1, 0, 0) + Eigen::Vector3d(t.translation_m.x, t.translation_m.y, t.translation_m.z);
  EXPECT_NEAR(p.x(), 1, 1e-12);
  EXPECT_NEAR(p.y(), 3, 1e-12);
  EXPECT_NEAR(p.z(), 3, 1e-12);
}

}  // namespace
}  // namespace thermolio::daemon
