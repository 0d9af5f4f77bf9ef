// thermolio-test-make-images: a recording with thermolio/thermal_image messages of known content for the
// Foxglove conversion test (the daemon's previews are only PNG or JPEG and vary with the walk; this also has
// the raw "png16" the conversion must leave out). Written through recording::TopicChannels (the recorder's own
// MCAP layout): one calibration (lidar_to_imu and lidar_to_camera of known values), then per frame a pose
// and an image: a 64 x 48 gradient encoded as "png" or "jpeg" in turn, and every fourth frame a "png16"
// (raw DN, which the conversion leaves out). Prints "N png, M jpeg, K png16".
//   thermolio-test-make-images --out FILE.mcap [--frames 8]
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "common/dds/Message.hpp"
#include "common/mcap/McapWriter.hpp"
#include "common/recording/TopicChannels.hpp"

using namespace thermolio;

int main(int argc, char** argv) {
  CLI::App app{"Write a recording with thermal preview images (integration tests)"};
  std::string out_path;
  int frames = 8;
  app.add_option("--out", out_path)->required();
  app.add_option("--frames", frames)->check(CLI::Range(1, 1000));
  CLI11_PARSE(app, argc, argv);

  const std::string device = "image-rig", version = "r1", yaml = "", world = "world";
  const int64_t t0 = 1'765'000'000'000'000'000;
  mcap::McapWriter writer;
  writer.open(out_path);
  recording::TopicChannels channels(writer);

  thermolio_msg_Calibration calibration{};
  calibration.device_id = dds::borrow(device);
  calibration.stamp_ns = t0;
  calibration.version = dds::borrow(version);
  calibration.rig_yaml = dds::borrow(yaml);
  // lidar -> IMU: 90 deg about z, lidar 5 cm ahead and 3 cm above the IMU; lidar -> camera: the camera
  // looks along the lidar's +x (optical z forward: a fixed axis permutation) from 8 cm to its left.
  const double h = std::sqrt(0.5);
  calibration.lidar_to_imu = {{h, 0.0, 0.0, h}, {0.05, 0.0, 0.03}};
  calibration.lidar_to_camera = {{0.5, -0.5, 0.5, -0.5}, {0.0, 0.0, -0.08}};
  channels.write(calibration, device, t0);

  int png = 0, jpeg = 0, png16 = 0;
  for (int i = 0; i < frames; ++i) {
    const int64_t stamp = t0 + (i + 1) * 100'000'000;
    thermolio_msg_Pose pose{};
    pose.device_id = dds::borrow(device);
    pose.stamp_ns = stamp;
    pose.sequence_number = static_cast<uint64_t>(i);
    pose.frame_id = dds::borrow(world);
    pose.position_m = {0.1 * i, 0.0, 1.5};
    pose.orientation = {1.0, 0.0, 0.0, 0.0};
    pose.status = thermolio_msg_LIO_TRACKING;
    channels.write(pose, device, stamp);

    cv::Mat grey(48, 64, CV_8UC1);
    for (int r = 0; r < grey.rows; ++r)
      for (int c = 0; c < grey.cols; ++c)
        grey.at<uint8_t>(r, c) = static_cast<uint8_t>((4 * c + r + 8 * i) & 0xff);
    std::string encoding = i % 2 == 0 ? "png" : "jpeg";
    cv::Mat image = grey;
    if (i % 4 == 3) {
      encoding = "png16";
      grey.convertTo(image, CV_16UC1, 16.0, 7000.0);
    }
    std::vector<uint8_t> bytes;
    if (!cv::imencode(encoding == "jpeg" ? ".jpg" : ".png", image, bytes)) {
      std::fprintf(stderr, "cannot encode frame %d as %s\n", i, encoding.c_str());
      return 1;
    }
    (encoding == "png" ? png : encoding == "jpeg" ? jpeg : png16)++;
    thermolio_msg_ThermalImage m{};
    m.device_id = dds::borrow(device);
    m.stamp_ns = stamp;
    m.frame_number = static_cast<uint64_t>(i);
    m.width = static_cast<uint32_t>(image.cols);
    m.height = static_cast<uint32_t>(image.rows);
    m.encoding = dds::borrow(encoding);
    m.min_temperature_c = 10.0f;
    m.max_temperature_c = 40.0f;
    m.data = dds::borrow_sequence<dds_sequence_octet>(std::span(bytes));
    channels.write(m, device, stamp + 1'000'000);
  }
  writer.close();
  std::printf("%d png, %d jpeg, %d png16\n", png, jpeg, png16);
  return 0;
}
