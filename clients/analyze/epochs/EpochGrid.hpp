#pragma once
// The common grid the epochs of a structure are compared in: cubes of cell_size_m in the reference session's
// frame. Each session's voxels are taken into that frame (its transform) and fall into cells; per cell and
// epoch the temperature is the weighted mean of the epoch's voxels in it (weights: the voxels' sums of
// observation quality weights, as the fusion weighs its observations). A cell takes the structural class most
// of the reference's classified voxels in it have. Single-threaded, no I/O.
//
//   EpochGrid grid(4, 0.05);
//   grid.add(0, reference_voxels, Eigen::Isometry3d::Identity(), reference_classes);
//   grid.add(1, other_voxels, T_reference_other);
//   const EpochCells cells = grid.cells(0.5);
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "clients/analyze/segment/SurfaceClass.hpp"
#include "common/fusion/VoxelRecord.hpp"
#include "common/geometry/VoxelGrid.hpp"

namespace thermolio::analyze::epochs {

// Every cell any epoch saw, with each epoch's temperature there. Positions in the reference frame, metres.
struct EpochCells {
  std::size_t epochs = 0;
  double cell_size_m = 0;
  std::vector<geometry::VoxelKey> key;  // per cell: floor(position / cell_size_m) in the reference frame
  // Per cell: the weighted mean position of the voxels of every epoch that holds a temperature there.
  std::vector<Eigen::Vector3f> position_m;
  // Per cell and epoch ([cell * epochs + epoch]): the temperature, NaN where the epoch has none (no voxel,
  // or too little of it); the voxels of the epoch that fell in.
  std::vector<float> temperature_c;
  std::vector<uint32_t> voxels;
  // Per cell: the class of most of the classified voxels in it; nullopt when none was classified.
  std::vector<std::optional<segment::SurfaceClass>> surface_class;

  std::size_t size() const { return position_m.size(); }
  float temperature(std::size_t cell, std::size_t epoch) const {
    return temperature_c[cell * epochs + epoch];
  }
  bool seen(std::size_t cell, std::size_t epoch) const { return !std::isnan(temperature(cell, epoch)); }
};

class EpochGrid {
 public:
  // Throws std::invalid_argument for no epochs or a cell size that is not positive and finite.
  EpochGrid(std::size_t epochs, double cell_size_m);

  // Adds epoch `epoch`'s voxels (positions in its own frame), taken into the reference frame by
  // T_reference_epoch. Voxels without a finite position or temperature are skipped. `voxel_classes`, when not
  // empty, holds a class per voxel (the segmentation of the reference's map) for the cells to vote with.
  // An epoch may be added in several parts. Throws std::invalid_argument for an epoch out of range or a class
  // list of another length than the voxels.
  void add(std::size_t epoch, std::span<const fusion::VoxelRecord> voxels,
           const Eigen::Isometry3d& T_reference_epoch,
           std::span<const segment::SurfaceClass> voxel_classes = {});

  // The cells holding at least one epoch's temperature; an epoch holds one where its voxels cover at least
  // min_cell_fill of a cell face (EpochsConfig::min_cell_fill; a voxel without a size covers the whole face).
  // Cells in the order they were first filled.
  EpochCells cells(double min_cell_fill) const;

  std::size_t epochs() const { return epochs_; }
  double cell_size_m() const { return cell_size_m_; }

 private:
  // Per cell and epoch; floats hold a few hundred voxels' sums of 10-40 degC to well under 1 mK.
  struct EpochSums {
    float weight = 0, weighted_temperature_c = 0;
    float area_m2 = 0;  // sum of the voxels' faces, voxel_size_m^2
    uint32_t voxels = 0;
  };
  struct PositionSums {
    Eigen::Vector3d weighted_m = Eigen::Vector3d::Zero();
  };
  using ClassVotes = std::array<uint16_t, segment::kSurfaceClassCount>;

  std::size_t epochs_;
  double cell_size_m_;
  geometry::VoxelGrid<geometry::NoContents> grid_;
  std::vector<EpochSums> sums_;         // [cell * epochs + epoch]
  std::vector<PositionSums> position_;  // [cell * epochs + epoch]
  bool voting_ = false;                 // a class list came: votes_ holds a ClassVotes per cell
  std::vector<ClassVotes> votes_;
};

}  // namespace thermolio::analyze::epochs
