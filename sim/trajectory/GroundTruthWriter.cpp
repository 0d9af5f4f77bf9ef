#include "sim/trajectory/GroundTruthWriter.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "common/util/Folders.hpp"

namespace thermolio::sim {

GroundTruthWriter::GroundTruthWriter(const std::string& directory, const rig::RigCalibration& rig)
    : directory_(directory) {
  util::create_folder(directory_);
  rig.save_file(rig_path());
  tum_ = std::make_unique<TumWriter>(trajectory_path(),
                                     "Thermo-LIO simulator ground truth: IMU/body frame in the world frame.\n"
                                     "timestamp tx ty tz qx qy qz qw");
}

void GroundTruthWriter::write_text(const std::string& file_name, const std::string& text) const {
  if (file_name.empty() || file_name.find('/') != std::string::npos) {
    throw std::invalid_argument("GroundTruthWriter: '" + file_name + "' is not a plain file name");
  }
  const std::string path = directory_ + "/" + file_name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error(path + ": write error");
}

void GroundTruthWriter::add_pose(int64_t stamp_ns, const Eigen::Isometry3d& T_world_body) {
  tum_->write(stamp_ns, T_world_body);
}

void GroundTruthWriter::close() { tum_->close(); }

}  // namespace thermolio::sim
