#pragma once
// Where `thermolio-calib intrinsic` gets its frames: the simulator's heated checkerboard (--sim: views that
// `thermolio-sim checkerboard-views` renders into a folder, with their true corners), a folder of images
// (--images: thermal 16-bit PNG/TIFF or ordinary photographs), or the raw/thermal frames of an MCAP recording
// (--recording). Each source yields named frames of one image size.
#include <cstdint>
#include <functional>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

namespace thermolio::calib_cli {

// A bad input file or folder: exit code 2.
class IntrinsicInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct InputFrame {
  std::string name;
  cv::Mat image;  // as read: CV_16UC1 thermal DN, or 8-bit grey / colour
  // The simulator's true corner pixels (row by row; nullopt where not in the image); empty for real input.
  std::vector<std::optional<cv::Point2d>> true_corners_px;
};

using FrameSink = std::function<void(InputFrame&&)>;

struct SimulatedCheckerboardInput {
  int views = 45;  // five rounds of the nine anchors: the model difference stays below 0.3 px over seeds
  std::uint64_t seed = 1;
  double netd_mk = 35.0;
  int squares_cols = 9;  // the board: 8 x 6 inner corners
  int squares_rows = 7;
  double square_m = 0.06;
  std::string work_dir = "calib-work";  // the simulator writes WORK/intrinsic-sim/{frames,truth}
  std::string sim_program;              // empty: find_sim_program's default
};

// Runs `thermolio-sim checkerboard-views` for `input` and returns the truth rig's path; then its frames go to
// `sink` one by one, named sim-NNN and carrying their true corners (truth/true-corners.csv). Throws
// IntrinsicInputError naming the file or the simulator's command.
std::string simulated_frames(const SimulatedCheckerboardInput& input, const FrameSink& sink);

// Every *.png, *.jpg, *.jpeg, *.tif, *.tiff, *.bmp, *.pgm in `folder` in name order. Throws
// IntrinsicInputError naming the folder when it is not one or holds no image, or naming the file when one
// cannot be read or differs in size from the first.
void folder_frames(const std::string& folder, const FrameSink& sink);

// raw/thermal frames of `path` for `device_id` (empty: the recording's only camera), one every `every_s`
// seconds of the recording (0: all). Throws IntrinsicInputError naming the file when it cannot be read, has
// no raw/thermal frame of the device, or holds several cameras and none was chosen.
void recording_frames(const std::string& path, double every_s, const std::string& device_id,
                      const FrameSink& sink);

}  // namespace thermolio::calib_cli
