#include "sim/app/CheckerboardViewsRun.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "common/util/Folders.hpp"
#include "sim/app/SimOptions.hpp"

namespace thermolio::sim {

CheckerboardViewsReport run_checkerboard_views(const CheckerboardViewsOptions& o) {
  if (o.out_dir.empty()) throw std::invalid_argument("--out: a folder is needed");
  if (o.views < 1) throw std::invalid_argument("--views must be >= 1, got " + std::to_string(o.views));
  const std::filesystem::path out(o.out_dir);
  const rig::RigCalibration truth = simulated_rig(SimOptions{});
  CheckerboardViewsReport report;
  report.frames_dir = util::create_folder(out / "frames").string();
  const std::filesystem::path truth_dir = util::create_folder(out / "truth");
  report.truth_rig = (truth_dir / "rig.yaml").string();
  truth.save_file(report.truth_rig);
  report.true_corners_csv = (truth_dir / "true-corners.csv").string();
  std::ofstream corners(report.true_corners_csv, std::ios::trunc);
  if (!corners) throw std::runtime_error(report.true_corners_csv + ": cannot be written");
  corners << "frame,corner,x_px,y_px\n";
  corners.precision(17);

  ThermalImagerConfig imager;
  imager.netd_mk = o.netd_mk;
  imager.seed = o.seed;
  spdlog::info("checkerboard views: a {}x{}-square heated board ({:.0f} mm squares), {} views, seed {}",
               o.board.squares_cols, o.board.squares_rows, o.board.square_m * 1e3, o.views, o.seed);
  HeatedCheckerboardRenderer renderer(o.board, truth.camera.intrinsics, imager);
  const std::vector<Eigen::Isometry3d> poses = random_checkerboard_poses(renderer, o.views, o.seed, o.poses);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    CheckerboardFrame frame = renderer.render(poses[k], 1.0 + 2.0 * static_cast<double>(k));
    char name[32];
    std::snprintf(name, sizeof name, "sim-%03zu", k);
    const std::string path =
        (std::filesystem::path(report.frames_dir) / (std::string(name) + ".png")).string();
    const cv::Mat image(frame.height_px, frame.width_px, CV_16UC1, frame.dn.data());
    if (!cv::imwrite(path, image)) throw std::runtime_error(path + ": cannot write the frame");
    for (std::size_t i = 0; i < frame.true_corners_px.size(); ++i) {
      corners << name << ',' << i << ',';
      if (const auto& c = frame.true_corners_px[i])
        corners << c->x() << ',' << c->y();
      else
        corners << ',';
      corners << '\n';
    }
    ++report.frames;
  }
  if (!corners.flush()) throw std::runtime_error(report.true_corners_csv + ": write error");
  spdlog::info("checkerboard views: {} frames in {}, truth in {}", report.frames, report.frames_dir,
               truth_dir.string());
  return report;
}

}  // namespace thermolio::sim
