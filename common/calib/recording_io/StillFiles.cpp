#include "common/calib/recording_io/StillFiles.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "common/calib/recording_io/CaptureFromRecording.hpp"
#include "common/calib/recording_io/LasPoints.hpp"
#include "common/fusion/VoxelRecord.hpp"
#include "common/mapio/LasWriter.hpp"
#include "common/radiometry/RadiometricModel.hpp"

namespace thermolio::calib {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

std::string format_m(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

// PCD or PLY through PCL: x, y, z, and the intensity when the file has one (0 otherwise; looked up first,
// so PCL does not warn about a missing field).
pcl::PointCloud<pcl::PointXYZI> read_pcl_cloud(const std::string& path, const std::string& ext) {
  pcl::PCLPointCloud2 blob;
  const int status = ext == ".pcd" ? pcl::io::loadPCDFile(path, blob) : pcl::io::loadPLYFile(path, blob);
  if (status < 0) throw CaptureError(path + ": cannot read the point cloud (PCL's " + ext.substr(1) + " reader failed)");
  const auto has = [&blob](const char* name) {
    return std::any_of(blob.fields.begin(), blob.fields.end(), [name](const pcl::PCLPointField& f) { return f.name == name; });
  };
  if (blob.width * blob.height > 0 && !(has("x") && has("y") && has("z"))) {
    throw CaptureError(path + ": the point cloud has no x, y and z fields");
  }
  pcl::PointCloud<pcl::PointXYZI> cloud;
  if (has("intensity")) {
    pcl::fromPCLPointCloud2(blob, cloud);
  } else {
    pcl::PointCloud<pcl::PointXYZ> xyz;
    pcl::fromPCLPointCloud2(blob, xyz);
    cloud.reserve(xyz.size());
    for (const auto& p : xyz.points) {
      pcl::PointXYZI q;
      q.x = p.x;
      q.y = p.y;
      q.z = p.z;
      q.intensity = 0;
      cloud.push_back(q);
    }
  }
  return cloud;
}

}  // namespace

const char* still_image_kind_name(StillImageKind kind) {
  switch (kind) {
    case StillImageKind::kRawDn16: return "raw_dn16";
    case StillImageKind::kTemperatureC32: return "temperature_c32";
    case StillImageKind::kGrey8: return "grey8";
    case StillImageKind::kColour8: return "colour8";
  }
  return "?";
}

StillImage read_still_image(const std::string& path, const radiometry::RadiometricParameters& radiometry) {
  const cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (image.empty()) throw CaptureError(path + ": cannot read the image (missing, or not a format OpenCV reads)");
  StillImage still;
  const int depth = image.depth(), channels = image.channels();
  if (depth == CV_16U && channels == 1) {
    still.kind = StillImageKind::kRawDn16;
    image.convertTo(still.mean_dn, CV_32F);
    const radiometry::RadiometricModel model(radiometry);
    still.values.create(image.size());
    std::size_t outside = 0;
    for (int v = 0; v < image.rows; ++v) {
      for (int u = 0; u < image.cols; ++u) {
        try {
          still.values(v, u) = float(model.temperature_from_dn(still.mean_dn(v, u)));
        } catch (const std::out_of_range&) {
          still.values(v, u) = std::numeric_limits<float>::quiet_NaN();
          ++outside;
        }
      }
    }
    // A few dead or saturated pixels are NaN and skipped; most of the image outside the model is not raw DN
    // of this camera (a contrast-stretched 16-bit export, centikelvin, another camera's rig).
    if (2 * outside > image.total()) {
      throw CaptureError(path + ": " + std::to_string(outside) + " of " + std::to_string(image.total()) +
                         " pixels' values lie outside the rig's radiometric model: a 16-bit image must hold the "
                         "camera's raw DN (its rig's camera.radiometry)");
    }
  } else if (depth == CV_32F && channels == 1) {
    still.kind = StillImageKind::kTemperatureC32;
    still.values = image;
  } else if (depth == CV_8U && channels == 1) {
    still.kind = StillImageKind::kGrey8;
    image.convertTo(still.values, CV_32F);
  } else if (depth == CV_8U && (channels == 3 || channels == 4)) {
    still.kind = StillImageKind::kColour8;
    cv::Mat grey;
    cv::cvtColor(image, grey, channels == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
    grey.convertTo(still.values, CV_32F);
  } else {
    throw CaptureError(path + ": a " + std::to_string(channels) + "-channel image of " +
                       (depth == CV_16U ? "16-bit" : depth == CV_8U ? "8-bit" : "another") +
                       " depth; expected 16-bit grey (raw DN), 32-bit float grey (degC), 8-bit grey or 8-bit colour");
  }
  return still;
}

StaticCapture read_still_cloud(const std::string& path, const CaptureConfig& config) {
  config.validate();
  const std::string ext = lower_extension(path);
  std::vector<Eigen::Vector3f> all;
  std::vector<float> intensity;
  if (ext == ".pcd" || ext == ".ply") {
    const auto cloud = read_pcl_cloud(path, ext);
    all.reserve(cloud.size());
    for (const auto& p : cloud.points) {
      all.emplace_back(p.x, p.y, p.z);
      intensity.push_back(p.intensity);
    }
  } else if (ext == ".las") {
    try {
      for (const Eigen::Vector3d& p : read_las_points(path)) all.push_back(p.cast<float>());
    } catch (const std::runtime_error& e) {
      throw CaptureError(e.what());
    }
    intensity.assign(all.size(), 0.0f);
  } else {
    throw CaptureError(path + ": unknown point cloud extension '" + ext + "' (expected .pcd, .ply or .las)");
  }
  if (all.empty()) throw CaptureError(path + ": the point cloud is empty");

  StaticCapture capture;
  capture.source = path;
  double nearest = std::numeric_limits<double>::infinity(), farthest = 0;
  std::size_t finite = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Eigen::Vector3f& x = all[i];
    if (!x.allFinite()) continue;
    ++finite;
    const double r = x.norm();
    nearest = std::min(nearest, r);
    farthest = std::max(farthest, r);
    if (!(r >= config.min_range_m && r <= config.max_range_m)) continue;
    capture.points_lidar_m.push_back(x);
    capture.reflectivity.push_back(intensity[i]);
  }
  if (finite == 0) throw CaptureError(path + ": none of its " + std::to_string(all.size()) + " points is finite");
  if (capture.points_lidar_m.empty()) {
    throw CaptureError(path + ": none of its " + std::to_string(finite) + " points lies " + format_m(config.min_range_m) +
                       " .. " + format_m(config.max_range_m) + " m from the LiDAR (they span " + format_m(nearest) +
                       " .. " + format_m(farthest) +
                       "): the cloud must be in the LiDAR's frame and in metres (millimetres? a map frame?)");
  }
  return capture;
}

StaticCapture capture_from_files(const std::string& cloud_path, const std::string& image_path,
                                 const radiometry::RadiometricParameters& radiometry, const CaptureConfig& config,
                                 StillImageKind* kind) {
  StaticCapture capture = read_still_cloud(cloud_path, config);
  StillImage image = read_still_image(image_path, radiometry);
  capture.temperature_c = image.values;
  capture.mean_dn = image.mean_dn;
  capture.frames = 1;
  capture.source = cloud_path + " + " + image_path;
  if (kind) *kind = image.kind;
  return capture;
}

StillFilePaths write_still_files(const StaticCapture& capture, const std::string& directory, const std::string& stem) {
  std::filesystem::create_directories(directory);
  const auto file = [&](const std::string& suffix) { return (std::filesystem::path(directory) / (stem + suffix)).string(); };
  StillFilePaths paths{file(".pcd"), file(".ply"), file(".las"), file("_dn16.png"), file("_grey8.png"),
                       file("_colour.png")};
  pcl::PointCloud<pcl::PointXYZI> cloud;
  cloud.reserve(capture.points_lidar_m.size());
  for (std::size_t i = 0; i < capture.points_lidar_m.size(); ++i) {
    pcl::PointXYZI p;
    p.x = capture.points_lidar_m[i].x();
    p.y = capture.points_lidar_m[i].y();
    p.z = capture.points_lidar_m[i].z();
    p.intensity = i < capture.reflectivity.size() ? capture.reflectivity[i] : 0.0f;
    cloud.push_back(p);
  }
  if (pcl::io::savePCDFileBinary(paths.pcd, cloud) < 0) throw std::runtime_error(paths.pcd + ": cannot write");
  // Without PCL's "camera" element, which other readers (and PCL's own) do not know.
  if (pcl::PLYWriter().write(paths.ply, cloud, true, false) < 0) throw std::runtime_error(paths.ply + ": cannot write");
  std::vector<fusion::VoxelRecord> records(capture.points_lidar_m.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    records[i].position_m = capture.points_lidar_m[i];
    records[i].observations = 1;
    records[i].first_ns = records[i].last_ns = capture.start_ns;
  }
  mapio::write_las(paths.las, records);

  if (capture.mean_dn.empty() || capture.temperature_c.empty()) {
    throw std::runtime_error(directory + ": the capture has no mean thermal image to write");
  }
  cv::Mat dn16;
  capture.mean_dn.convertTo(dn16, CV_16U);  // rounds, saturates at 0 and 65535
  if (!cv::imwrite(paths.dn16_png, dn16)) throw std::runtime_error(paths.dn16_png + ": cannot write");
  std::vector<float> finite;
  finite.reserve(capture.temperature_c.total());
  for (const float t : capture.temperature_c) {
    if (std::isfinite(t)) finite.push_back(t);
  }
  if (finite.empty()) throw std::runtime_error(paths.grey8_png + ": the mean image has no finite temperature");
  std::sort(finite.begin(), finite.end());
  const float low = finite[std::size_t(0.005 * double(finite.size() - 1))];
  const float high = finite[std::size_t(0.995 * double(finite.size() - 1))];
  const double scale = high > low ? 255.0 / double(high - low) : 1.0;
  cv::Mat1b grey(capture.temperature_c.size());
  for (int v = 0; v < grey.rows; ++v) {
    for (int u = 0; u < grey.cols; ++u) {
      const float t = capture.temperature_c(v, u);
      grey(v, u) = std::isfinite(t) ? cv::saturate_cast<std::uint8_t>((double(t) - low) * scale) : 0;
    }
  }
  if (!cv::imwrite(paths.grey8_png, grey)) throw std::runtime_error(paths.grey8_png + ": cannot write");
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_INFERNO);
  if (!cv::imwrite(paths.colour_png, colour)) throw std::runtime_error(paths.colour_png + ": cannot write");
  return paths;
}

}  // namespace thermolio::calib
