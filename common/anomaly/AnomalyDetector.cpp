#include "common/anomaly/AnomalyDetector.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/anomaly/AnomalyMeasure.hpp"
#include "common/anomaly/SurfaceBackground.hpp"
#include "common/anomaly/SurfacePatches.hpp"
#include "common/geometry/VoxelGrid.hpp"
#include "common/geometry/VoxelNeighbours.hpp"

namespace thermolio::anomaly {

std::string_view to_string(AnomalyKind kind) {
  switch (kind) {
    case AnomalyKind::kMoisture:
      return "moisture";
    case AnomalyKind::kCrack:
      return "crack";
    case AnomalyKind::kDelamination:
      return "delamination";
    case AnomalyKind::kThermalBridge:
      return "thermal_bridge";
    case AnomalyKind::kUnknown:
      break;
  }
  return "unknown";
}

namespace {

using geometry::VoxelKey;
constexpr std::int32_t kNone = -1;
constexpr double kGrowFraction =
    0.25;  // clusters grow down to this fraction of their peak (edge width: 25..75 %)
constexpr std::size_t kMinCoreVoxels = 4;
// The patches are also indexed by blocks of this many cells per axis: a background gathers its patches from
// a few blocks instead of looking up every cell of its sphere.
constexpr int kBlockCells = 4;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

float median_of(std::vector<float>& values) {
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

// Equal bit for bit (NaN equals NaN): "unchanged" means the next stage would compute the same.
bool same(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::int32_t floor_div(std::int32_t a, std::int32_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

VoxelKey key_of(const Eigen::Vector3f& p, double size_m) {
  return geometry::voxel_key_of_scaled(Eigen::Vector3d(p.cast<double>() / size_m));
}

// Voxels in the order a cluster's seeds are tried: strongest first, then by position (any tie-break that
// does not depend on the input's order would do).
struct SeedOrder {
  std::span<const float> residual;
  std::span<const SurfaceVoxel> voxels;
  bool operator()(std::uint32_t a, std::uint32_t b) const {
    const float ma = std::abs(residual[a]), mb = std::abs(residual[b]);
    if (ma != mb) return ma > mb;
    if (position_before(voxels[a].position_m, voxels[b].position_m)) return true;
    if (position_before(voxels[b].position_m, voxels[a].position_m)) return false;
    return a < b;
  }
};

}  // namespace

struct IncrementalAnomalyDetector::State {
  State(const AnomalyConfig& c, double voxel_m);

  // --- configuration, derived
  AnomalyConfig config;
  double voxel_size_m, cell_size_m, reflection_cell_m;
  int background_reach;  // cells: a background's sphere, in cell offsets (squared norm <= reach^2)
  int edge_reach;        // cells whose voxels can make a voxel an edge
  double cos_same;
  // The lowest |dT| a cluster can claim: a core voxel is beyond min_detection_delta_c, a grown one beyond
  // kGrowFraction of a peak of at least min_report_delta_c (weaker clusters do not grow). Regions are the
  // connected same-sign voxels beyond it.
  double region_threshold_c;
  std::vector<VoxelKey> offsets27;

  // --- voxels, by the caller's index
  std::vector<SurfaceVoxel> voxel;
  std::vector<std::uint8_t> alive, edge, clutter_counted, reflection_counted;
  std::vector<std::int32_t> next_in_key, patch_of;
  geometry::VoxelGrid<std::int32_t> key_heads;  // map-voxel key -> first voxel (chained by next_in_key)
  struct Pass {
    std::vector<float> residual, noise, background;
    std::vector<std::uint8_t> examined;
    std::vector<std::int32_t> region;
  };
  Pass pass[2];
  // The dT of the reflection each voxel was set aside with, by the first and the second pass; NaN: none.
  std::vector<float> reflection1, reflection2;
  std::vector<std::uint32_t> visit_stamp;  // scratch: visited in this stage when == stamp
  std::uint32_t stamp = 0;
  std::vector<std::int32_t> owner;         // scratch for clustering, kNone between uses
  std::size_t count = 0, index_bound = 0;  // voxels held; 1 + the largest index set
  // Changes not yet examined.
  std::vector<std::uint8_t> pending_kind;  // 0 none, 1 set, 2 erase
  std::vector<SurfaceVoxel> pending_value;
  std::vector<std::uint32_t> pending;

  // --- cells and their planes
  struct Cell {
    std::vector<std::uint32_t> voxels;
    std::int32_t patch[2] = {kNone, kNone};
    bool refit = false, nearby = false;  // in this update: fitted again / within edge_reach of such a cell
  };
  geometry::VoxelGrid<Cell> cells;
  geometry::VoxelGrid<std::uint32_t> clutter;  // clutter voxels per edge_margin_m cell
  struct Patch {
    geometry::Plane plane;
    VoxelKey cell;
    std::vector<std::uint32_t> members;
    // The patches of its own surface within background_radius_m (itself included): what its background reads
    // and, the relation being symmetric, whose backgrounds read it.
    std::vector<std::uint32_t> surface;
    float median[2] = {0, 0}, mad[2] = {0, 0};
    std::uint32_t examined[2] = {0, 0};
    PatchBackground background[2];
    std::uint32_t examined_voxels = 0;  // of the second pass, and their area
    double examined_area_m2 = 0;
    bool alive = false, area_stale = false;
    std::uint32_t mark = 0;  // scratch stamp
  };
  std::vector<Patch> patches;
  std::vector<std::uint32_t> free_patches;
  std::size_t live_patches = 0;
  // In this update: patches fitted, and old patches whose surface lost a patch to a refit.
  std::vector<std::uint32_t> new_patches, bereaved_patches;
  geometry::VoxelGrid<std::vector<std::uint32_t>> blocks;

  // --- regions (per pass) and what their clusters gave
  struct Region {
    std::vector<std::uint32_t> voxels;
    std::vector<SetAside> set_aside;
    std::vector<std::uint32_t> marked;      // voxels set aside as a reflection
    std::vector<std::uint32_t> candidates;  // second pass: into candidates
    bool alive = false;
  };
  std::vector<Region> regions[2];
  std::vector<std::uint32_t> free_regions[2];
  struct Candidate {
    Anomaly anomaly;
    bool near_reflection = false, alive = false;
  };
  std::vector<Candidate> candidates;
  std::vector<std::uint32_t> free_candidates, new_candidates;
  geometry::VoxelGrid<std::uint32_t> reflection_cells;  // marked voxels per reflection_cell_m cell
  std::vector<VoxelKey> toggled_reflection_cells;       // became empty or occupied in this update
  // First-pass reflection marks touched in this update and their value before.
  std::vector<std::uint32_t> reflection1_touched;
  std::vector<float> reflection1_before;
  std::vector<std::uint32_t> reflection1_touch_stamp;
  std::uint32_t update_number = 0;

  std::vector<Anomaly> reported;
  std::vector<Eigen::AlignedBox3d> changed_region;
  ExaminationWork work;

  // ---
  void grow_to(std::size_t n);
  VoxelKey map_key(std::uint32_t i) const { return key_of(voxel[i].position_m, voxel_size_m); }
  VoxelKey cell_key(std::uint32_t i) const { return surface_cell_of(voxel[i].position_m, cell_size_m); }
  VoxelKey margin_key(std::uint32_t i) const { return key_of(voxel[i].position_m, config.edge_margin_m); }
  VoxelKey reflection_key(std::uint32_t i) const { return key_of(voxel[i].position_m, reflection_cell_m); }
  template <typename F>
  void for_each_neighbour(std::uint32_t i, F&& f) const {
    const VoxelKey k = map_key(i);
    for (const VoxelKey& o : offsets27) {
      const auto index = key_heads.find(k + o);
      if (index == geometry::VoxelGrid<std::int32_t>::kNone) continue;
      for (std::int32_t j = key_heads[index]; j != kNone; j = next_in_key[static_cast<std::size_t>(j)])
        f(static_cast<std::uint32_t>(j));
    }
  }
  template <typename F>
  void for_each_patch_near(const VoxelKey& cell, F&& f) const;
  bool same_surface(const Patch& a, const Patch& b) const;
  bool active(std::uint32_t i, int p) const {
    return pass[p].examined[i] && std::abs(pass[p].residual[i]) >= region_threshold_c;
  }

  void link(std::uint32_t i);
  void unlink(std::uint32_t i);
  void retract(std::uint32_t i, std::vector<std::uint32_t> (&hit)[2]);
  void count_reflection(std::uint32_t i, bool counted);
  void touch_reflection1(std::uint32_t i);
  void refit(std::vector<std::uint32_t>& refit_cells);
  std::uint32_t new_patch();
  void remove_patch(std::uint32_t id);
  void mark_edges(std::uint32_t cell_index);
  bool remeasure(std::uint32_t patch, int p);
  PatchBackground background(std::uint32_t patch, int p) const;
  bool examine(std::uint32_t i, int p, bool forced);
  void discard(std::uint32_t region, int p, std::vector<std::uint32_t>& seeds);
  void cluster(std::uint32_t region, int p);
  bool near_reflection(const Anomaly& a) const;
  void run_pass(int p, const std::vector<std::uint32_t>& nearby_cells, std::vector<std::uint32_t>& hit);
  ExaminationWork update();
};

IncrementalAnomalyDetector::State::State(const AnomalyConfig& c, double voxel_m)
    : config(c),
      voxel_size_m(voxel_m),
      cell_size_m(c.cell_size_m),
      reflection_cell_m(std::max(c.reflection_margin_m, voxel_m)),
      background_reach(static_cast<int>(std::ceil(c.background_radius_m / c.cell_size_m)) + 1),
      edge_reach(std::max(1, static_cast<int>(std::ceil(2 * c.edge_margin_m / c.cell_size_m)))),
      cos_same(std::cos(c.same_surface_angle_deg * M_PI / 180.0)),
      region_threshold_c(std::min(c.min_detection_delta_c, kGrowFraction * c.min_report_delta_c)),
      offsets27(geometry::neighbour_offsets(27)) {}

void IncrementalAnomalyDetector::State::grow_to(std::size_t needed) {
  index_bound = std::max(index_bound, needed);
  if (needed <= voxel.size()) return;
  const std::size_t n =
      std::max(needed, voxel.size() + voxel.size() / 2);  // a slack: one resize, not one a voxel
  voxel.resize(n);
  alive.resize(n, 0), edge.resize(n, 0), clutter_counted.resize(n, 0), reflection_counted.resize(n, 0);
  next_in_key.resize(n, kNone), patch_of.resize(n, kNone);
  for (Pass& ps : pass) {
    ps.residual.resize(n, 0.0f), ps.noise.resize(n, 0.0f), ps.background.resize(n, 0.0f);
    ps.examined.resize(n, 0), ps.region.resize(n, kNone);
  }
  reflection1.resize(n, kNaN), reflection2.resize(n, kNaN), reflection1_before.resize(n, kNaN);
  reflection1_touch_stamp.resize(n, 0), visit_stamp.resize(n, 0), owner.resize(n, kNone);
  pending_kind.resize(n, 0), pending_value.resize(n);
}

void IncrementalAnomalyDetector::State::link(std::uint32_t i) {
  const auto [index, created] = key_heads.insert(map_key(i));
  if (created) key_heads[index] = kNone;
  next_in_key[i] = key_heads[index];
  key_heads[index] = static_cast<std::int32_t>(i);
}

void IncrementalAnomalyDetector::State::unlink(std::uint32_t i) {
  const auto index = key_heads.find(map_key(i));
  std::int32_t* p = &key_heads[index];
  while (*p != static_cast<std::int32_t>(i)) p = &next_in_key[static_cast<std::size_t>(*p)];
  *p = next_in_key[i];
  if (key_heads[index] == kNone) key_heads.erase(index);
}

// A voxel counts in the reflection cells while either pass has it set aside as a reflection.
void IncrementalAnomalyDetector::State::count_reflection(std::uint32_t i, bool counted) {
  if (counted == (reflection_counted[i] != 0)) return;
  reflection_counted[i] = counted;
  const VoxelKey k = reflection_key(i);
  if (counted) {
    const auto [index, created] = reflection_cells.insert(k);
    if (created) reflection_cells[index] = 0, toggled_reflection_cells.push_back(k);
    ++reflection_cells[index];
  } else {
    const auto index = reflection_cells.find(k);
    if (--reflection_cells[index] == 0) reflection_cells.erase(index), toggled_reflection_cells.push_back(k);
  }
}

void IncrementalAnomalyDetector::State::touch_reflection1(std::uint32_t i) {
  if (reflection1_touch_stamp[i] == update_number) return;
  reflection1_touch_stamp[i] = update_number;
  reflection1_before[i] = reflection1[i];
  reflection1_touched.push_back(i);
}

// Takes voxel i (alive) out of every structure that depends on its position, before it changes or goes.
void IncrementalAnomalyDetector::State::retract(std::uint32_t i, std::vector<std::uint32_t> (&hit)[2]) {
  const auto cell_index = cells.find(cell_key(i));
  Cell& cell = cells[cell_index];
  cell.refit = true;
  cell.voxels.erase(std::find(cell.voxels.begin(), cell.voxels.end(), i));
  unlink(i);
  if (clutter_counted[i]) {
    const auto index = clutter.find(margin_key(i));
    if (--clutter[index] == 0) clutter.erase(index);
    clutter_counted[i] = 0;
  }
  count_reflection(i, false);
  for (int p = 0; p < 2; ++p) {
    Pass& ps = pass[p];
    if (ps.region[i] != kNone) hit[p].push_back(static_cast<std::uint32_t>(ps.region[i]));
    ps.examined[i] = 0, ps.residual[i] = 0, ps.noise[i] = 0, ps.background[i] = 0;
  }
  alive[i] = 0;
  --count;
}

std::uint32_t IncrementalAnomalyDetector::State::new_patch() {
  std::uint32_t id;
  if (!free_patches.empty()) {
    id = free_patches.back();
    free_patches.pop_back();
    patches[id] = Patch{};
  } else {
    id = static_cast<std::uint32_t>(patches.size());
    patches.emplace_back();
  }
  patches[id].alive = true;
  ++live_patches;
  return id;
}

void IncrementalAnomalyDetector::State::remove_patch(std::uint32_t id) {
  Patch& patch = patches[id];
  for (std::uint32_t m : patch.members)
    if (patch_of[m] == static_cast<std::int32_t>(id)) patch_of[m] = kNone;
  const VoxelKey b{floor_div(patch.cell.x, kBlockCells), floor_div(patch.cell.y, kBlockCells),
                   floor_div(patch.cell.z, kBlockCells)};
  const auto index = blocks.find(b);
  std::vector<std::uint32_t>& list = blocks[index];
  list.erase(std::find(list.begin(), list.end(), id));
  if (list.empty()) blocks.erase(index);
  patch = Patch{};
  free_patches.push_back(id);
  --live_patches;
}

template <typename F>
void IncrementalAnomalyDetector::State::for_each_patch_near(const VoxelKey& cell, F&& f) const {
  const int r = background_reach;
  const VoxelKey lo{floor_div(cell.x - r, kBlockCells), floor_div(cell.y - r, kBlockCells),
                    floor_div(cell.z - r, kBlockCells)};
  const VoxelKey hi{floor_div(cell.x + r, kBlockCells), floor_div(cell.y + r, kBlockCells),
                    floor_div(cell.z + r, kBlockCells)};
  for (std::int32_t bx = lo.x; bx <= hi.x; ++bx)
    for (std::int32_t by = lo.y; by <= hi.y; ++by)
      for (std::int32_t bz = lo.z; bz <= hi.z; ++bz) {
        const auto index = blocks.find({bx, by, bz});
        if (index == geometry::VoxelGrid<std::vector<std::uint32_t>>::kNone) continue;
        for (std::uint32_t q : blocks[index]) {
          const VoxelKey& c = patches[q].cell;
          const std::int64_t dx = c.x - cell.x, dy = c.y - cell.y, dz = c.z - cell.z;
          if (dx * dx + dy * dy + dz * dz <= std::int64_t{r} * r) f(q);
        }
      }
}

// SurfaceBackground's rule: within background_radius_m (and the cell sphere the gathering covers), planes
// agreeing in orientation and offset both ways.
bool IncrementalAnomalyDetector::State::same_surface(const Patch& a, const Patch& b) const {
  const std::int64_t dx = a.cell.x - b.cell.x, dy = a.cell.y - b.cell.y, dz = a.cell.z - b.cell.z;
  if (dx * dx + dy * dy + dz * dz > std::int64_t{background_reach} * background_reach) return false;
  if ((a.plane.centroid_m - b.plane.centroid_m).norm() > config.background_radius_m) return false;
  if (std::abs(a.plane.normal.dot(b.plane.normal)) < cos_same) return false;
  return std::abs(a.plane.signed_distance_m(b.plane.centroid_m)) <= config.same_surface_offset_m &&
         std::abs(b.plane.signed_distance_m(a.plane.centroid_m)) <= config.same_surface_offset_m;
}

// Fits the planes of the cells marked refit again, and keeps the clutter counts up to date.
void IncrementalAnomalyDetector::State::refit(std::vector<std::uint32_t>& refit_cells) {
  // Every old patch first: a voxel that moved between two refitted cells must not lose its new patch.
  new_patches.clear(), bereaved_patches.clear();
  ++stamp;
  for (std::uint32_t c : refit_cells) {
    Cell& cell = cells[c];
    for (std::int32_t& id : cell.patch) {
      if (id == kNone) continue;
      for (std::uint32_t q : patches[static_cast<std::size_t>(id)].surface)
        if (patches[q].mark != stamp) patches[q].mark = stamp, bereaved_patches.push_back(q);
      remove_patch(static_cast<std::uint32_t>(id)), id = kNone;
    }
  }
  // Their neighbours forget them (before their ids are reused).
  std::erase_if(bereaved_patches, [&](std::uint32_t q) { return !patches[q].alive; });
  for (std::uint32_t q : bereaved_patches)
    std::erase_if(patches[q].surface, [&](std::uint32_t x) { return !patches[x].alive; });
  std::vector<Eigen::Vector3f> positions;
  for (std::uint32_t c : refit_cells) {
    Cell& cell = cells[c];
    std::sort(cell.voxels.begin(), cell.voxels.end(), [&](std::uint32_t a, std::uint32_t b) {
      if (position_before(voxel[a].position_m, voxel[b].position_m)) return true;
      if (position_before(voxel[b].position_m, voxel[a].position_m)) return false;
      return a < b;
    });
    positions.clear();
    for (std::uint32_t v : cell.voxels) positions.push_back(voxel[v].position_m);
    const VoxelKey key = cells.key(c);
    std::vector<CellPlane> planes = fit_cell_planes(key, positions, config);
    for (std::size_t k = 0; k < planes.size(); ++k) {
      const std::uint32_t id = new_patch();
      Patch& patch = patches[id];
      patch.plane = planes[k].plane;
      patch.cell = key;
      patch.area_stale = true;
      patch.members.reserve(planes[k].members.size());
      for (std::uint32_t m : planes[k].members) {
        patch.members.push_back(cell.voxels[m]);
        patch_of[cell.voxels[m]] = static_cast<std::int32_t>(id);
      }
      const VoxelKey b{floor_div(key.x, kBlockCells), floor_div(key.y, kBlockCells),
                       floor_div(key.z, kBlockCells)};
      const auto [index, created] = blocks.insert(b);
      if (created) blocks[index].clear();
      blocks[index].push_back(id);
      cell.patch[k] = static_cast<std::int32_t>(id);
      new_patches.push_back(id);
    }
    if (config.edge_margin_m > 0)
      for (std::uint32_t v : cell.voxels) {
        const bool is_clutter = patch_of[v] == kNone;
        if (is_clutter == (clutter_counted[v] != 0)) continue;
        clutter_counted[v] = is_clutter;
        if (is_clutter) {
          const auto [index, created] = clutter.insert(margin_key(v));
          if (created) clutter[index] = 0;
          ++clutter[index];
        } else {
          const auto index = clutter.find(margin_key(v));
          if (--clutter[index] == 0) clutter.erase(index);
        }
      }
  }
  // The new patches' surfaces; an old patch gains the new ones of its own (the relation is symmetric).
  ++stamp;
  for (std::uint32_t id : new_patches) patches[id].mark = stamp;
  for (std::uint32_t id : new_patches) {
    Patch& patch = patches[id];
    for_each_patch_near(patch.cell, [&](std::uint32_t q) {
      if (!same_surface(patch, patches[q])) return;
      patch.surface.push_back(q);
      if (patches[q].mark != stamp) patches[q].surface.push_back(id);
    });
  }
  work.refitted_cells += refit_cells.size();
}

// The edges among the voxels of one cell. A voxel is an edge when another surface's plane (a patch of a
// different orientation or offset, in its cell or a neighbouring one) passes within the margin, inside that
// patch's cell grown by the margin. Clutter (a third plane in a cell: the next step of a stair; a railing's
// bars) is another surface too: voxels near a margin-sized cell holding several clutter voxels (not one stray
// return) are edges.
void IncrementalAnomalyDetector::State::mark_edges(std::uint32_t cell_index) {
  const Cell& cell = cells[cell_index];
  for (std::uint32_t v : cell.voxels) edge[v] = 0;
  const double margin = config.edge_margin_m;
  if (margin <= 0) return;
  const auto is_clutter_cell = [&](const VoxelKey& k) {
    const auto index = clutter.find(k);
    return index != geometry::VoxelGrid<std::uint32_t>::kNone &&
           2 * clutter[index] >= static_cast<std::uint32_t>(config.min_plane_voxels);
  };
  if (!clutter.empty())
    for (std::uint32_t v : cell.voxels) {
      if (patch_of[v] == kNone) continue;
      const VoxelKey k = margin_key(v);
      for (const VoxelKey& o : offsets27)
        if (is_clutter_cell(k + o)) {
          edge[v] = 1;
          break;
        }
    }
  std::vector<std::uint32_t> others;
  for (std::int32_t id : cell.patch) {
    if (id == kNone) continue;
    const Patch& patch = patches[static_cast<std::size_t>(id)];
    others.clear();
    for (const VoxelKey& o : offsets27) {
      const auto index = cells.find(patch.cell + o);
      if (index == geometry::VoxelGrid<Cell>::kNone) continue;
      for (std::int32_t q : cells[index].patch) {
        if (q == kNone || q == id) continue;
        const geometry::Plane& other = patches[static_cast<std::size_t>(q)].plane;
        const bool same_orientation = std::abs(other.normal.dot(patch.plane.normal)) >= cos_same;
        const bool same_offset =
            std::abs(other.signed_distance_m(patch.plane.centroid_m)) <= config.same_surface_offset_m;
        if (!(same_orientation && same_offset)) others.push_back(static_cast<std::uint32_t>(q));
      }
    }
    if (others.empty()) continue;
    for (std::uint32_t v : patch.members) {
      if (edge[v]) continue;
      const Eigen::Vector3d x = voxel[v].position_m.cast<double>();
      for (std::uint32_t q : others) {
        const Patch& other = patches[q];
        if (std::abs(other.plane.signed_distance_m(x)) > margin) continue;
        const Eigen::Vector3d lo =
            geometry::voxel_centre(other.cell, cell_size_m).array() - 0.5 * cell_size_m - margin;
        const Eigen::Vector3d hi = lo.array() + cell_size_m + 2 * margin;
        if ((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all()) {
          edge[v] = 1;
          break;
        }
      }
    }
  }
}

// The patch's median and MAD over its examined members (the second pass leaves out the first one's
// reflections); true when they changed.
bool IncrementalAnomalyDetector::State::remeasure(std::uint32_t id, int p) {
  Patch& patch = patches[id];
  std::vector<float> values;
  values.reserve(patch.members.size());
  for (std::uint32_t m : patch.members)
    if (!edge[m] && (p == 0 || std::isnan(reflection1[m]))) values.push_back(voxel[m].temperature_c);
  const auto examined = static_cast<std::uint32_t>(values.size());
  float median = 0, mad = 0;
  if (!values.empty()) {
    median = median_of(values);
    for (float& v : values) v = std::abs(v - median);
    mad = median_of(values);
  }
  ++work.remeasured_patches;
  const bool changed =
      examined != patch.examined[p] || !same(median, patch.median[p]) || !same(mad, patch.mad[p]);
  patch.examined[p] = examined, patch.median[p] = median, patch.mad[p] = mad;
  return changed;
}

// SurfaceBackground: the same-surface patches within background_radius_m.
PatchBackground IncrementalAnomalyDetector::State::background(std::uint32_t id, int p) const {
  const Patch& patch = patches[id];
  if (p == 1) {
    // Where the first pass set no reflection aside, the second reads what the first read: the same result.
    const bool as_first = std::all_of(patch.surface.begin(), patch.surface.end(), [&](std::uint32_t q) {
      const Patch& o = patches[q];
      return o.examined[1] == o.examined[0] && same(o.median[1], o.median[0]) && same(o.mad[1], o.mad[0]);
    });
    if (as_first) return patch.background[0];
  }
  std::vector<std::pair<float, std::uint32_t>> medians, scatters;
  std::uint32_t support = 0;
  medians.reserve(patch.surface.size()), scatters.reserve(patch.surface.size());
  for (std::uint32_t q : patch.surface) {
    const Patch& other = patches[q];
    if (other.examined[p] == 0) continue;
    medians.emplace_back(other.median[p], other.examined[p]);
    scatters.emplace_back(other.mad[p], other.examined[p]);
    support += other.examined[p];
  }
  return background_of(medians, scatters, support, config);
}

// The voxel's dT and noise in pass p; true when they changed (or `forced`: its patch or position did).
bool IncrementalAnomalyDetector::State::examine(std::uint32_t i, int p, bool forced) {
  Pass& ps = pass[p];
  std::uint8_t examined = 0;
  float residual = 0, noise = 0, background_c = 0;
  const std::int32_t id = patch_of[i];
  if (alive[i] && id != kNone && !edge[i] && (p == 0 || std::isnan(reflection1[i])) &&
      voxel[i].mean_weight >= config.min_observation_weight) {
    const PatchBackground& bg = patches[static_cast<std::size_t>(id)].background[p];
    if (bg.valid) {
      const SurfaceVoxel& v = voxel[i];
      examined = 1;
      background_c = bg.background_c;
      residual = v.temperature_c - bg.background_c;
      const double n = std::max<double>(1.0, v.observations);
      const double std2 = double(v.temperature_std_c) * v.temperature_std_c;
      const double netd2 = config.camera_netd_c * config.camera_netd_c;
      noise = static_cast<float>(std::sqrt(double(bg.scatter_c) * bg.scatter_c + (netd2 + std2) / n));
    }
  }
  ++work.reexamined_voxels;
  if (!forced && examined == ps.examined[i] && same(residual, ps.residual[i]) && same(noise, ps.noise[i]) &&
      same(background_c, ps.background[i]))
    return false;
  if (p == 1 && examined != ps.examined[i] && id != kNone)
    patches[static_cast<std::size_t>(id)].area_stale = true;
  ps.examined[i] = examined, ps.residual[i] = residual, ps.noise[i] = noise, ps.background[i] = background_c;
  return true;
}

// Forgets a region and what its clusters gave; its voxels still beyond the threshold become seeds.
void IncrementalAnomalyDetector::State::discard(std::uint32_t id, int p, std::vector<std::uint32_t>& seeds) {
  Region& region = regions[p][id];
  if (!region.alive) return;
  for (std::uint32_t v : region.voxels)
    if (pass[p].region[v] == static_cast<std::int32_t>(id)) {
      pass[p].region[v] = kNone;
      seeds.push_back(v);
    }
  for (std::uint32_t v : region.marked) {
    if (p == 0)
      touch_reflection1(v), reflection1[v] = kNaN;
    else
      reflection2[v] = kNaN;
    if (alive[v]) count_reflection(v, !std::isnan(reflection1[v]) || !std::isnan(reflection2[v]));
  }
  for (std::uint32_t c : region.candidates) {
    Candidate& candidate = candidates[c];
    if (!candidate.near_reflection)
      changed_region.emplace_back(candidate.anomaly.min_m, candidate.anomaly.max_m), ++work.anomalies_changed;
    candidate = Candidate{};
    free_candidates.push_back(c);
  }
  region = Region{};
  free_regions[p].push_back(id);
}

// The clusters of one region (AnomalyDetector.hpp). The second pass reads the first one's reflections: a
// cluster of the same sign touching one, at least half as strong, is the rest of that reflection.
void IncrementalAnomalyDetector::State::cluster(std::uint32_t id, int p) {
  Region& region = regions[p][id];
  const Pass& e = pass[p];
  work.reclustered_voxels += region.voxels.size();
  const auto significant = [&](std::uint32_t i) {
    return e.examined[i] && std::abs(e.residual[i]) >= std::max<double>(config.min_detection_delta_c,
                                                                        config.detection_sigma * e.noise[i]);
  };
  std::vector<std::uint32_t> seeds;
  for (std::uint32_t i : region.voxels)
    if (significant(i)) seeds.push_back(i);
  if (seeds.empty()) return;
  std::sort(seeds.begin(), seeds.end(), SeedOrder{e.residual, voxel});
  std::int32_t cluster_id = 0;
  std::deque<std::uint32_t> queue;
  std::vector<std::uint32_t> core, grown;
  for (std::uint32_t seed : seeds) {
    if (owner[seed] != kNone) continue;
    const bool warm = e.residual[seed] > 0;
    const auto same_sign = [&](std::uint32_t j) { return (e.residual[j] > 0) == warm; };
    core.clear();
    owner[seed] = cluster_id;
    queue.assign(1, seed);
    while (!queue.empty()) {
      const std::uint32_t i = queue.front();
      queue.pop_front();
      core.push_back(i);
      for_each_neighbour(i, [&](std::uint32_t j) {
        if (owner[j] == kNone && significant(j) && same_sign(j)) {
          owner[j] = cluster_id;
          queue.push_back(j);
        }
      });
    }
    std::vector<double> magnitudes;
    magnitudes.reserve(core.size());
    for (std::uint32_t i : core) magnitudes.push_back(std::abs(e.residual[i]));
    const double peak = quantile(magnitudes, 0.9);
    if (core.size() < kMinCoreVoxels || peak < config.min_report_delta_c) {
      ++cluster_id;
      continue;
    }
    // Grow over the examined voxels down to kGrowFraction of the peak; note a reflection it touches.
    grown = core;
    queue.assign(core.begin(), core.end());
    const double grow_threshold = kGrowFraction * peak;
    double touched_reflection_c = 0;
    while (!queue.empty()) {
      const std::uint32_t i = queue.front();
      queue.pop_front();
      for_each_neighbour(i, [&](std::uint32_t j) {
        if (p == 1 && !std::isnan(reflection1[j]) &&
            std::abs(reflection1[j]) > std::abs(touched_reflection_c))
          touched_reflection_c = reflection1[j];
        if (owner[j] == kNone && e.examined[j] && same_sign(j) && std::abs(e.residual[j]) >= grow_threshold) {
          owner[j] = cluster_id;
          queue.push_back(j);
          grown.push_back(j);
        }
      });
    }
    ++cluster_id;
    const std::int32_t seed_patch = patch_of[seed];
    const std::optional<Eigen::Vector3d> seed_normal =
        seed_patch == kNone
            ? std::nullopt
            : std::optional<Eigen::Vector3d>(patches[static_cast<std::size_t>(seed_patch)].plane.normal);
    std::optional<Anomaly> measured = measure_cluster(grown, e.residual, e.noise, e.background, voxel,
                                                      seed_normal, seed, peak, config, voxel_size_m);
    if (!measured) continue;
    Anomaly& a = *measured;
    if (a.kind == AnomalyKind::kCrack ? a.length_m < config.min_crack_length_m
                                      : a.area_m2 < config.min_report_area_m2)
      continue;
    if (std::abs(a.delta_temperature_c) > config.max_defect_delta_c) {
      region.set_aside.push_back(
          {a.centroid_m, a.area_m2, a.delta_temperature_c, a.edge_width_m,
           "stronger than a material defect: a sun and shade boundary or a heat source"});
      continue;
    }
    // Heat spreads in a material, so a defect's contrast fades over centimetres; a sharp edge belongs to a
    // reflection or a shadow. Large sharp regions (window glass) also leave every background.
    const bool sharp = a.kind != AnomalyKind::kCrack && a.edge_width_m <= config.reflection_max_edge_width_m;
    const bool sharp_and_large = sharp && a.area_m2 >= config.reflection_min_area_m2;
    const bool rest_of_reflection = a.kind != AnomalyKind::kCrack && touched_reflection_c != 0 &&
                                    (touched_reflection_c > 0) == warm &&
                                    std::abs(a.delta_temperature_c) >= 0.5 * std::abs(touched_reflection_c);
    if (sharp || rest_of_reflection) {
      region.set_aside.push_back(
          {a.centroid_m, a.area_m2, a.delta_temperature_c, a.edge_width_m,
           sharp_and_large      ? "large region with a sharp edge: a reflection (glass, metal)"
           : rest_of_reflection ? "the rest of a reflection next to it"
                                : "a sharp edge: a reflection or a shadow, not a material defect"});
      if (sharp_and_large || rest_of_reflection)
        for (std::uint32_t i : grown) {
          if (p == 0)
            touch_reflection1(i), reflection1[i] = static_cast<float>(a.delta_temperature_c);
          else
            reflection2[i] = static_cast<float>(a.delta_temperature_c);
          region.marked.push_back(i);
          count_reflection(i, true);
        }
      continue;
    }
    if (p == 0) continue;  // the first pass only finds the reflections
    std::uint32_t c;
    if (!free_candidates.empty()) {
      c = free_candidates.back();
      free_candidates.pop_back();
    } else {
      c = static_cast<std::uint32_t>(candidates.size());
      candidates.emplace_back();
    }
    candidates[c].anomaly = std::move(a);
    candidates[c].alive = true;
    region.candidates.push_back(c);
    new_candidates.push_back(c);
  }
  for (std::uint32_t i : region.voxels) owner[i] = kNone;
}

// Reflections' borders: frames and mullions of another material, the reflection's own blurred edge. A
// cluster most of whose voxels lie within reflection_margin_m of a reflection is not reported. Cells of the
// margin's size: "within" is one cell, i.e. up to twice the margin.
bool IncrementalAnomalyDetector::State::near_reflection(const Anomaly& a) const {
  if (reflection_cells.empty() || config.reflection_margin_m <= 0) return false;
  std::size_t near = 0;
  for (std::uint32_t i : a.voxel_indices) {
    const VoxelKey k = reflection_key(i);
    for (const VoxelKey& o : offsets27)
      if (reflection_cells.find(k + o) != geometry::VoxelGrid<std::uint32_t>::kNone) {
        ++near;
        break;
      }
  }
  return 2 * near > a.voxel_indices.size();
}

// One pass: patch medians, backgrounds, dT, regions and their clusters, each as far as the changes reach.
void IncrementalAnomalyDetector::State::run_pass(int p, const std::vector<std::uint32_t>& nearby_cells,
                                                 std::vector<std::uint32_t>& hit) {
  // Medians of the patches whose members or edges may have changed.
  std::vector<std::uint32_t> remeasure_list;
  ++stamp;
  const auto note_patch = [&](std::int32_t id) {
    if (id == kNone || patches[static_cast<std::size_t>(id)].mark == stamp) return;
    patches[static_cast<std::size_t>(id)].mark = stamp;
    remeasure_list.push_back(static_cast<std::uint32_t>(id));
  };
  for (std::uint32_t c : nearby_cells)
    for (std::int32_t id : cells[c].patch) note_patch(id);
  std::vector<std::uint32_t> reflection1_changed;
  if (p == 1) {
    for (std::uint32_t v : reflection1_touched)
      if (!same(reflection1_before[v], reflection1[v])) reflection1_changed.push_back(v);
    for (std::uint32_t v : reflection1_changed)
      if (alive[v]) note_patch(patch_of[v]);
  }
  // The backgrounds that read a patch whose statistics changed, or that was fitted or went.
  std::vector<std::uint32_t> changed_patches;
  for (std::uint32_t id : remeasure_list)
    if (remeasure(id, p)) changed_patches.push_back(id);
  ++stamp;
  std::vector<std::uint32_t> background_list;
  const auto note_background = [&](std::uint32_t q) {
    if (patches[q].mark != stamp) patches[q].mark = stamp, background_list.push_back(q);
  };
  for (std::uint32_t id : bereaved_patches) note_background(id);
  for (std::uint32_t id : new_patches)
    for (std::uint32_t q : patches[id].surface) note_background(q);
  for (std::uint32_t id : changed_patches)
    for (std::uint32_t q : patches[id].surface) note_background(q);
  std::vector<std::uint32_t> examine_list;
  const std::uint32_t voxel_stamp = ++stamp;
  const auto note_voxel = [&](std::uint32_t v) {
    if (visit_stamp[v] != voxel_stamp) visit_stamp[v] = voxel_stamp, examine_list.push_back(v);
  };
  for (std::uint32_t id : background_list) {
    const PatchBackground bg = background(id, p);
    ++work.background_patches;
    if (bg == patches[id].background[p]) continue;
    patches[id].background[p] = bg;
    for (std::uint32_t v : patches[id].members) note_voxel(v);
  }
  for (std::uint32_t c : nearby_cells)
    for (std::uint32_t v : cells[c].voxels) note_voxel(v);
  for (std::uint32_t v : reflection1_changed)
    if (alive[v]) note_voxel(v);

  // dT; the regions holding a voxel whose dT changed are clustered again.
  std::vector<std::uint32_t> seeds;
  for (std::uint32_t v : examine_list) {
    const bool forced = cells[cells.find(cell_key(v))].refit;
    if (!examine(v, p, forced)) continue;
    if (pass[p].region[v] != kNone) hit.push_back(static_cast<std::uint32_t>(pass[p].region[v]));
    seeds.push_back(v);
  }
  // A cluster notes the first pass's reflections next to it.
  for (std::uint32_t v : reflection1_changed)
    for_each_neighbour(v, [&](std::uint32_t j) {
      if (!active(j, p)) return;
      if (pass[p].region[j] != kNone) hit.push_back(static_cast<std::uint32_t>(pass[p].region[j]));
      seeds.push_back(j);
    });
  for (std::uint32_t id : hit) discard(id, p, seeds);
  hit.clear();
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    const std::uint32_t seed = seeds[s];
    if (!alive[seed] || !active(seed, p) || pass[p].region[seed] != kNone) continue;
    std::uint32_t id;
    if (!free_regions[p].empty()) {
      id = free_regions[p].back();
      free_regions[p].pop_back();
    } else {
      id = static_cast<std::uint32_t>(regions[p].size());
      regions[p].emplace_back();
    }
    std::vector<std::uint32_t> voxels{seed};
    pass[p].region[seed] = static_cast<std::int32_t>(id);
    const bool warm = pass[p].residual[seed] > 0;
    for (std::size_t k = 0; k < voxels.size(); ++k)
      for_each_neighbour(voxels[k], [&](std::uint32_t j) {
        if (!active(j, p) || (pass[p].residual[j] > 0) != warm ||
            pass[p].region[j] == static_cast<std::int32_t>(id))
          return;
        // An untouched region joins this one: forget what it gave, it is clustered again as part of this.
        if (pass[p].region[j] != kNone) discard(static_cast<std::uint32_t>(pass[p].region[j]), p, seeds);
        pass[p].region[j] = static_cast<std::int32_t>(id);
        voxels.push_back(j);
      });
    regions[p][id].voxels = std::move(voxels);
    regions[p][id].alive = true;
    cluster(id, p);
  }
}

ExaminationWork IncrementalAnomalyDetector::State::update() {
  work = {};
  changed_region.clear();
  toggled_reflection_cells.clear();
  reflection1_touched.clear();
  new_candidates.clear();
  ++update_number;
  work.changed_voxels = pending.size();
  std::vector<std::uint32_t> hit[2];
  std::vector<std::uint32_t> refit_cells;
  const auto mark_refit = [&](std::uint32_t c) {
    if (!cells[c].refit) cells[c].refit = true, refit_cells.push_back(c);
  };
  for (std::uint32_t i : pending) {
    const std::uint8_t kind = pending_kind[i];
    pending_kind[i] = 0;
    if (alive[i]) {
      const auto c = cells.find(cell_key(i));
      if (!cells[c].refit) refit_cells.push_back(c);
      retract(i, hit);
    }
    if (kind != 1) continue;
    voxel[i] = pending_value[i];
    alive[i] = 1;
    ++count;
    link(i);
    const auto [c, created] = cells.insert(cell_key(i));
    if (created) cells[c] = Cell{};
    cells[c].voxels.push_back(i);
    mark_refit(c);
  }
  pending.clear();
  refit(refit_cells);
  std::vector<std::uint32_t> nearby_cells;
  for (std::uint32_t c : refit_cells) {
    const VoxelKey k = cells.key(c);
    const int r = edge_reach;
    for (int dx = -r; dx <= r; ++dx)
      for (int dy = -r; dy <= r; ++dy)
        for (int dz = -r; dz <= r; ++dz) {
          const auto n = cells.find(k + VoxelKey{dx, dy, dz});
          if (n != geometry::VoxelGrid<Cell>::kNone && !cells[n].nearby)
            cells[n].nearby = true, nearby_cells.push_back(n);
        }
  }
  for (std::uint32_t c : nearby_cells) mark_edges(c);
  run_pass(0, nearby_cells, hit[0]);
  run_pass(1, nearby_cells, hit[1]);

  // Reflection borders: the new candidates, and the old ones near a reflection cell that came or went.
  for (std::uint32_t c : new_candidates) {
    Candidate& candidate = candidates[c];
    candidate.near_reflection = near_reflection(candidate.anomaly);
    if (!candidate.near_reflection)
      changed_region.emplace_back(candidate.anomaly.min_m, candidate.anomaly.max_m), ++work.anomalies_changed;
  }
  if (!toggled_reflection_cells.empty())
    for (std::uint32_t c = 0; c < candidates.size(); ++c) {
      Candidate& candidate = candidates[c];
      if (!candidate.alive) continue;
      const VoxelKey lo = key_of(candidate.anomaly.min_m.cast<float>(), reflection_cell_m);
      const VoxelKey hi = key_of(candidate.anomaly.max_m.cast<float>(), reflection_cell_m);
      const bool affected = std::any_of(toggled_reflection_cells.begin(), toggled_reflection_cells.end(),
                                        [&](const VoxelKey& k) {
                                          return k.x >= lo.x - 2 && k.x <= hi.x + 2 && k.y >= lo.y - 2 &&
                                                 k.y <= hi.y + 2 && k.z >= lo.z - 2 && k.z <= hi.z + 2;
                                        });
      if (!affected) continue;
      const bool near = near_reflection(candidate.anomaly);
      if (near == candidate.near_reflection) continue;
      candidate.near_reflection = near;
      changed_region.emplace_back(candidate.anomaly.min_m, candidate.anomaly.max_m), ++work.anomalies_changed;
    }
  reported.clear();
  for (const Candidate& candidate : candidates)
    if (candidate.alive && !candidate.near_reflection) reported.push_back(candidate.anomaly);
  std::sort(reported.begin(), reported.end(), [](const Anomaly& x, const Anomaly& y) {
    const double sx = std::abs(x.peak_delta_temperature_c) * x.area_m2,
                 sy = std::abs(y.peak_delta_temperature_c) * y.area_m2;
    if (sx != sy) return sx > sy;
    return position_before(x.centroid_m.cast<float>(), y.centroid_m.cast<float>());
  });

  // Examined area, per patch on its own plane.
  std::vector<Eigen::Vector3d> points;
  for (Patch& patch : patches) {
    if (!patch.alive || !patch.area_stale) continue;
    patch.area_stale = false;
    points.clear();
    for (std::uint32_t v : patch.members)
      if (pass[1].examined[v]) points.push_back(voxel[v].position_m.cast<double>());
    patch.examined_voxels = static_cast<std::uint32_t>(points.size());
    const Eigen::Vector3d u = patch.plane.normal.unitOrthogonal(), w = patch.plane.normal.cross(u);
    patch.examined_area_m2 = points.empty() ? 0.0 : area_on_plane(points, u, w, voxel_size_m);
  }
  for (std::uint32_t c : nearby_cells) cells[c].refit = false, cells[c].nearby = false;
  return work;
}

IncrementalAnomalyDetector::IncrementalAnomalyDetector(const AnomalyConfig& config, double voxel_size_m) {
  if (!(voxel_size_m > 0)) throw std::invalid_argument("AnomalyDetector: voxel size must be positive");
  state_ = std::make_unique<State>(config, voxel_size_m);
}

IncrementalAnomalyDetector::~IncrementalAnomalyDetector() = default;
IncrementalAnomalyDetector::IncrementalAnomalyDetector(IncrementalAnomalyDetector&&) noexcept = default;
IncrementalAnomalyDetector& IncrementalAnomalyDetector::operator=(IncrementalAnomalyDetector&&) noexcept =
    default;

void IncrementalAnomalyDetector::set(std::uint32_t index, const SurfaceVoxel& voxel) {
  State& s = *state_;
  // Every grid the detector keys a voxel in must have a key for it.
  double finest_m = std::min(s.voxel_size_m, s.cell_size_m);
  if (s.config.edge_margin_m > 0) finest_m = std::min(finest_m, s.config.edge_margin_m);
  const Eigen::Vector3d p = voxel.position_m.cast<double>();
  if (!p.allFinite() || !geometry::has_voxel_key(Eigen::Vector3d(p / finest_m)))
    throw std::invalid_argument("AnomalyDetector: voxel " + std::to_string(index) +
                                " has no usable position");
  s.grow_to(std::size_t{index} + 1);
  if (s.pending_kind[index] == 0) {
    if (s.alive[index] && s.voxel[index] == voxel) return;
    s.pending.push_back(index);
  }
  s.pending_kind[index] = 1;
  s.pending_value[index] = voxel;
}

void IncrementalAnomalyDetector::erase(std::uint32_t index) {
  State& s = *state_;
  if (index >= s.voxel.size()) return;
  if (s.pending_kind[index] == 0) {
    if (!s.alive[index]) return;
    s.pending.push_back(index);
  }
  s.pending_kind[index] = 2;
}

std::size_t IncrementalAnomalyDetector::voxel_count() const { return state_->count; }

ExaminationWork IncrementalAnomalyDetector::update() { return state_->update(); }

const std::vector<Anomaly>& IncrementalAnomalyDetector::anomalies() const { return state_->reported; }

const std::vector<Eigen::AlignedBox3d>& IncrementalAnomalyDetector::changed_region() const {
  return state_->changed_region;
}

DetectionResult IncrementalAnomalyDetector::result() const {
  const State& s = *state_;
  DetectionResult r;
  r.anomalies = s.reported;
  for (int p = 0; p < 2; ++p)
    for (const State::Region& region : s.regions[p])
      if (region.alive)
        r.set_aside.insert(r.set_aside.end(), region.set_aside.begin(), region.set_aside.end());
  for (const State::Candidate& c : s.candidates)
    if (c.alive && c.near_reflection)
      r.set_aside.push_back({c.anomaly.centroid_m, c.anomaly.area_m2, c.anomaly.delta_temperature_c,
                             c.anomaly.edge_width_m, "at the border of a reflection (a window's frame)"});
  r.voxels = s.count;
  r.delta_temperature_c.assign(s.index_bound, kNaN);
  for (std::size_t i = 0; i < s.index_bound; ++i) {
    if (!s.alive[i]) continue;
    if (s.pass[1].examined[i]) r.delta_temperature_c[i] = s.pass[1].residual[i];
    r.edge_voxels += s.edge[i];
    r.clutter_voxels += s.patch_of[i] == kNone;
  }
  for (const State::Patch& patch : s.patches) {
    if (!patch.alive) continue;
    ++r.patches;
    r.examined_voxels += patch.examined_voxels;
    r.examined_area_m2 += patch.examined_area_m2;
  }
  return r;
}

AnomalyDetector::AnomalyDetector(const AnomalyConfig& config, double voxel_size_m)
    : config_(config), voxel_size_m_(voxel_size_m) {
  if (!(voxel_size_m > 0)) throw std::invalid_argument("AnomalyDetector: voxel size must be positive");
}

DetectionResult AnomalyDetector::detect(std::span<const SurfaceVoxel> voxels) const {
  IncrementalAnomalyDetector detector(config_, voxel_size_m_);
  for (std::size_t i = 0; i < voxels.size(); ++i) detector.set(static_cast<std::uint32_t>(i), voxels[i]);
  detector.update();
  return detector.result();
}

}  // namespace thermolio::anomaly
