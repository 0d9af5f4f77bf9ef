// EpochGrid: voxels of known temperature on known surfaces, in the reference frame or in another one with
// the transform between them; cells and their weighted means worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "clients/analyze/epochs/EpochGrid.hpp"
#include "clients/analyze/epochs/EpochStatistics.hpp"

namespace thermolio::analyze::epochs {
namespace {

using segment::SurfaceClass;

fusion::VoxelRecord grid_voxel(const Eigen::Vector3d& p, double temperature_c, float weight = 1) {
  fusion::VoxelRecord v;
  v.position_m = p.cast<float>();
  v.temperature_c = static_cast<float>(temperature_c);
  v.weight_sum = weight;
  v.observations = 1;
  v.voxel_size_m = 0.02f;
  return v;
}

// A 2 m x 1 m wall in the x-z plane (y = 3) on a 2 cm grid, each voxel at temperature_c(p). The voxels sit
// 5 mm into their 2 cm squares, so that none lies on a 5 cm cell's face (0.005 + 0.02 i is never a multiple
// of 0.05).
std::vector<fusion::VoxelRecord> wall_voxels(
    const std::function<double(const Eigen::Vector3d&)>& temperature_c) {
  std::vector<fusion::VoxelRecord> out;
  for (int i = 0; i < 100; ++i)
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d p(0.005 + 0.02 * i, 3.003, 0.005 + 0.02 * k);
      out.push_back(grid_voxel(p, temperature_c(p)));
    }
  return out;
}

TEST(EpochGrid, ACellHoldsTheWeightedMeanOfEachEpochsVoxels) {
  EpochGrid grid(2, 0.05);
  const std::vector<fusion::VoxelRecord> first{grid_voxel({0.01, 0.01, 0.01}, 10.0, 1),
                                               grid_voxel({0.03, 0.02, 0.04}, 20.0, 3)};
  const std::vector<fusion::VoxelRecord> second{grid_voxel({0.02, 0.02, 0.02}, 15.0, 2),
                                                grid_voxel({0.04, 0.01, 0.01}, 16.0, 2)};
  grid.add(0, first, Eigen::Isometry3d::Identity());
  grid.add(1, second, Eigen::Isometry3d::Identity());
  const EpochCells cells = grid.cells(0);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_NEAR(cells.temperature(0, 0), 17.5, 1e-5);  // (1 * 10 + 3 * 20) / 4
  EXPECT_NEAR(cells.temperature(0, 1), 15.5, 1e-5);
  EXPECT_EQ(cells.voxels[0], 2u);
  EXPECT_EQ(cells.voxels[1], 2u);
  // The position: every epoch's voxels, weighted alike.
  const Eigen::Vector3f expected =
      ((1 * Eigen::Vector3f(0.01f, 0.01f, 0.01f) + 3 * Eigen::Vector3f(0.03f, 0.02f, 0.04f) +
        2 * Eigen::Vector3f(0.02f, 0.02f, 0.02f) + 2 * Eigen::Vector3f(0.04f, 0.01f, 0.01f)) /
       8);
  EXPECT_LT((cells.position_m[0] - expected).norm(), 1e-6);
}

TEST(EpochGrid, AVoxelWithoutWeightsCountsItsObservations) {
  EpochGrid grid(1, 0.05);
  fusion::VoxelRecord a = grid_voxel({0.01, 0.01, 0.01}, 10.0, 0),
                      b = grid_voxel({0.02, 0.01, 0.01}, 20.0, 0);
  a.observations = 3;
  b.observations = 1;
  const std::vector<fusion::VoxelRecord> voxels{a, b};
  grid.add(0, voxels, Eigen::Isometry3d::Identity());
  EXPECT_NEAR(grid.cells(0).temperature(0, 0), 12.5, 1e-5);
}

// 2 cm voxels in a 5 cm cell: each covers 0.16 of the cell's face.
TEST(EpochGrid, AnEpochCoveringTooLittleOfACellHoldsNoTemperatureThere) {
  EpochGrid grid(2, 0.05);
  const std::vector<fusion::VoxelRecord> two{grid_voxel({0.01, 0.01, 0.01}, 10.0),
                                             grid_voxel({0.02, 0.01, 0.01}, 12.0)};
  const std::vector<fusion::VoxelRecord> one{grid_voxel({0.01, 0.02, 0.01}, 14.0)};
  grid.add(0, two, Eigen::Isometry3d::Identity());
  grid.add(1, one, Eigen::Isometry3d::Identity());
  const EpochCells strict = grid.cells(0.3);
  ASSERT_EQ(strict.size(), 1u);
  EXPECT_TRUE(strict.seen(0, 0));
  EXPECT_FALSE(strict.seen(0, 1));
  EXPECT_TRUE(std::isnan(strict.temperature(0, 1)));
  EXPECT_EQ(strict.voxels[1], 1u);           // counted, though too few
  EXPECT_TRUE(grid.cells(0.16).seen(0, 1));  // exactly one voxel's face
  EXPECT_TRUE(grid.cells(0).seen(0, 1));
  // A cell no epoch covers enough of is no cell.
  EXPECT_EQ(grid.cells(0.5).size(), 0u);
}

TEST(EpochGrid, AVoxelWithoutASizeCoversTheWholeCellFace) {
  EpochGrid grid(1, 0.05);
  fusion::VoxelRecord v = grid_voxel({0.01, 0.01, 0.01}, 10.0);
  v.voxel_size_m = 0;  // an imported cloud
  const std::vector<fusion::VoxelRecord> voxels{v};
  grid.add(0, voxels, Eigen::Isometry3d::Identity());
  EXPECT_TRUE(grid.cells(1.0).seen(0, 0));
}

TEST(EpochGrid, NonFiniteVoxelsAreSkipped) {
  EpochGrid grid(1, 0.05);
  const std::vector<fusion::VoxelRecord> voxels{grid_voxel({std::nan(""), 0, 0}, 10.0),
                                                grid_voxel({0, 0, 0}, std::nan("")),
                                                grid_voxel({0.01, 0.01, 0.01}, 11.0)};
  grid.add(0, voxels, Eigen::Isometry3d::Identity());
  const EpochCells cells = grid.cells(0);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_NEAR(cells.temperature(0, 0), 11.0, 1e-6);
}

// The same wall seen at two times, +1.5 degC on its left half and -0.5 on its right: every cell pairs up and
// the dT is the construction's.
TEST(EpochGrid, SameFrameEpochsPairEveryCellAndGiveTheirDifference) {
  const auto morning = [](const Eigen::Vector3d& p) { return 12.0 + 2.0 * p.z(); };
  const auto evening = [&](const Eigen::Vector3d& p) { return morning(p) + (p.x() < 1.0 ? 1.5 : -0.5); };
  EpochGrid grid(2, 0.05);
  grid.add(0, wall_voxels(morning), Eigen::Isometry3d::Identity());
  grid.add(1, wall_voxels(evening), Eigen::Isometry3d::Identity());
  const EpochCells cells = grid.cells(0.5);
  EXPECT_EQ(cells.size(), 40u * 20u);  // 2 m x 1 m of 5 cm cells, each filled well over half
  const PairComparison p = compare_pair(cells, 0, 1, 1);
  ASSERT_EQ(p.cells.size(), cells.size());
  for (std::size_t i = 0; i < p.cells.size(); ++i) {
    const double x = cells.position_m[p.cells[i]].x();
    EXPECT_NEAR(p.delta_c[i], x < 1.0 ? 1.5 : -0.5, 1e-4) << "cell at x = " << x;
  }
  EXPECT_NEAR(p.all.delta_c.mean, 0.5, 1e-4);
  EXPECT_NEAR(p.all.delta_c.rms, std::sqrt((1.5 * 1.5 + 0.5 * 0.5) / 2), 1e-4);
}

// The second epoch's map in its own frame (rotated 40 degrees about z and tilted, moved 3 m): with the
// transform into the reference frame its voxels fall into the reference's cells; without it, hardly any.
TEST(EpochGrid, ATransformTakesAnEpochIntoTheReferenceCells) {
  const auto temperature = [](const Eigen::Vector3d& p) { return 10.0 + p.x() - 0.5 * p.z(); };
  const std::vector<fusion::VoxelRecord> reference = wall_voxels(temperature);
  Eigen::Isometry3d T_reference_other = Eigen::Isometry3d::Identity();
  T_reference_other.linear() =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  T_reference_other.translation() = Eigen::Vector3d(3.0, -1.0, 0.2);
  std::vector<fusion::VoxelRecord> other =
      wall_voxels([&](const Eigen::Vector3d& p) { return temperature(p) + 2.0; });
  for (fusion::VoxelRecord& v : other)
    v.position_m = (T_reference_other.inverse() * v.position_m.cast<double>()).cast<float>();

  EpochGrid aligned(2, 0.05);
  aligned.add(0, reference, Eigen::Isometry3d::Identity());
  aligned.add(1, other, T_reference_other);
  const EpochCells cells = aligned.cells(0);
  EXPECT_EQ(cells.size(), 800u);
  const PairComparison p = compare_pair(cells, 0, 1, 1);
  EXPECT_EQ(p.cells.size(), 800u);
  EXPECT_NEAR(p.all.delta_c.mean, 2.0, 1e-3);
  EXPECT_LT(p.all.delta_c.max - p.all.delta_c.min, 2e-3);

  EpochGrid unaligned(2, 0.05);
  unaligned.add(0, reference, Eigen::Isometry3d::Identity());
  unaligned.add(1, other, Eigen::Isometry3d::Identity());
  EXPECT_EQ(compare_pair(unaligned.cells(0), 0, 1, 1).cells.size(), 0u);
}

// A registration error below the cell size moves some voxels into the neighbouring cells; the dT of a smooth
// field stays right, and most cells still pair.
TEST(EpochGrid, ASmallRegistrationErrorStillPairsMostCells) {
  const auto temperature = [](const Eigen::Vector3d& p) { return 15.0 + 0.8 * p.x(); };
  std::vector<fusion::VoxelRecord> shifted =
      wall_voxels([&](const Eigen::Vector3d& p) { return temperature(p) + 1.0; });
  for (fusion::VoxelRecord& v : shifted) v.position_m += Eigen::Vector3f(0.012f, 0.004f, -0.008f);
  EpochGrid grid(2, 0.05);
  grid.add(0, wall_voxels(temperature), Eigen::Isometry3d::Identity());
  grid.add(1, shifted, Eigen::Isometry3d::Identity());
  const PairComparison p = compare_pair(grid.cells(0), 0, 1, 1);
  EXPECT_GE(p.cells.size(), 780u);
  // A 1.2 cm shift at 0.8 degC/m: under 0.01 degC per cell.
  EXPECT_NEAR(p.all.delta_c.mean, 1.0, 0.02);
  EXPECT_LT(p.all.delta_c.rms - 1.0, 0.02);
}

TEST(EpochGrid, ACellTakesTheClassMostOfItsReferenceVoxelsHave) {
  EpochGrid grid(2, 0.05);
  const std::vector<fusion::VoxelRecord> reference{
      grid_voxel({0.01, 0.01, 0.01}, 10), grid_voxel({0.02, 0.01, 0.01}, 10),
      grid_voxel({0.03, 0.01, 0.01}, 10), grid_voxel({0.11, 0.01, 0.01}, 10)};
  const std::vector<SurfaceClass> classes{SurfaceClass::kWindow, SurfaceClass::kWall, SurfaceClass::kWindow,
                                          SurfaceClass::kGround};
  grid.add(0, reference, Eigen::Isometry3d::Identity(), classes);
  // A cell only the second epoch saw has no class.
  const std::vector<fusion::VoxelRecord> other{grid_voxel({0.02, 0.02, 0.02}, 11),
                                               grid_voxel({0.51, 0.01, 0.01}, 11)};
  grid.add(1, other, Eigen::Isometry3d::Identity());
  const EpochCells cells = grid.cells(0);
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells.surface_class[0], SurfaceClass::kWindow);
  EXPECT_EQ(cells.surface_class[1], SurfaceClass::kGround);
  EXPECT_FALSE(cells.surface_class[2].has_value());
}

TEST(EpochGrid, RefusesWhatItCannotHold) {
  EXPECT_THROW(EpochGrid(0, 0.05), std::invalid_argument);
  EXPECT_THROW(EpochGrid(2, 0.0), std::invalid_argument);
  EXPECT_THROW(EpochGrid(2, std::nan("")), std::invalid_argument);
  EpochGrid grid(2, 0.05);
  const std::vector<fusion::VoxelRecord> voxels{grid_voxel({0, 0, 0}, 10)};
  EXPECT_THROW(grid.add(2, voxels, Eigen::Isometry3d::Identity()), std::invalid_argument);
  const std::vector<SurfaceClass> two{SurfaceClass::kWall, SurfaceClass::kWall};
  EXPECT_THROW(grid.add(0, voxels, Eigen::Isometry3d::Identity(), two), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::analyze::epochs
