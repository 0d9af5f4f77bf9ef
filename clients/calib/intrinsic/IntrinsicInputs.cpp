#include "clients/calib/intrinsic/IntrinsicInputs.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

namespace thermolio::calib_cli {

void simulated_frames(const SimulatedCheckerboardInput& input, const camera::CameraIntrinsics& true_camera,
                      const FrameSink& sink) {
  if (input.views < 1) throw IntrinsicInputError("--views must be >= 1, got " + std::to_string(input.views));
  sim::ThermalImagerConfig imager;
  imager.netd_mk = input.netd_mk;
  imager.seed = input.seed;
  std::fprintf(stderr,
               "intrinsic: simulating a %dx%d-square heated board (%.0f mm squares), %d views, seed %llu\n",
               input.board.squares_cols, input.board.squares_rows, input.board.square_m * 1e3, input.views,
               static_cast<unsigned long long>(input.seed));
  sim::HeatedCheckerboardRenderer renderer(input.board, true_camera, imager);
  const std::vector<Eigen::Isometry3d> poses =
      sim::random_checkerboard_poses(renderer, input.views, input.seed, input.poses);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    sim::CheckerboardFrame frame = renderer.render(poses[k], 1.0 + 2.0 * static_cast<double>(k));
    InputFrame out;
    char name[32];
    std::snprintf(name, sizeof name, "sim-%03zu", k);
    out.name = name;
    out.image = cv::Mat(frame.height_px, frame.width_px, CV_16UC1, frame.dn.data()).clone();
    for (const auto& corner : frame.true_corners_px) {
      out.true_corners_px.push_back(corner ? std::optional<cv::Point2d>(cv::Point2d(corner->x(), corner->y()))
                                           : std::nullopt);
    }
    sink(std::move(out));
  }
}

void folder_frames(const std::string& folder, const FrameSink& sink) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw IntrinsicInputError("--images " + folder + ": not a folder");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (!entry.is_regular_file()) continue;
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tif" || ext == ".tiff" ||
        ext == ".bmp" || ext == ".pgm") {
      files.push_back(entry.path());
    }
  }
  if (ec) throw IntrinsicInputError("--images " + folder + ": " + ec.message());
  if (files.empty())
    throw IntrinsicInputError("--images " + folder + ": no image (png, jpg, tif, bmp, pgm) in it");
  std::sort(files.begin(), files.end());
  std::fprintf(stderr, "intrinsic: %zu images in %s\n", files.size(), folder.c_str());
  cv::Size size;
  for (const fs::path& file : files) {
    InputFrame frame;
    frame.name = file.filename().string();
    frame.image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    if (frame.image.empty()) throw IntrinsicInputError(file.string() + ": cannot be read as an image");
    if (size.area() == 0) size = frame.image.size();
    if (frame.image.size() != size) {
      throw IntrinsicInputError(file.string() + ": " + std::to_string(frame.image.cols) + " x " +
                                std::to_string(frame.image.rows) + ", the first image is " +
                                std::to_string(size.width) + " x " + std::to_string(size.height));
    }
    sink(std::move(frame));
  }
}

}  // namespace thermolio::calib_cli
