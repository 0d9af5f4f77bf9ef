// The transform file as `align --json` prints it: a rigid 4x4 read back (printing's rounding removed), and
// every malformed file refused with its name and what is wrong.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "clients/analyze/epochs/TransformFile.hpp"

namespace thermolio::analyze::epochs {
namespace {

// The message of the TransformFileError `text` raises, "" when it parses.
std::string refusal(const std::string& text) {
  try {
    parse_transform_json(text, "b.json");
  } catch (const TransformFileError& e) {
    return e.what();
  }
  return "";
}

// A 30 degree turn about z and a move, printed to six decimals as a JSON printer might.
std::string printed_transform() {
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  char text[512];
  std::snprintf(
      text, sizeof text,
      "{\"transform\": [[%.6f, %.6f, 0, 1.5], [%.6f, %.6f, 0, -2.25], [0, 0, 1, 0.1], [0, 0, 0, 1]], "
      "\"fitness\": 0.97, \"rmse_m\": 0.012}",
      c, -s, s, c);
  return text;
}

TEST(TransformFile, ReadsTheRigidTransformAlignPrints) {
  const Eigen::Isometry3d T = parse_transform_json(printed_transform(), "b.json");
  const Eigen::Vector3d p = T * Eigen::Vector3d(2, 0, 0);
  EXPECT_NEAR(p.x(), 1.5 + 2 * std::cos(M_PI / 6), 1e-6);
  EXPECT_NEAR(p.y(), -2.25 + 2 * std::sin(M_PI / 6), 1e-6);
  EXPECT_NEAR(p.z(), 0.1, 1e-12);
  // Re-orthonormalised: six decimals' rounding does not scale the map.
  EXPECT_NEAR((T.linear().transpose() * T.linear() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(T.linear().determinant(), 1, 1e-12);
}

TEST(TransformFile, RefusesWhatIsNoRigidTransform) {
  EXPECT_EQ(refusal(printed_transform()), "");
  EXPECT_NE(refusal("{\"transform\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]"), "");
  EXPECT_NE(refusal("not json").find("b.json: not JSON"), std::string::npos);
  EXPECT_NE(refusal("{\"fitness\": 1}").find("b.json: no \"transform\""), std::string::npos);
  EXPECT_NE(refusal("[1, 2]").find("no \"transform\""), std::string::npos);
  EXPECT_NE(refusal("{\"transform\": [[1,0,0,0],[0,1,0,0],[0,0,1,0]]}").find("not a list of 4 rows"),
            std::string::npos);
  EXPECT_NE(
      refusal("{\"transform\": [[1,0,0,0],[0,1,0],[0,0,1,0],[0,0,0,1]]}").find("row 2 is not 4 numbers"),
      std::string::npos);
  EXPECT_NE(refusal("{\"transform\": [[1,0,0,0],[0,1,0,0],[0,0,1,\"x\"],[0,0,0,1]]}").find("row 3 item 4"),
            std::string::npos);
  EXPECT_NE(refusal("{\"transform\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]}").find("last row"),
            std::string::npos);
  // Scaled by 2, and a mirror: not rigid.
  EXPECT_NE(refusal("{\"transform\": [[2,0,0,0],[0,2,0,0],[0,0,2,0],[0,0,0,1]]}").find("not a rotation"),
            std::string::npos);
  EXPECT_NE(refusal("{\"transform\": [[1,0,0,0],[0,1,0,0],[0,0,-1,0],[0,0,0,1]]}").find("not a rotation"),
            std::string::npos);
}

TEST(TransformFile, NamesAFileItCannotRead) {
  const std::string missing = "/nonexistent/transform.json";
  try {
    read_transform_file(missing);
    FAIL() << "no error for a missing file";
  } catch (const TransformFileError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("epochs_transform_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << printed_transform();
  EXPECT_NEAR(read_transform_file(path.string()).translation().y(), -2.25, 1e-12);
  std::ofstream(path) << "{\"transform\": 7}";
  try {
    read_transform_file(path.string());
    FAIL() << "no error for a malformed file";
  } catch (const TransformFileError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace thermolio::analyze::epochs
