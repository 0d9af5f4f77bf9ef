#include "sim/app/BlackbodyBenchRun.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "common/util/Folders.hpp"
#include "sim/app/SimOptions.hpp"
#include "sim/calib/blackbody/BlackbodyRig.hpp"

namespace thermolio::sim {

BlackbodyBenchReport run_blackbody_bench(const BlackbodyBenchOptions& o) {
  if (o.out_dir.empty()) throw std::invalid_argument("--out: a folder is needed");
  if (o.series.empty()) throw std::invalid_argument("--series: at least one series of set points is needed");
  const std::filesystem::path out(o.out_dir);
  const rig::RigCalibration truth = simulated_rig(SimOptions{});
  BlackbodyRigConfig c;
  c.imager.width_px = truth.camera.intrinsics.width_px;
  c.imager.height_px = truth.camera.intrinsics.height_px;
  c.imager.netd_mk = o.netd_mk;
  c.imager.fpn_sigma_dn = o.fpn_sigma_dn;
  c.imager.offset_drift_dn_per_min = o.offset_drift_dn_per_min;
  // The imager's seed as thermolio-calib radiometric --sim derived it when it ran the bench in-process: the
  // same --seed gives the same frames (and the figures in clients/calib/radiometric/README.md).
  c.imager.seed = o.seed * 7919 + 3;
  c.source_emissivity = o.source_emissivity;
  c.ambient_temperature_c = o.ambient_temperature_c;
  c.time_constant_s = o.time_constant_s;
  c.dwell_s = o.dwell_s;
  c.frame_interval_s = o.frame_interval_s;
  BlackbodyRig bench(c);

  BlackbodyBenchReport report;
  report.truth_rig = (util::create_folder(out / "truth") / "rig.yaml").string();
  truth.save_file(report.truth_rig);
  for (const BlackbodyBenchSeries& series : o.series) {
    if (series.name.empty() || series.name == "truth" || series.name.find('/') != std::string::npos)
      throw std::invalid_argument("--series '" + series.name + "': a name (not 'truth', no '/') is needed");
    if (series.set_points_c.empty())
      throw std::invalid_argument("--series " + series.name + ": no set point");
    const std::filesystem::path dir = util::create_folder(out / series.name);
    const std::string csv = (dir / "references.csv").string();
    std::ofstream references(csv, std::ios::trunc);
    if (!references) throw std::runtime_error(csv + ": cannot be written");
    references << "file,temperature_c,time_s\n";
    references.precision(17);
    for (std::size_t index = 0; index < series.set_points_c.size(); ++index) {
      const double t = series.set_points_c[index];
      const BlackbodyDwell d = bench.dwell(t);
      for (std::size_t i = 0; i < d.frames.size(); ++i) {
        char name[64];
        std::snprintf(name, sizeof name, "setpoint%02zu_frame%04zu.png", index, i);
        const std::string path = (dir / name).string();
        if (!cv::imwrite(path, d.frames[i])) throw std::runtime_error(path + ": cannot write the frame");
        references << name << ',' << t << ',' << d.truth[i].time_s << '\n';
      }
      if (!references.flush()) throw std::runtime_error(csv + ": write error");
      report.frames += d.frames.size();
      spdlog::info("blackbody bench: {} set point {:.2f} C: {} frames", series.name, t, d.frames.size());
    }
  }
  return report;
}

}  // namespace thermolio::sim
