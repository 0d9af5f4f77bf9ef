// thermolio-calib radiometric's inputs: set-point lists and the --images references CSV (frames written by
// OpenCV and read back bit-exact, grouped into set points; malformed files named in the error).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "clients/calib/radiometric/ImageFolderInput.hpp"
#include "clients/calib/radiometric/SetPointList.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::calib_cli {
namespace {

TEST(SetPointList, RangesAndLists) {
  EXPECT_EQ(parse_set_points("30:2:50", "--set-points"),
            (std::vector<double>{30, 32, 34, 36, 38, 40, 42, 44, 46, 48, 50}));
  EXPECT_EQ(parse_set_points("-10:40:70,25,25", "--x"), (std::vector<double>{-10, 25, 30, 70}));
  EXPECT_TRUE(contains_temperature({32, 38, 48}, 38.0000000001));
  EXPECT_FALSE(contains_temperature({32, 38, 48}, 39));
  for (const char* bad : {"", "30:0:50", "50:2:30", "abc", "30:2", "1:1e-6:100"}) {
    EXPECT_THROW(parse_set_points(bad, "--set-points"), std::invalid_argument) << bad;
  }
}

struct Folder {
  test::ScratchDir scratch{"thermolio-calib-radiometric-images"};
  std::filesystem::path dir = scratch.path();
  std::string csv(const std::string& text) const {
    const auto p = dir / "refs.csv";
    std::ofstream(p) << text;
    return p.string();
  }
};

TEST(ImageFolderInput, GroupsConsecutiveRowsAndReadsSixteenBitFrames) {
  Folder f;
  cv::Mat1w frame(4, 5, std::uint16_t(40000));
  frame(1, 2) = 123;
  ASSERT_TRUE(cv::imwrite((f.dir / "a.png").string(), frame));
  ASSERT_TRUE(cv::imwrite((f.dir / "b.tiff").string(), frame));
  const auto set_points = read_references(f.csv("file,temperature_c\na.png,30\nb.tiff,30\na.png,40\n"), 2.0);
  ASSERT_EQ(set_points.size(), 2u);
  EXPECT_EQ(set_points[0].entries.size(), 2u);
  EXPECT_DOUBLE_EQ(set_points[1].reference_temperature_c, 40.0);
  EXPECT_DOUBLE_EQ(set_points[1].entries[0].time_s, 4.0);  // third frame, 2 s apart
  const calib::SetPointCapture c = load_set_point(f.dir.string(), set_points[0], true);
  ASSERT_EQ(c.frames.size(), 2u);
  EXPECT_TRUE(c.validation);
  EXPECT_EQ(cv::norm(c.frames[1], frame, cv::NORM_INF), 0.0);
}

TEST(ImageFolderInput, ClearErrorsNamingTheInput) {
  Folder f;
  const auto expect_error = [&](const std::string& text, const std::string& part) {
    try {
      read_references(f.csv(text), 1.0);
      FAIL() << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expect_error("name,temp\n", "header");
  expect_error("file,temperature_c\na.png,warm\n", "line 2");
  expect_error("file,temperature_c,time_s\na.png,30,5\nb.png,30,4\n", "does not increase");
  expect_error("file,temperature_c\n", "no frames");
  cv::Mat3b colour(4, 4, cv::Vec3b(1, 2, 3));
  ASSERT_TRUE(cv::imwrite((f.dir / "c.png").string(), colour));
  const auto set_points = read_references(f.csv("file,temperature_c\nc.png,30\n"), 1.0);
  EXPECT_THROW(load_set_point(f.dir.string(), set_points[0], false), std::invalid_argument);
  const auto missing = read_references(f.csv("file,temperature_c\nmissing.png,30\n"), 1.0);
  EXPECT_THROW(load_set_point(f.dir.string(), missing[0], false), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::calib_cli
