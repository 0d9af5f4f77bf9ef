#include "clients/analyze/segment/StructureRules.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_set>

#include "common/geometry/PlaneFit.hpp"

namespace thermolio::analyze::segment {

namespace {

constexpr uint32_t kUnassigned = 0xFFFFFFFFu;
constexpr uint32_t kNoRegion = 0xFFFFFFFFu;
// Rough cells (edges, corners) take the group most of their neighbours have, this many cells deep.
constexpr int kFillPasses = 2;
// A slab's box, grown by this in plan, still holds the column standing under it.
constexpr double kColumnUnderSlabMarginM = 0.3;
// A column reaches at most this far into its slab's box (the slab's underside is a few cm thick).
constexpr double kColumnIntoSlabM = 0.2;
// Railing stands on a deck: its lowest cell between this below and kRailingMaxAboveDeckM above the deck.
constexpr double kRailingBelowDeckM = 0.1, kRailingMaxAboveDeckM = 1.5;

enum class Orientation { kHorizontal, kInclined, kVertical };

struct Box {
  Eigen::Vector3d min_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max_m = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  void add(const Eigen::Vector3d& p) {
    min_m = min_m.cwiseMin(p);
    max_m = max_m.cwiseMax(p);
  }
  void add(const Box& b) {
    min_m = min_m.cwiseMin(b.min_m);
    max_m = max_m.cwiseMax(b.max_m);
  }
  Box grown(double margin_m) const {
    return {min_m.array() - margin_m, max_m.array() + margin_m};
  }
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min_m.array()).all() && (p.array() <= max_m.array()).all();
  }
  bool contains_plan(const Eigen::Vector3d& p) const {
    return p.x() >= min_m.x() && p.x() <= max_m.x() && p.y() >= min_m.y() && p.y() <= max_m.y();
  }
};

// Extent of a set of points along the principal axes of their plan (x, y) positions.
struct PlanExtent {
  double major_m = 0, minor_m = 0;
};

PlanExtent plan_extent(const std::vector<Eigen::Vector3d>& points, double cell_m) {
  if (points.empty()) return {};
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p.head<2>();
  mean /= double(points.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : points) cov += (p.head<2>() - mean) * (p.head<2>() - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d major = eig.eigenvectors().col(1), minor = eig.eigenvectors().col(0);
  double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
  for (const auto& p : points) {
    const Eigen::Vector2d d = p.head<2>() - mean;
    a0 = std::min(a0, d.dot(major));
    a1 = std::max(a1, d.dot(major));
    b0 = std::min(b0, d.dot(minor));
    b1 = std::max(b1, d.dot(minor));
  }
  return {a1 - a0 + cell_m, b1 - b0 + cell_m};
}

struct RegionShape {
  std::vector<uint32_t> cells;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // up for non-vertical regions
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  double tilt_deg = 0;  // of the normal from vertical
  Orientation orientation = Orientation::kHorizontal;
  double area_m2 = 0;
  Box box;  // of the cells' centroids, grown by half a cell
  double height_min_m = 0, height_max_m = 0, height_mean_m = 0;  // above the ground
  PlanExtent plan;
};

// Area of voxels on a surface of normal n: each counts its edge squared over n's largest axis component.
double voxel_area_m2(const fusion::VoxelRecord& v, const Eigen::Vector3d& n) {
  const double dominant = std::max(n.cwiseAbs().maxCoeff(), 1.0 / std::sqrt(3.0));
  return double(v.voxel_size_m) * double(v.voxel_size_m) / dominant;
}

class Labeler {
 public:
  Labeler(const VoxelCells& cells, std::span<const fusion::VoxelRecord> voxels, const GroundPlane& ground,
          const std::vector<uint8_t>& ground_cells, const std::vector<std::vector<uint32_t>>& regions,
          const SegmenterConfig& config)
      : cells_(cells), voxels_(voxels), ground_(ground), config_(config) {
    out_.group_of_cell.assign(cells.size(), kUnassigned);
    region_of_cell_.assign(cells.size(), kNoRegion);
    if (std::any_of(ground_cells.begin(), ground_cells.end(), [](uint8_t g) { return g != 0; })) {
      const uint32_t g = new_group(SurfaceClass::kGround, Box{});
      for (uint32_t c = 0; c < cells.size(); ++c)
        if (ground_cells[c]) out_.group_of_cell[c] = g;
    }
    shapes_.reserve(regions.size());
    for (const auto& r : regions) {
      for (const uint32_t c : r) region_of_cell_[c] = static_cast<uint32_t>(shapes_.size());
      shapes_.push_back(describe(r));
    }
  }

  CellGroups run() {
    overhead_slabs();
    flights();
    slopes();
    for (uint32_t g = 0; g < out_.groups.size(); ++g) attach_parts(g);
    columns();
    walls();
    fill_rough_cells();
    objects();
    for (uint32_t c = 0; c < cells_.size(); ++c)
      if (out_.group_of_cell[c] == kUnassigned) out_.group_of_cell[c] = new_group(SurfaceClass::kOther, Box{});
    return std::move(out_);
  }

 private:
  RegionShape describe(const std::vector<uint32_t>& region_cells) const {
    RegionShape s;
    s.cells = region_cells;
    std::vector<Eigen::Vector3d> points;
    points.reserve(region_cells.size());
    const double half = 0.5 * cells_.cell_size_m();
    for (const uint32_t c : region_cells) {
      points.push_back(cells_.centroid_m(c));
      s.box.add(cells_.centroid_m(c));
    }
    s.box = s.box.grown(half);
    geometry::PlaneFitOptions fit;
    fit.min_spread_ratio = 0;  // a riser is a long thin strip
    if (const auto plane = geometry::fit_plane(std::span<const Eigen::Vector3d>(points), fit)) {
      s.normal = plane->normal;
      s.centroid_m = plane->centroid_m;
    } else {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero(), mean = Eigen::Vector3d::Zero();
      for (const uint32_t c : region_cells) {
        const Eigen::Vector3d n = cells_.normal(c).cast<double>();
        sum += n.dot(sum) < 0 ? -n : n;
        mean += cells_.centroid_m(c);
      }
      s.normal = sum.norm() > 0 ? sum.normalized() : Eigen::Vector3d::UnitZ();
      s.centroid_m = mean / double(region_cells.size());
    }
    if (s.normal.z() < 0) s.normal = -s.normal;
    s.tilt_deg = std::acos(std::clamp(s.normal.z(), 0.0, 1.0)) / kRadPerDeg;
    s.orientation = s.tilt_deg < config_.horizontal_max_tilt_deg ? Orientation::kHorizontal
                    : s.tilt_deg > config_.vertical_min_tilt_deg ? Orientation::kVertical
                                                                 : Orientation::kInclined;
    s.height_min_m = 1e300;
    s.height_max_m = -1e300;
    double height_sum = 0;
    for (const uint32_t c : region_cells) {
      const double h = ground_.height_m(cells_.centroid_m(c));
      s.height_min_m = std::min(s.height_min_m, h);
      s.height_max_m = std::max(s.height_max_m, h);
      height_sum += h;
      for (const uint32_t v : cells_.voxels_of(c)) s.area_m2 += voxel_area_m2(voxels_[v], s.normal);
    }
    s.height_mean_m = height_sum / double(region_cells.size());
    s.plan = plan_extent(points, cells_.cell_size_m());
    return s;
  }

  uint32_t new_group(SurfaceClass c, const Box& box) {
    out_.groups.push_back(CellGroup{c, {}});
    group_box_.push_back(box);
    return static_cast<uint32_t>(out_.groups.size() - 1);
  }
  bool free_region(std::size_t r) const { return region_group_of(r) == kUnassigned; }
  uint32_t region_group_of(std::size_t r) const { return out_.group_of_cell[shapes_[r].cells.front()]; }
  void assign_region(std::size_t r, uint32_t g) {
    for (const uint32_t c : shapes_[r].cells) out_.group_of_cell[c] = g;
    group_box_[g].add(shapes_[r].box);
  }
  uint32_t new_group_of_region(SurfaceClass c, std::size_t r) {
    const uint32_t g = new_group(c, Box{});
    assign_region(r, g);
    return g;
  }

  // Horizontal regions well above the ground: a deck when large, else a canopy.
  void overhead_slabs() {
    for (std::size_t r = 0; r < shapes_.size(); ++r) {
      const RegionShape& s = shapes_[r];
      if (!free_region(r) || s.orientation != Orientation::kHorizontal ||
          s.height_mean_m < config_.overhead_min_height_m)
        continue;
      new_group_of_region(s.area_m2 >= config_.deck_min_area_m2 ? SurfaceClass::kDeck : SurfaceClass::kCanopy, r);
    }
  }

  // Inclined regions: a gentle one from the ground up is a ramp, a steep one a slab stair.
  void slopes() {
    for (std::size_t r = 0; r < shapes_.size(); ++r) {
      const RegionShape& s = shapes_[r];
      if (!free_region(r) || s.orientation == Orientation::kVertical) continue;
      if (s.tilt_deg >= config_.horizontal_max_tilt_deg && s.tilt_deg <= config_.ramp_max_slope_deg &&
          s.area_m2 >= config_.ramp_min_area_m2 && s.height_min_m <= config_.ramp_max_foot_height_m)
        new_group_of_region(SurfaceClass::kRamp, r);
      else if (s.tilt_deg >= config_.stair_min_slope_deg && s.tilt_deg <= config_.stair_max_slope_deg &&
               s.area_m2 >= config_.stair_min_area_m2)
        new_group_of_region(SurfaceClass::kStair, r);
    }
  }

  using PlanCells = std::unordered_set<int64_t>;
  PlanCells plan_cells(std::size_t r) const {
    PlanCells out;
    const double inv = 1.0 / cells_.cell_size_m();
    for (const uint32_t c : shapes_[r].cells) {
      const Eigen::Vector3d& p = cells_.centroid_m(c);
      out.insert(pack(std::floor(p.x() * inv), std::floor(p.y() * inv)));
    }
    return out;
  }
  static int64_t pack(double x, double y) {
    return (static_cast<int64_t>(x) << 32) | static_cast<int64_t>(static_cast<uint32_t>(static_cast<int32_t>(y)));
  }
  // True when a plan cell of `a` lies within max_gap_m of one of `b`.
  bool plan_touch(const PlanCells& a, const PlanCells& b, double max_gap_m) const {
    const int k = static_cast<int>(std::ceil(max_gap_m / cells_.cell_size_m()));
    for (const int64_t key : a) {
      const int32_t x = static_cast<int32_t>(key >> 32), y = static_cast<int32_t>(key & 0xFFFFFFFF);
      for (int dx = -k; dx <= k; ++dx)
        for (int dy = -k; dy <= k; ++dy)
          if (b.count(pack(x + dx, y + dy))) return true;
    }
    return false;
  }

  // Flights: treads (small horizontal regions above the ground) one rise apart that touch in plan, the
  // lowest one rise above the ground; then the landing one rise above the top tread (or level with it).
  void flights() {
    std::vector<std::size_t> treads;
    for (std::size_t r = 0; r < shapes_.size(); ++r) {
      const RegionShape& s = shapes_[r];
      if (free_region(r) && s.tilt_deg <= config_.tread_max_tilt_deg &&
          s.height_mean_m >= config_.step_min_rise_m && s.height_mean_m < config_.overhead_min_height_m &&
          s.plan.minor_m <= config_.tread_max_depth_m && s.area_m2 >= config_.tread_min_area_m2)
        treads.push_back(r);
    }
    std::vector<PlanCells> plans;
    for (const std::size_t r : treads) plans.push_back(plan_cells(r));
    const auto one_rise = [&](double dh) { return dh >= config_.step_min_rise_m && dh <= config_.step_max_rise_m; };
    // Connected treads (union-find over the pairs one rise apart and touching).
    std::vector<std::size_t> root(treads.size());
    std::iota(root.begin(), root.end(), 0);
    const auto find = [&](std::size_t i) {
      while (root[i] != i) i = root[i] = root[root[i]];
      return i;
    };
    for (std::size_t i = 0; i < treads.size(); ++i)
      for (std::size_t j = i + 1; j < treads.size(); ++j)
        if (one_rise(std::abs(shapes_[treads[i]].height_mean_m - shapes_[treads[j]].height_mean_m)) &&
            plan_touch(plans[i], plans[j], config_.tread_max_gap_m))
          root[find(i)] = find(j);
    for (std::size_t i = 0; i < treads.size(); ++i) {
      if (find(i) != i) continue;
      std::vector<std::size_t> members;
      for (std::size_t j = 0; j < treads.size(); ++j)
        if (find(j) == i) members.push_back(j);
      double lowest = 1e300, highest = -1e300;
      std::size_t top = members.front();
      for (const std::size_t m : members) {
        lowest = std::min(lowest, shapes_[treads[m]].height_mean_m);
        if (shapes_[treads[m]].height_mean_m > highest) {
          highest = shapes_[treads[m]].height_mean_m;
          top = m;
        }
      }
      if (members.size() < static_cast<std::size_t>(config_.stair_min_treads) || lowest > config_.step_max_rise_m)
        continue;
      const uint32_t g = new_group(SurfaceClass::kStair, Box{});
      for (const std::size_t m : members) assign_region(treads[m], g);
      // The landing: level with the top tread or one rise above it, touching it, not too large.
      for (std::size_t r = 0; r < shapes_.size(); ++r) {
        const RegionShape& s = shapes_[r];
        const double dh = s.height_mean_m - highest;
        if (!free_region(r) || s.tilt_deg > config_.horizontal_max_tilt_deg || s.area_m2 > config_.landing_max_area_m2 ||
            !(std::abs(dh) <= config_.step_min_rise_m || one_rise(dh)))
          continue;
        if (plan_touch(plan_cells(r), plans[top], config_.tread_max_gap_m)) assign_region(r, g);
      }
    }
  }

  // The small regions and the rough cells inside a structure's box join it (risers, side faces, edges).
  void attach_parts(uint32_t g) {
    const SurfaceClass c = out_.groups[g].surface_class;
    if (c != SurfaceClass::kStair && c != SurfaceClass::kRamp && c != SurfaceClass::kCanopy &&
        c != SurfaceClass::kDeck && c != SurfaceClass::kColumn)
      return;
    const Box box = group_box_[g].grown(config_.part_margin_m);
    for (std::size_t r = 0; r < shapes_.size(); ++r) {
      const RegionShape& s = shapes_[r];
      if (!free_region(r) || s.area_m2 > config_.part_max_area_m2 || !box.contains(s.centroid_m)) continue;
      std::size_t inside = 0;
      for (const uint32_t cell : s.cells) inside += box.contains(cells_.centroid_m(cell)) ? 1 : 0;
      if (double(inside) >= config_.part_min_share * double(s.cells.size())) assign_region(r, g);
    }
    for (uint32_t cell = 0; cell < cells_.size(); ++cell)
      if (out_.group_of_cell[cell] == kUnassigned && region_of_cell_[cell] == kNoRegion &&
          box.contains(cells_.centroid_m(cell)))
        out_.group_of_cell[cell] = g;
  }

  // Narrow tall vertical regions whose top meets a slab are column faces; the faces of one column (their
  // plan boxes overlap) are one, with the small regions and rough cells inside their box.
  void columns() {
    std::vector<std::size_t> faces;
    for (std::size_t r = 0; r < shapes_.size(); ++r) {
      const RegionShape& s = shapes_[r];
      const double height_m = s.box.max_m.z() - s.box.min_m.z();
      if (free_region(r) && s.orientation == Orientation::kVertical && s.plan.major_m <= config_.column_max_width_m &&
          height_m >= config_.column_min_height_m && height_m >= 2.0 * s.plan.major_m &&
          under_slab(0.5 * (s.box.min_m + s.box.max_m), s.box.max_m.z()))
        faces.push_back(r);
    }
    std::vector<uint32_t> group_of_face(faces.size(), kUnassigned);
    for (std::size_t i = 0; i < faces.size(); ++i) {
      if (group_of_face[i] == kUnassigned) {
        group_of_face[i] = new_group(SurfaceClass::kColumn, Box{});
        assign_region(faces[i], group_of_face[i]);
      }
      const uint32_t g = group_of_face[i];
      for (std::size_t j = i + 1; j < faces.size(); ++j) {
        if (group_of_face[j] != kUnassigned) continue;
        const Box a = group_box_[g].grown(config_.part_margin_m), &b = shapes_[faces[j]].box;
        if ((a.min_m.array() <= b.max_m.array()).all() && (b.min_m.array() <= a.max_m.array()).all()) {
          group_of_face[j] = g;
          assign_region(faces[j], g);
        }
      }
    }
    for (std::size_t i = 0; i < faces.size(); ++i)
      if (i == 0 || group_of_face[i] != group_of_face[i - 1]) attach_parts(group_of_face[i]);
  }

  // Tall, wide vertical regions are walls; touching walls are one; the small vertical regions on a
  // wall's plane (jambs, reveals) join it.
  void walls() {
    std::vector<std::size_t> wall_regions;
    for (std::size_t r = 0; r < shapes_.size(); ++r) {
      const RegionShape& s = shapes_[r];
      if (free_region(r) && s.orientation == Orientation::kVertical &&
          s.box.max_m.z() - s.box.min_m.z() >= config_.wall_min_height_m && s.plan.major_m >= config_.wall_min_width_m)
        wall_regions.push_back(r);
    }
    std::vector<std::size_t> root(shapes_.size());
    std::iota(root.begin(), root.end(), 0);
    const auto find = [&](std::size_t i) {
      while (root[i] != i) i = root[i] = root[root[i]];
      return i;
    };
    std::vector<uint8_t> is_wall(shapes_.size(), 0);
    for (const std::size_t r : wall_regions) is_wall[r] = 1;
    std::vector<uint32_t> near;
    for (const std::size_t r : wall_regions)
      for (const uint32_t c : shapes_[r].cells) {
        cells_.neighbours(c, near);
        for (const uint32_t n : near)
          if (const uint32_t m = region_of_cell_[n]; m != kNoRegion && m != r && is_wall[m]) root[find(r)] = find(m);
      }
    std::vector<uint32_t> group_of_root(shapes_.size(), kUnassigned);
    for (const std::size_t r : wall_regions) {
      uint32_t& g = group_of_root[find(r)];
      if (g == kUnassigned) g = new_group(SurfaceClass::kWall, Box{});
      assign_region(r, g);
      const RegionShape& s = shapes_[r];
      const Eigen::Vector3d n = Eigen::Vector3d(s.normal.x(), s.normal.y(), 0).normalized();
      out_.groups[g].wall_planes.push_back(WallPlane{n, s.centroid_m});
    }
    for (std::size_t r = 0; r < shapes_.size(); ++r) {
      const RegionShape& s = shapes_[r];
      if (!free_region(r) || s.orientation == Orientation::kHorizontal || s.area_m2 > config_.part_max_area_m2)
        continue;
      for (const std::size_t w : wall_regions) {
        const RegionShape& wall = shapes_[w];
        const Box box = wall.box.grown(config_.part_margin_m + config_.wall_attach_distance_m);
        const Eigen::Vector3d n = Eigen::Vector3d(wall.normal.x(), wall.normal.y(), 0).normalized();
        std::size_t on = 0;
        for (const uint32_t c : s.cells) {
          const Eigen::Vector3d& p = cells_.centroid_m(c);
          on += box.contains(p) && std::abs(n.dot(p - wall.centroid_m)) <= config_.wall_attach_distance_m ? 1 : 0;
        }
        if (double(on) >= config_.part_min_share * double(s.cells.size())) {
          assign_region(r, region_group_of(w));
          break;
        }
      }
    }
  }

  // Cells of no region (edges and corners, where the neighbourhood spans two faces) take the group most
  // of their neighbours have.
  void fill_rough_cells() {
    std::vector<uint32_t> near, votes;
    for (int pass = 0; pass < kFillPasses; ++pass) {
      std::vector<std::pair<uint32_t, uint32_t>> changes;
      for (uint32_t c = 0; c < cells_.size(); ++c) {
        if (out_.group_of_cell[c] != kUnassigned || region_of_cell_[c] != kNoRegion) continue;
        cells_.neighbours(c, near);
        votes.clear();
        for (const uint32_t n : near)
          if (out_.group_of_cell[n] != kUnassigned) votes.push_back(out_.group_of_cell[n]);
        if (votes.empty()) continue;
        std::sort(votes.begin(), votes.end());
        uint32_t best = votes.front();
        std::size_t best_count = 0;
        for (std::size_t i = 0; i < votes.size();) {
          std::size_t j = i;
          while (j < votes.size() && votes[j] == votes[i]) ++j;
          if (j - i > best_count) {
            best_count = j - i;
            best = votes[i];
          }
          i = j;
        }
        changes.emplace_back(c, best);
      }
      for (const auto& [c, g] : changes) out_.group_of_cell[c] = g;
    }
  }

  // What is left, as connected objects: a compact tall one under a slab is a column, bars on a deck are
  // railing, a large raised floor is a deck, the rest is other.
  void objects() {
    std::vector<uint32_t> stack, near, members;
    for (uint32_t seed = 0; seed < cells_.size(); ++seed) {
      if (out_.group_of_cell[seed] != kUnassigned) continue;
      members.clear();
      const uint32_t marker = kUnassigned - 1;
      out_.group_of_cell[seed] = marker;
      stack.push_back(seed);
      while (!stack.empty()) {
        const uint32_t c = stack.back();
        stack.pop_back();
        members.push_back(c);
        cells_.neighbours(c, near);
        for (const uint32_t n : near)
          if (out_.group_of_cell[n] == kUnassigned) {
            out_.group_of_cell[n] = marker;
            stack.push_back(n);
          }
      }
      std::vector<Eigen::Vector3d> points;
      Box box;
      for (const uint32_t c : members) {
        points.push_back(cells_.centroid_m(c));
        box.add(cells_.centroid_m(c));
      }
      const PlanExtent plan = plan_extent(points, cells_.cell_size_m());
      const double height_m = box.max_m.z() - box.min_m.z() + cells_.cell_size_m();
      const Eigen::Vector3d centre = 0.5 * (box.min_m + box.max_m);
      SurfaceClass c = SurfaceClass::kOther;
      if (plan.major_m <= config_.column_max_width_m && height_m >= config_.column_min_height_m &&
          height_m >= 2.0 * plan.major_m && under_slab(centre, box.max_m.z()))
        c = SurfaceClass::kColumn;
      else if (on_deck(centre, box.min_m.z()))
        c = SurfaceClass::kRailing;
      else if (is_raised_floor(members))
        c = SurfaceClass::kDeck;
      const uint32_t g = new_group(c, box);
      for (const uint32_t m : members) out_.group_of_cell[m] = g;
    }
  }

  bool under_slab(const Eigen::Vector3d& plan_centre, double top_m) const {
    for (uint32_t g = 0; g < out_.groups.size(); ++g) {
      const SurfaceClass c = out_.groups[g].surface_class;
      if (c != SurfaceClass::kCanopy && c != SurfaceClass::kDeck) continue;
      const Box& b = group_box_[g];
      const double gap = b.min_m.z() - top_m;
      if (b.grown(kColumnUnderSlabMarginM).contains_plan(plan_centre) && gap >= -kColumnIntoSlabM &&
          gap <= config_.column_top_gap_m)
        return true;
    }
    return false;
  }
  bool on_deck(const Eigen::Vector3d& plan_centre, double bottom_m) const {
    for (uint32_t g = 0; g < out_.groups.size(); ++g) {
      if (out_.groups[g].surface_class != SurfaceClass::kDeck) continue;
      const Box& b = group_box_[g];
      if (b.grown(kColumnUnderSlabMarginM).contains_plan(plan_centre) && bottom_m >= b.min_m.z() - kRailingBelowDeckM &&
          bottom_m <= b.max_m.z() + kRailingMaxAboveDeckM)
        return true;
    }
    return false;
  }
  // Mostly one horizontal region of a deck's size (a low platform).
  bool is_raised_floor(const std::vector<uint32_t>& members) const {
    std::size_t best = kNoRegion, best_cells = 0;
    std::vector<std::size_t> count(shapes_.size(), 0);
    for (const uint32_t c : members)
      if (const uint32_t r = region_of_cell_[c]; r != kNoRegion && ++count[r] > best_cells) {
        best_cells = count[r];
        best = r;
      }
    return best != kNoRegion && shapes_[best].orientation == Orientation::kHorizontal &&
           shapes_[best].area_m2 >= config_.deck_min_area_m2 && 2 * best_cells >= members.size();
  }

  const VoxelCells& cells_;
  std::span<const fusion::VoxelRecord> voxels_;
  const GroundPlane& ground_;
  const SegmenterConfig& config_;
  std::vector<RegionShape> shapes_;
  std::vector<uint32_t> region_of_cell_;
  std::vector<Box> group_box_;
  CellGroups out_;
};

}  // namespace

CellGroups label_structures(const VoxelCells& cells, std::span<const fusion::VoxelRecord> voxels,
                            const GroundPlane& ground, const std::vector<uint8_t>& ground_cells,
                            const std::vector<std::vector<uint32_t>>& regions, const SegmenterConfig& config) {
  return Labeler(cells, voxels, ground, ground_cells, regions, config).run();
}

}  // namespace thermolio::analyze::segment
