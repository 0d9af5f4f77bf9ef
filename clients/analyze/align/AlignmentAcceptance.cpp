#include "clients/analyze/align/AlignmentAcceptance.hpp"

#include <cmath>
#include <cstdio>

namespace thermolio::analyze::align {

namespace {

// Fewer structure points than this: the structure rule does not apply.
constexpr std::size_t kMinStructurePoints = 50;

std::string format(const char* pattern, double a, double b) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

}  // namespace

std::vector<std::string> refusal_reasons(const AlignmentFigures& f, const AcceptanceConfig& c) {
  std::vector<std::string> why;
  const SurfaceAgreement& s = f.agreement;
  if (!(s.overlap_fraction >= c.min_overlap_fraction))
    why.push_back(
        format("overlap %.3f of B's points on A's surface, below %.3f: the sessions do not overlap "
               "enough",
               s.overlap_fraction, c.min_overlap_fraction));
  if (s.inliers > 0 && !(s.rmse_m <= c.max_rmse_m))
    why.push_back(format("inlier RMSE %.4f m above %.4f m", s.rmse_m, c.max_rmse_m));
  if (s.inliers > 0 && !(s.weakest_constraint >= c.min_constraint))
    why.push_back(format("constraint %.4f along its weakest direction, below %.4f: the overlap does not fix "
                         "the pose along ",
                         s.weakest_constraint, c.min_constraint) +
                  s.weakest_direction);
  // Too few structure points to judge by (a scene of bare planes): the constraint rule speaks for it.
  if (f.structure.points >= kMinStructurePoints && !(f.structure_ratio >= c.min_structure_ratio))
    why.push_back(
        format("B's structure (edges, corners, posts) lies on A's surface only %.2f times as often as "
               "all of B (needs %.2f): planes agree, the rest does not",
               f.structure_ratio, c.min_structure_ratio));
  if (!(f.tilt_deg <= c.max_tilt_deg))
    why.push_back(format("tilt %.2f deg between the gravity-aligned frames, above %.2f deg", f.tilt_deg,
                         c.max_tilt_deg));
  if (!(f.refinement_turn_deg <= c.max_refinement_turn_deg))
    why.push_back(format("GICP turned the global pose by %.2f deg, more than %.2f deg", f.refinement_turn_deg,
                         c.max_refinement_turn_deg));
  if (!(f.refinement_shift_m <= c.max_refinement_shift_m))
    why.push_back(format("GICP moved the global pose by %.2f m (RMS over B's points), more than %.2f m",
                         f.refinement_shift_m, c.max_refinement_shift_m));
  if (!(f.peak_ratio >= c.min_peak_ratio))
    why.push_back(
        format("the global pose's support is only %.2f times that of another pose (needs %.2f): "
               "ambiguous",
               f.peak_ratio, c.min_peak_ratio));
  const auto check_free_space = [&](const std::optional<FreeSpaceConflicts>& x, const char* text) {
    if (x && !(x->conflict_fraction <= c.max_free_space_conflict))
      why.push_back(format(text, x->conflict_fraction, c.max_free_space_conflict));
  };
  check_free_space(f.a_sees_through_b,
                   "A's LiDAR saw through %.3f of B's surface cells it observed (at most %.3f)");
  check_free_space(f.b_sees_through_a,
                   "B's LiDAR saw through %.3f of A's surface cells it observed (at most %.3f)");
  return why;
}

}  // namespace thermolio::analyze::align
