#pragma once
// A static capture as files (livox_camera_calib's input: the cloud and the image of one still position),
// read into a StaticCapture, and a capture written out as such files (thermolio-calib export-still).
//   cloud: .pcd and .ply through PCL's readers (x, y, z; an "intensity" field becomes the reflectivity),
//          .las through read_las_points; in the LiDAR frame, metres (as the sensor reports them: the edge
//          extraction groups the points by their beam direction from the origin).
//   image: read with OpenCV (imread IMREAD_UNCHANGED), one of the kinds below; the size must be the camera's.
#include <string>

#include "common/calib/capture/CaptureConfig.hpp"
#include "common/calib/capture/StaticCapture.hpp"
#include "common/radiometry/RadiometricParameters.hpp"

namespace thermolio::calib {

enum class StillImageKind {
  kRawDn16,         // 16-bit single channel: the camera's raw DN (what its SDK exports) -> degC by the rig's model
  kTemperatureC32,  // 32-bit float single channel (TIFF): already degC
  kGrey8,           // 8-bit single channel: intensity (grey levels), no temperature scale
  kColour8,         // 8-bit BGR(A): a palette image, converted to its luma and used as intensity
};
const char* still_image_kind_name(StillImageKind kind);

// The image's values as the edge detector takes them: degC for kRawDn16 / kTemperatureC32 (a DN outside
// the model's table becomes NaN), grey levels 0..255 for the 8-bit kinds (one level counts as one kelvin in
// extrinsic.thermal_edges.*). Throws CaptureError naming the file: unreadable, another pixel type (16-bit
// colour, 8-bit two-channel, ...), or a 16-bit image most of whose DN lie outside the radiometric model.
struct StillImage {
  cv::Mat1f values;
  cv::Mat1f mean_dn;  // kRawDn16 only
  StillImageKind kind = StillImageKind::kGrey8;
};
StillImage read_still_image(const std::string& path, const radiometry::RadiometricParameters& radiometry);

// A cloud file's points in range (config.min_range_m .. max_range_m; non-finite points dropped) and their
// reflectivity (PCD/PLY "intensity", else 0). Throws CaptureError naming the file: unreadable, an unknown
// extension, no points, or no point in range (with the nearest and farthest range: millimetres or a map
// frame instead of the LiDAR's metres show up there).
StaticCapture read_still_cloud(const std::string& path, const CaptureConfig& config);

// Both files of one still position: the cloud's points, the image's values in temperature_c (see
// read_still_image for its units), frames = 1.
StaticCapture capture_from_files(const std::string& cloud_path, const std::string& image_path,
                                 const radiometry::RadiometricParameters& radiometry, const CaptureConfig& config,
                                 StillImageKind* kind = nullptr);

// The files of a capture (export-still): <stem>.pcd and <stem>.ply (PCL, binary, x y z intensity =
// reflectivity), <stem>.las (common/mapio's LAS 1.4 writer, LiDAR frame), and the mean image as
// <stem>_dn16.png (mean DN rounded to 16 bits), <stem>_grey8.png (degC between the 0.5th and 99.5th
// percentile -> 0..255) and <stem>_colour.png (the grey image through OpenCV's inferno palette, whose luma
// rises monotonically). Throws std::runtime_error naming the file that could not be written.
struct StillFilePaths {
  std::string pcd, ply, las, dn16_png, grey8_png, colour_png;
};
StillFilePaths write_still_files(const StaticCapture& capture, const std::string& directory,
                                 const std::string& stem = "still");

}  // namespace thermolio::calib
