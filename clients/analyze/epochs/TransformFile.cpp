#include "clients/analyze/epochs/TransformFile.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace thermolio::analyze::epochs {

namespace {

constexpr double kRigidTolerance = 1e-4;

}  // namespace

Eigen::Isometry3d parse_transform_json(std::string_view text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw TransformFileError(source + ": not JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("transform"))
    throw TransformFileError(source +
                             ": no \"transform\" key (want {\"transform\": [[4 numbers] x 4], ...})");
  const nlohmann::json& rows = j["transform"];
  if (!rows.is_array() || rows.size() != 4)
    throw TransformFileError(source + ": \"transform\" is not a list of 4 rows");
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    const nlohmann::json& row = rows[static_cast<std::size_t>(r)];
    if (!row.is_array() || row.size() != 4)
      throw TransformFileError(source + ": transform row " + std::to_string(r + 1) + " is not 4 numbers");
    for (int c = 0; c < 4; ++c) {
      const nlohmann::json& v = row[static_cast<std::size_t>(c)];
      if (!v.is_number() || !std::isfinite(v.get<double>()))
        throw TransformFileError(source + ": transform row " + std::to_string(r + 1) + " item " +
                                 std::to_string(c + 1) + " is not a finite number");
      m(r, c) = v.get<double>();
    }
  }
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > kRigidTolerance)
    throw TransformFileError(source + ": transform's last row is not 0 0 0 1");
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  const double off_orthonormal = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (off_orthonormal > kRigidTolerance || R.determinant() < 0) {
    std::ostringstream why;
    why << source << ": transform's rotation is not a rotation (|R^T R - I| = " << off_orthonormal
        << ", det = " << R.determinant() << "): a rigid transform is required";
    throw TransformFileError(why.str());
  }
  // The nearest rotation (SVD), so the printed decimals' rounding does not stretch the map.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = svd.matrixU() * svd.matrixV().transpose();
  T.translation() = m.topRightCorner<3, 1>();
  return T;
}

Eigen::Isometry3d read_transform_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TransformFileError(path + ": cannot open the transform file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw TransformFileError(path + ": cannot read the transform file");
  return parse_transform_json(text.str(), path);
}

}  // namespace thermolio::analyze::epochs
