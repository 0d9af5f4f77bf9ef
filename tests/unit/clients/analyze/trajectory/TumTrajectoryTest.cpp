// TUM reading: stamps to the nanosecond at epoch magnitude, and every malformed input rejected with a
// message that names the file and the line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "clients/analyze/trajectory/TumTrajectory.hpp"

namespace thermolio::analyze {
namespace {

TEST(TumStamp, PlainDecimalsAreExactAtEpochMagnitude) {
  EXPECT_EQ(parse_tum_stamp_ns("1700000000.123456789"), 1'700'000'000'123'456'789LL);
  EXPECT_EQ(parse_tum_stamp_ns("1700000000.000000001"), 1'700'000'000'000'000'001LL);
  EXPECT_EQ(parse_tum_stamp_ns("1700000000.1"), 1'700'000'000'100'000'000LL);
  EXPECT_EQ(parse_tum_stamp_ns("1700000000"), 1'700'000'000'000'000'000LL);
  EXPECT_EQ(parse_tum_stamp_ns("1700000000."), 1'700'000'000'000'000'000LL);
  EXPECT_EQ(parse_tum_stamp_ns(".5"), 500'000'000LL);
  EXPECT_EQ(parse_tum_stamp_ns("-1.25"), -1'250'000'000LL);
  // A tenth decimal rounds (half up).
  EXPECT_EQ(parse_tum_stamp_ns("12.0000000015"), 12'000'000'002LL);
  EXPECT_EQ(parse_tum_stamp_ns("12.0000000014"), 12'000'000'001LL);
  // A double would have lost these: 1.7e9 s in a double is only good to ~0.24 us.
  EXPECT_NE(static_cast<int64_t>(1700000000.123456789 * 1e9), 1'700'000'000'123'456'789LL);
}

TEST(TumStamp, ExponentNotationThroughLongDouble) {
  EXPECT_EQ(parse_tum_stamp_ns("1.7e9"), 1'700'000'000'000'000'000LL);
  EXPECT_EQ(parse_tum_stamp_ns("1.5E-3"), 1'500'000LL);
}

TEST(TumStamp, RejectsWhatIsNotASecondsValue) {
  for (const char* bad : {"", "-", ".", "abc", "1.2.3", "1e", "nan", "inf", "1e30", "12s", "0x10"}) {
    EXPECT_FALSE(parse_tum_stamp_ns(bad).has_value()) << "'" << bad << "'";
  }
}

TEST(TumFile, ReadsPosesAndSkipsCommentsAndBlankLines) {
  std::istringstream in(
      "# timestamp tx ty tz qx qy qz qw\n"
      "\n"
      "1700000000.000000000 1 2 3 0 0 0 1\n"
      "   # an indented comment\n"
      "1700000000.005000000 1.5 -2 3e-1 0 0 0.7071068 0.7071068\r\n");
  const Trajectory t = parse_tum_trajectory(in, "mem.tum");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[1].stamp_ns - t[0].stamp_ns, 5'000'000);
  EXPECT_EQ(t[1].position_m, Eigen::Vector3d(1.5, -2, 0.3));
  EXPECT_NEAR(t[1].orientation.norm(), 1.0, 1e-15);   // normalised
  EXPECT_NEAR(Eigen::AngleAxisd(t[1].orientation).angle(), M_PI / 2, 1e-6);
}

// Parses `text` as file NAME and returns the error message ("" when it parsed).
std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    parse_tum_trajectory(in, "run/est.tum");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TumFile, MalformedLinesNameTheFileAndLine) {
  const std::string good = "# header\n1.0 0 0 0 0 0 0 1\n";
  EXPECT_EQ(error_of(good + "2.0 0 0 0 0 0 1\n"),
            "run/est.tum:3: expected 8 numbers (t x y z qx qy qz qw), got 7 fields");
  EXPECT_EQ(error_of(good + "2.0 0 0 0 0 0 0 1 9\n"),
            "run/est.tum:3: expected 8 numbers (t x y z qx qy qz qw), got 9 fields");
  EXPECT_EQ(error_of(good + "2.0 0 zero 0 0 0 0 1\n"), "run/est.tum:3: field 3 'zero' is not a finite number");
  EXPECT_EQ(error_of(good + "2.0 0 0 nan 0 0 0 1\n"), "run/est.tum:3: field 4 'nan' is not a finite number");
  EXPECT_EQ(error_of(good + "two 0 0 0 0 0 0 1\n"), "run/est.tum:3: stamp 'two' is not a number of seconds");
  EXPECT_NE(error_of(good + "2.0 0 0 0 0 0 0 2\n").find("run/est.tum:3: quaternion norm 2"), std::string::npos);
  EXPECT_NE(error_of(good + "2.0 0 0 0 0 0 0 0\n").find("run/est.tum:3: quaternion norm 0"), std::string::npos);
}

TEST(TumFile, StampsMustIncrease) {
  EXPECT_EQ(error_of("1.0 0 0 0 0 0 0 1\n# c\n0.5 0 0 0 0 0 0 1\n"),
            "run/est.tum:3: stamp 0.5 s is not after the previous pose's (line 1)");
  EXPECT_EQ(error_of("1.0 0 0 0 0 0 0 1\n1.000000000 0 0 0 0 0 0 1\n"),
            "run/est.tum:2: stamp 1.000000000 s is not after the previous pose's (line 1)");
  // One nanosecond later is later.
  EXPECT_EQ(error_of("1.0 0 0 0 0 0 0 1\n1.000000001 0 0 0 0 0 0 1\n"), "");
}

TEST(TumFile, FloatPrecisionQuaternionsAreAccepted) {
  EXPECT_EQ(error_of("1.0 0 0 0 0 0 0 1.0000005\n"), "");
}

TEST(TumFile, EmptyMissingAndFolderInputsNameThePath) {
  EXPECT_EQ(error_of("# only a comment\n\n"), "run/est.tum: no poses (only comments or empty)");
  const auto dir = std::filesystem::temp_directory_path() / ("analyze_tum_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string missing = (dir / "missing.tum").string();
  try {
    read_tum_trajectory(missing);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open for reading");
  }
  try {
    read_tum_trajectory(dir.string());
    ADD_FAILURE() << "no error for a folder";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.string() + ": is a folder, not a TUM file");
  }
  const std::string file = (dir / "ok.tum").string();
  std::ofstream(file) << "1700000000.25 1 2 3 0 0 0 1\nbad\n";
  try {
    read_tum_trajectory(file);
    ADD_FAILURE() << "no error for a bad line";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), file + ":2: expected 8 numbers (t x y z qx qy qz qw), got 1 fields");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace thermolio::analyze
