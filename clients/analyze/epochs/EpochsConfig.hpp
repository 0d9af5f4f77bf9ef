#pragma once
// The tunables of the epoch comparison (`thermolio-analyze epochs`), declared once with their defaults, units
// and ranges (config::key: the command's --set KEY=VALUE and its help read them).
#include <cstdint>

#include "common/config/Key.hpp"

namespace thermolio::analyze::epochs {

struct EpochsConfig {
  // The common grid in the reference session's frame. Coarser than the maps' 2 cm voxels so that a
  // registration error of a centimetre or two still puts both epochs' voxels of a surface patch in one cell.
  double cell_size_m = config::key(&cell_size_m, "cell_size_m", 0.05, {0.005, 1.0},
                                   "Edge of the common cells the epochs are compared in, m");
  // An epoch holds a temperature in a cell when its voxels there cover at least this share of a cell face
  // (the sum of their voxel_size_m^2 over cell_size_m^2; a flat surface crossing the cell covers about 1, two
  // layers of voxels more). Less is a surface's edge, a corner or a grazing glimpse: a mix of surfaces, or
  // the few voxels of a far view, whose temperature says less of the cell than its neighbours' do.
  // Scale-free: at 5 cm cells of 2 cm voxels 0.5 asks for 4 voxels, at 2 cm cells for 1.
  double min_cell_fill =
      config::key(&min_cell_fill, "min_cell_fill", 0.5, {0.0, 10.0},
                  "Least share of a cell face an epoch's voxels must cover for the cell to "
                  "hold that epoch's temperature");
  // Per class statistics and curves need enough cells to mean something.
  int min_class_cells = config::key(&min_class_cells, "min_class_cells", 50, {1, 100000000},
                                    "Fewest cells of a component class for its statistics and curve");
};

}  // namespace thermolio::analyze::epochs
