// Still-position files (common/calib/recording_io StillFiles, LasPoints): a LAS file written here byte by
// byte (an independent writer, LAS 1.2 point format 1) read back exactly; a synthetic capture written as
// PCD / PLY / LAS / PNGs and read back (points, reflectivity, the image kinds and their values); 32-bit float
// TIFF as degC; and the refusals, each naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include <unistd.h>

#include "common/calib/recording_io/CaptureFromRecording.hpp"
#include "common/calib/recording_io/LasPoints.hpp"
#include "common/calib/recording_io/StillFiles.hpp"
#include "common/radiometry/RadiometricModel.hpp"

namespace thermolio::calib {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("thermolio-still-files-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

radiometry::RadiometricParameters camera_radiometry() {
  radiometry::RadiometricParameters p;  // the simulator's camera
  p.gain_k = 150.0;
  p.offset_b = -150.0;
  return p;
}

template <typename T>
void put(std::vector<char>& bytes, std::size_t offset, T value) {
  if (bytes.size() < offset + sizeof value) bytes.resize(offset + sizeof value);
  std::memcpy(bytes.data() + offset, &value, sizeof value);
}

// LAS 1.2, point format 1 (28 bytes: X Y Z int32, intensity, flags, class, angle, user, source id, GPS time).
std::vector<char> las_1_2(const std::vector<Eigen::Vector3d>& points, double scale, const Eigen::Vector3d& offset,
                          std::uint8_t format_byte = 1) {
  std::vector<char> bytes(227, 0);
  std::memcpy(bytes.data(), "LASF", 4);
  bytes[24] = 1;
  bytes[25] = 2;
  put<std::uint16_t>(bytes, 94, 227);
  put<std::uint32_t>(bytes, 96, 227);
  put<std::uint32_t>(bytes, 100, 0);
  put<std::uint8_t>(bytes, 104, format_byte);
  put<std::uint16_t>(bytes, 105, 28);
  put<std::uint32_t>(bytes, 107, std::uint32_t(points.size()));
  for (int i = 0; i < 3; ++i) put<double>(bytes, 131 + 8 * i, scale);
  for (int i = 0; i < 3; ++i) put<double>(bytes, 155 + 8 * i, offset[i]);
  for (const Eigen::Vector3d& p : points) {
    const std::size_t at = bytes.size();
    bytes.resize(at + 28, 0);
    for (int i = 0; i < 3; ++i) put<std::int32_t>(bytes, at + 4 * i, std::int32_t(std::lround((p[i] - offset[i]) / scale)));
    put<double>(bytes, at + 20, 12345.5);
  }
  return bytes;
}

void write_bytes(const fs::path& path, const std::vector<char>& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

TEST(LasPoints, ReadsAnIndependentlyWrittenLas12File) {
  const fs::path dir = temp_dir("las");
  const std::vector<Eigen::Vector3d> points = {{1.234, -2.5, 0.75}, {10.001, 3.333, -1.5}, {-0.5, 0.25, 7.125}};
  const Eigen::Vector3d offset(100, -200, 5);
  write_bytes(dir / "a.las", las_1_2(points, 0.001, offset));
  const std::vector<Eigen::Vector3d> read = read_las_points((dir / "a.las").string());
  ASSERT_EQ(read.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_LT((read[i] - points[i]).norm(), 1e-9) << i;

  std::vector<char> truncated = las_1_2(points, 0.001, offset);
  truncated.resize(truncated.size() - 10);
  write_bytes(dir / "short.las", truncated);
  try {
    read_las_points((dir / "short.las").string());
    FAIL() << "a truncated file was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("short.las: ends after 2 of its 3 points"), std::string::npos) << e.what();
  }
  write_bytes(dir / "laz.las", las_1_2(points, 0.001, offset, 0x81));
  EXPECT_THROW(read_las_points((dir / "laz.las").string()), std::runtime_error);
  write_bytes(dir / "text.las", std::vector<char>(300, 'x'));
  EXPECT_THROW(read_las_points((dir / "text.las").string()), std::runtime_error);
  fs::remove_all(dir);
}

// A capture of known content: points on a sphere shell 2..8 m around the LiDAR, a DN ramp image.
StaticCapture synthetic_capture() {
  StaticCapture c;
  for (int i = 0; i < 2000; ++i) {
    const double az = 0.01 * i, el = 0.3 * std::sin(0.07 * i), r = 2.0 + 6.0 * (i % 97) / 96.0;
    c.points_lidar_m.emplace_back(float(r * std::cos(el) * std::cos(az)), float(r * std::cos(el) * std::sin(az)),
                                  float(r * std::sin(el)));
    c.reflectivity.push_back(float(i % 256));
  }
  const radiometry::RadiometricModel model(camera_radiometry());
  c.mean_dn.create(48, 64);
  c.temperature_c.create(48, 64);
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      const double t = 5.0 + 0.5 * u + 0.1 * v;  // degC
      c.mean_dn(v, u) = float(model.dn_from_temperature_c(t));
      c.temperature_c(v, u) = float(t);
    }
  }
  c.frames = 10;
  c.start_ns = 1'700'000'000'000'000'000;
  return c;
}

TEST(StillFiles, WrittenFilesReadBack) {
  const fs::path dir = temp_dir("roundtrip");
  const StaticCapture c = synthetic_capture();
  const StillFilePaths paths = write_still_files(c, dir.string());
  const CaptureConfig config;
  for (const std::string& cloud : {paths.pcd, paths.ply, paths.las}) {
    const StaticCapture read = read_still_cloud(cloud, config);
    ASSERT_EQ(read.points_lidar_m.size(), c.points_lidar_m.size()) << cloud;
    double worst = 0;
    for (std::size_t i = 0; i < c.points_lidar_m.size(); ++i) {
      worst = std::max(worst, double((read.points_lidar_m[i] - c.points_lidar_m[i]).norm()));
    }
    EXPECT_LT(worst, cloud == paths.las ? 2e-4 : 1e-6) << cloud;  // LAS: 0.1 mm integers
    if (cloud != paths.las) {
      EXPECT_EQ(read.reflectivity, c.reflectivity) << cloud;
    }
  }

  const radiometry::RadiometricModel model(camera_radiometry());
  const StillImage dn = read_still_image(paths.dn16_png, camera_radiometry());
  EXPECT_EQ(dn.kind, StillImageKind::kRawDn16);
  ASSERT_EQ(dn.values.size(), c.temperature_c.size());
  double worst_c = 0;
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      EXPECT_EQ(dn.mean_dn(v, u), std::round(c.mean_dn(v, u)));
      worst_c = std::max(worst_c, std::abs(double(dn.values(v, u)) - c.temperature_c(v, u)));
    }
  }
  EXPECT_LT(worst_c, 0.05);  // one DN of rounding

  // 8-bit kinds: intensity that rises with the temperature (the grey image linearly, the inferno palette's
  // luma monotonically along the ramp's rows).
  const StillImage grey = read_still_image(paths.grey8_png, camera_radiometry());
  const StillImage colour = read_still_image(paths.colour_png, camera_radiometry());
  EXPECT_EQ(grey.kind, StillImageKind::kGrey8);
  EXPECT_EQ(colour.kind, StillImageKind::kColour8);
  for (int v = 0; v < 48; v += 10) {
    for (int u = 1; u < 64; ++u) {
      EXPECT_GE(grey.values(v, u), grey.values(v, u - 1)) << v << "," << u;
      EXPECT_GE(colour.values(v, u), colour.values(v, u - 1)) << v << "," << u;
    }
  }
  EXPECT_LT(grey.values(24, 2), 40);
  EXPECT_GT(grey.values(24, 61), 215);
  fs::remove_all(dir);
}

TEST(StillFiles, FloatTiffIsDegreesCelsius) {
  const fs::path dir = temp_dir("tiff");
  cv::Mat1f degc(20, 30);
  for (int v = 0; v < 20; ++v) {
    for (int u = 0; u < 30; ++u) degc(v, u) = -5.25f + 0.5f * float(u + v);
  }
  ASSERT_TRUE(cv::imwrite((dir / "t.tif").string(), degc));
  const StillImage read = read_still_image((dir / "t.tif").string(), camera_radiometry());
  EXPECT_EQ(read.kind, StillImageKind::kTemperatureC32);
  EXPECT_EQ(cv::norm(read.values, degc, cv::NORM_INF), 0.0);
  fs::remove_all(dir);
}

void expect_capture_error(const std::function<void()>& call, const std::string& text) {
  try {
    call();
    FAIL() << "no error, expected one containing '" << text << "'";
  } catch (const CaptureError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(StillFiles, RefusalsNameTheFile) {
  const fs::path dir = temp_dir("refusals");
  const CaptureConfig config;
  // Raw DN must be the camera's: 16-bit values below the model's table (-100 degC is about 75 DN here).
  cv::Mat1w low(16, 16, std::uint16_t(20));
  low(0, 0) = 1500;
  ASSERT_TRUE(cv::imwrite((dir / "low.png").string(), low));
  expect_capture_error([&] { read_still_image((dir / "low.png").string(), camera_radiometry()); },
                       "low.png: 255 of 256 pixels' values lie outside the rig's radiometric model");
  cv::Mat colour16(8, 8, CV_16UC3, cv::Scalar(1, 2, 3));
  ASSERT_TRUE(cv::imwrite((dir / "colour16.png").string(), colour16));
  expect_capture_error([&] { read_still_image((dir / "colour16.png").string(), camera_radiometry()); },
                       "colour16.png: a 3-channel image of 16-bit depth");
  expect_capture_error([&] { read_still_image((dir / "missing.png").string(), camera_radiometry()); },
                       "missing.png: cannot read the image");

  // Millimetres: every point beyond max_range_m.
  std::vector<Eigen::Vector3d> mm = {{3000, 200, -100}, {5000, -300, 50}};
  write_bytes(dir / "mm.las", las_1_2(mm, 0.01, Eigen::Vector3d::Zero()));
  expect_capture_error([&] { read_still_cloud((dir / "mm.las").string(), config); },
                       "mm.las: none of its 2 points lies 0.3 .. 60 m from the LiDAR (they span 3008 .. 5009)");
  write_bytes(dir / "empty.las", las_1_2({}, 0.001, Eigen::Vector3d::Zero()));
  expect_capture_error([&] { read_still_cloud((dir / "empty.las").string(), config); },
                       "empty.las: the point cloud is empty");
  write_bytes(dir / "cloud.xyz", {'1', ' ', '2', ' ', '3', '\n'});
  expect_capture_error([&] { read_still_cloud((dir / "cloud.xyz").string(), config); },
                       "cloud.xyz: unknown point cloud extension '.xyz'");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace thermolio::calib
