#include "clients/analyze/epochs/EpochGrid.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace thermolio::analyze::epochs {

namespace {

// A voxel's weight in its cell's mean: the sum of its observations' quality weights; maps without weights
// (an imported cloud) count observations, and a voxel with neither counts once.
double voxel_weight(const fusion::VoxelRecord& v) {
  if (v.weight_sum > 0 && std::isfinite(v.weight_sum)) return v.weight_sum;
  if (v.observations > 0) return v.observations;
  return 1.0;
}

}  // namespace

EpochGrid::EpochGrid(std::size_t epochs, double cell_size_m) : epochs_(epochs), cell_size_m_(cell_size_m) {
  if (epochs == 0) throw std::invalid_argument("EpochGrid: no epochs");
  if (!(cell_size_m > 0) || !std::isfinite(cell_size_m))
    throw std::invalid_argument("EpochGrid: cell size " + std::to_string(cell_size_m) +
                                " m must be positive and finite");
}

void EpochGrid::add(std::size_t epoch, std::span<const fusion::VoxelRecord> voxels,
                    const Eigen::Isometry3d& T_reference_epoch,
                    std::span<const segment::SurfaceClass> voxel_classes) {
  if (epoch >= epochs_)
    throw std::invalid_argument("EpochGrid::add: epoch " + std::to_string(epoch) + " of " +
                                std::to_string(epochs_));
  if (!voxel_classes.empty() && voxel_classes.size() != voxels.size())
    throw std::invalid_argument("EpochGrid::add: " + std::to_string(voxel_classes.size()) + " classes for " +
                                std::to_string(voxels.size()) + " voxels");
  if (!voxel_classes.empty() && !voting_) {
    voting_ = true;
    votes_.resize(grid_.index_bound(), ClassVotes{});
  }
  const double inv_cell = 1.0 / cell_size_m_;
  const auto cell_face_m2 = static_cast<float>(cell_size_m_ * cell_size_m_);
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const fusion::VoxelRecord& v = voxels[i];
    if (!std::isfinite(v.temperature_c) || !v.position_m.allFinite()) continue;
    const Eigen::Vector3d p = T_reference_epoch * v.position_m.cast<double>();
    const Eigen::Vector3d scaled = p * inv_cell;
    if (!geometry::has_voxel_key(scaled)) continue;
    const auto [cell, created] = grid_.insert(geometry::voxel_key_of_scaled(scaled));
    if (created) {
      sums_.resize(std::size_t(grid_.index_bound()) * epochs_);
      position_.resize(sums_.size());
      if (voting_) votes_.resize(grid_.index_bound(), ClassVotes{});
    }
    const std::size_t at = std::size_t(cell) * epochs_ + epoch;
    const double w = voxel_weight(v);
    EpochSums& s = sums_[at];
    s.weight += static_cast<float>(w);
    s.weighted_temperature_c += static_cast<float>(w * v.temperature_c);
    s.area_m2 +=
        v.voxel_size_m > 0 && std::isfinite(v.voxel_size_m) ? v.voxel_size_m * v.voxel_size_m : cell_face_m2;
    ++s.voxels;
    position_[at].weighted_m += w * p;
    if (!voxel_classes.empty()) {
      uint16_t& votes = votes_[cell][static_cast<std::size_t>(voxel_classes[i])];
      if (votes < std::numeric_limits<uint16_t>::max()) ++votes;
    }
  }
}

EpochCells EpochGrid::cells(double min_cell_fill) const {
  EpochCells out;
  out.epochs = epochs_;
  out.cell_size_m = cell_size_m_;
  // A hair under the share asked for: float sums of voxel faces that equal it pass.
  const double min_area_m2 = min_cell_fill * cell_size_m_ * cell_size_m_ * (1 - 1e-6);
  std::vector<float> temperatures(epochs_);
  std::vector<uint32_t> counts(epochs_);
  grid_.for_each([&](uint32_t cell, const geometry::VoxelKey& key, const geometry::NoContents&) {
    bool any = false;
    double weight = 0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    for (std::size_t e = 0; e < epochs_; ++e) {
      const std::size_t at = std::size_t(cell) * epochs_ + e;
      const EpochSums& s = sums_[at];
      counts[e] = s.voxels;
      temperatures[e] = std::numeric_limits<float>::quiet_NaN();
      if (s.voxels == 0 || s.area_m2 < min_area_m2 || !(s.weight > 0)) continue;
      temperatures[e] = s.weighted_temperature_c / s.weight;
      weight += s.weight;
      position += position_[at].weighted_m;
      any = true;
    }
    if (!any) return;
    out.key.push_back(key);
    out.position_m.push_back((position / weight).cast<float>());
    out.temperature_c.insert(out.temperature_c.end(), temperatures.begin(), temperatures.end());
    out.voxels.insert(out.voxels.end(), counts.begin(), counts.end());
    std::optional<segment::SurfaceClass> surface_class;
    if (voting_) {
      const ClassVotes& v = votes_[cell];
      const auto most = std::max_element(v.begin(), v.end());  // the first of equal counts
      if (*most > 0) surface_class = static_cast<segment::SurfaceClass>(most - v.begin());
    }
    out.surface_class.push_back(surface_class);
  });
  return out;
}

}  // namespace thermolio::analyze::epochs
