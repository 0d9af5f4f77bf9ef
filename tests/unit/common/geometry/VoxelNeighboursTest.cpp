// neighbour_offsets: the sizes, own voxel first, then faces, edges, corners, each offset once; and refusals.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <stdexcept>
#include <tuple>

#include "common/geometry/VoxelNeighbours.hpp"

namespace thermolio::geometry {
namespace {

int nonzero(const VoxelKey& o) { return (o.x != 0) + (o.y != 0) + (o.z != 0); }

TEST(VoxelNeighbours, OwnVoxelThenFacesEdgesCornersEachOnce) {
  for (const int cells : {1, 7, 19, 27}) {
    const std::vector<VoxelKey> offsets = neighbour_offsets(cells);
    ASSERT_EQ(offsets.size(), std::size_t(cells));
    EXPECT_EQ(offsets[0], (VoxelKey{0, 0, 0}));
    std::set<std::tuple<int, int, int>> seen;
    for (std::size_t i = 0; i < offsets.size(); ++i) {
      const VoxelKey& o = offsets[i];
      EXPECT_LE(std::abs(o.x) + std::abs(o.y) + std::abs(o.z), 3);
      EXPECT_TRUE(seen.insert({o.x, o.y, o.z}).second) << "offset twice";
      if (i > 0) {
        EXPECT_GE(nonzero(o), nonzero(offsets[i - 1])) << "faces, then edges, then corners";
      }
    }
    const int max_nonzero = cells == 1 ? 0 : cells == 7 ? 1 : cells == 19 ? 2 : 3;
    EXPECT_EQ(nonzero(offsets.back()), max_nonzero);
  }
}

TEST(VoxelNeighbours, RefusesOtherSizesByValue) {
  for (const int cells : {0, 2, 8, 26, 28, -7}) {
    try {
      neighbour_offsets(cells);
      ADD_FAILURE() << cells << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::to_string(cells)), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace thermolio::geometry
