#include "clients/calib/intrinsic/IntrinsicInputs.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "clients/calib/sim_input/SimProgram.hpp"
#include "common/util/TextCells.hpp"

namespace thermolio::calib_cli {

namespace {

// truth/true-corners.csv of `thermolio-sim checkerboard-views`: frame,corner,x_px,y_px (empty x, y: not in
// the image), corners of a frame in order.
std::map<std::string, std::vector<std::optional<cv::Point2d>>> read_true_corners(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IntrinsicInputError(path + ": cannot be read");
  std::map<std::string, std::vector<std::optional<cv::Point2d>>> corners;
  std::string line;
  std::getline(in, line);
  if (line != "frame,corner,x_px,y_px")
    throw IntrinsicInputError(path + ": header is not frame,corner,x_px,y_px");
  for (int row = 2; std::getline(in, line); ++row) {
    const std::vector<std::string> cells = util::split_csv_line(line);
    const std::string where = path + " line " + std::to_string(row);
    if (cells.size() != 4) throw IntrinsicInputError(where + ": want 4 cells");
    auto& list = corners[cells[0]];
    try {
      if (util::parse_finite_double(cells[1], where + " corner") != double(list.size()))
        throw IntrinsicInputError(where + ": corners out of order");
      if (cells[2].empty() && cells[3].empty()) {
        list.emplace_back(std::nullopt);
      } else {
        list.emplace_back(cv::Point2d(util::parse_finite_double(cells[2], where + " x_px"),
                                      util::parse_finite_double(cells[3], where + " y_px")));
      }
    } catch (const std::invalid_argument& e) {
      throw IntrinsicInputError(e.what());
    }
  }
  return corners;
}

}  // namespace

std::string simulated_frames(const SimulatedCheckerboardInput& input, const FrameSink& sink) {
  if (input.views < 1) throw IntrinsicInputError("--views must be >= 1, got " + std::to_string(input.views));
  const std::filesystem::path dir = std::filesystem::path(input.work_dir) / "intrinsic-sim";
  std::fprintf(stderr,
               "intrinsic: simulating a %dx%d-square heated board (%.0f mm squares), %d views, seed %llu\n",
               input.squares_cols, input.squares_rows, input.square_m * 1e3, input.views,
               static_cast<unsigned long long>(input.seed));
  try {
    run_sim_program(
        find_sim_program(input.sim_program),
        {"checkerboard-views", "--out", dir.string(), "--views", std::to_string(input.views), "--seed",
         std::to_string(input.seed), "--netd-mk", exact_number(input.netd_mk), "--board-squares",
         std::to_string(input.squares_cols) + "x" + std::to_string(input.squares_rows), "--square-m",
         exact_number(input.square_m)});
  } catch (const SimProgramError& e) {
    throw IntrinsicInputError(e.what());
  }
  const auto corners = read_true_corners((dir / "truth" / "true-corners.csv").string());
  folder_frames((dir / "frames").string(), [&](InputFrame&& frame) {
    frame.name = std::filesystem::path(frame.name).stem().string();
    const auto it = corners.find(frame.name);
    if (it == corners.end())
      throw IntrinsicInputError((dir / "truth" / "true-corners.csv").string() + ": no corners of " +
                                frame.name);
    frame.true_corners_px = it->second;
    sink(std::move(frame));
  });
  return (dir / "truth" / "rig.yaml").string();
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
