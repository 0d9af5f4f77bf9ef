#pragma once
// The positions of a LAS file's points (ASPRS LAS 1.0-1.4, point data record formats 0-10: every format
// begins with the scaled int32 X, Y, Z; the rest of a record is skipped by its declared length). Written by
// hand like common/mapio's LasWriter (no LAS library is packaged on Debian); LAZ (compressed) is refused.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace thermolio::calib {

// Throws std::runtime_error naming the file when it cannot be read, is not LAS ("LASF" signature), is
// compressed (LAZ), or ends before its declared points.
std::vector<Eigen::Vector3d> read_las_points(const std::string& path);

}  // namespace thermolio::calib
