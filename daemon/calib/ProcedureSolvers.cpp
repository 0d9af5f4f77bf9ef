#include "daemon/calib/ProcedureSolvers.hpp"

#include "common/calib/procedures/ExtrinsicProcedure.hpp"
#include "common/calib/recording_io/CaptureFromRecording.hpp"

namespace thermolio::daemon {
namespace {

CaptureSolution solve_extrinsic_capture(const std::filesystem::path& mcap, const rig::RigCalibration& in_force) {
  calib::CaptureConfig window;
  window.duration_s = 600.0;  // the whole capture: the daemon recorded exactly the static stretch asked for
  const calib::StaticCapture capture = calib::capture_from_recording(mcap.string(), in_force.camera.radiometry, window);
  const calib::ExtrinsicProcedureResult r =
      calib::run_extrinsic_procedure(capture, in_force.camera.intrinsics, in_force.T_cam_lidar);
  CaptureSolution s;
  s.ok = r.ok;
  nlohmann::json result = {{"procedure", "extrinsic"},
                           {"capture",
                            {{"points", capture.points_lidar_m.size()},
                             {"thermal_frames", capture.frames},
                             {"lidar_duration_s", capture.lidar_duration_s}}},
                           {"lidar_edges",
                            {{"planes", r.lidar.plane_count},
                             {"lines", r.lidar.lines.size()},
                             {"points", r.lidar.points.size()}}},
                           {"thermal_edges", {{"pixels", r.thermal.pixels.size()}}},
                           {"initial_T_cam_lidar", calib::transform_json(in_force.T_cam_lidar)}};
  if (!r.lidar.points.empty() && !r.thermal.pixels.empty()) result["solution"] = calib::extrinsic_solution_json(r.solution);
  result["converged"] = r.ok;
  result["verdict"] = r.verdict;
  s.result_json = result.dump();
  if (!r.ok) {
    s.verdict = "refused: " + r.verdict;
    return s;
  }
  s.verdict = "converged: " + std::to_string(r.solution.matches) + " matched edge points, " +
              std::to_string(r.solution.rms_residual_px).substr(0, 4) + " px RMS";
  rig::RigCalibration proposed = in_force;
  proposed.T_cam_lidar = r.solution.T_cam_lidar;
  proposed.calibration.source = "calib-capture extrinsic on the rig: " + mcap.filename().string();
  s.proposed_rig = proposed;
  return s;
}

}  // namespace

void register_procedure_solvers(CaptureSolvers& solvers) { solvers.add("extrinsic", solve_extrinsic_capture); }

}  // namespace thermolio::daemon
