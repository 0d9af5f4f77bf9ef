#pragma once
// The epochs analysis as one call, for `thermolio-analyze epochs` and the report's epochs section: sessions
// of one structure at different times of day ordered by their local time of day, taken into the reference
// session's frame (identity, or a --transform file each), their maps gridded into common cells (EpochGrid),
// one map segmented for the classes, then every pair compared and the curves per class (EpochStatistics).
// Reads the sessions' maps and the transform files; writes nothing (EpochsOutputs.hpp does).
//
//   EpochsRequest request;
//   request.transforms = {"noon=noon-onto-night.json"};
//   const EpochsResult r = analyse_epochs(sessions, request, progress);
//   nlohmann::json j = epochs_json(request, r);
//   const EpochsOutputs out = write_epochs_outputs(request, r, EpochsOutputConfig{}, "out/epochs", j);
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "clients/analyze/epochs/EpochGrid.hpp"
#include "clients/analyze/epochs/EpochStatistics.hpp"
#include "clients/analyze/epochs/EpochsConfig.hpp"
#include "clients/analyze/segment/SegmenterConfig.hpp"
#include "common/session/SessionFolder.hpp"

namespace thermolio::analyze::epochs {

// Bad input found while putting the epochs together (the commands exit 2); the message names the input.
class EpochInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the analysis is asked to do.
struct EpochsRequest {
  EpochsConfig config;
  segment::SegmenterConfig segment;
  std::vector<std::string>
      transforms;            // NAME=FILE.json (align --json): session NAME into the reference frame
  std::string reference;     // a session's folder name; "" the earliest
  std::string segment_from;  // the session whose map is segmented; "" the reference
  bool no_segment = false;
};

struct Epoch {
  const session::SessionFolder* session = nullptr;  // points into the sessions given to analyse_epochs()
  std::string name;
  double start_h = 0, end_h = 0, mid_h = 0;  // local time of day at the site
  int64_t mid_ns = 0;                        // UTC, the middle of the session's trajectory
  Eigen::Isometry3d T_reference_epoch = Eigen::Isometry3d::Identity();
  std::string transform_source;  // "reference", "assumed" (the same frame) or the transform file
  std::size_t voxels = 0;
  std::size_t cells = 0;  // cells of the grid holding this epoch's temperature
};

struct EpochsResult {
  std::vector<Epoch> epoch_list;  // by time of day
  std::size_t reference = 0, segmented_epoch = 0;
  bool segmented = false;
  std::vector<std::string> segmentation_notes, warnings;
  EpochCells cells;
  std::vector<PairComparison> pairs;  // every pair, earlier first
  EpochCurves curves;
  double load_s = 0, segment_s = 0, compare_s = 0;
};

// A line of progress per map read ("e2210 (22:10): 2670000 voxels; segmenting").
using EpochsProgressFn = std::function<void(const std::string&)>;

// The whole analysis over `sessions` (at least two; the result points into them, so they must outlive it).
// Throws session::SessionError for a map that cannot be read, EpochInputError for every other bad input (no
// data span, two sessions of one name, a --transform, --reference or --segment-from naming no session, a
// transform file refused, an empty map, segment keys that contradict each other, consecutive epochs without a
// common cell).
EpochsResult analyse_epochs(std::span<const session::SessionFolder> sessions, const EpochsRequest& request,
                            const EpochsProgressFn& progress = {});

// "22:10" for 22.1667 h.
std::string clock_of(double time_of_day_h);

inline bool is_consecutive(const PairComparison& p) { return p.later == p.earlier + 1; }

}  // namespace thermolio::analyze::epochs
