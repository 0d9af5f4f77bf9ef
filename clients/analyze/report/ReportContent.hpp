#pragma once
// What one session's section of the report shows, gathered (SessionReport.cpp) before any HTML is written
// (ReportSections.cpp): the model's renderings and histograms as PNG files in the report folder, the
// anomalies and where they lie, the components, the calibration and the run's figures.
#include <cstddef>
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "clients/analyze/report/RunFacts.hpp"
#include "clients/analyze/report/TemperatureStats.hpp"
#include "clients/analyze/segment/Segmentation.hpp"
#include "common/anomaly/Anomaly.hpp"
#include "common/mapio/Colormap.hpp"
#include "common/rig/RigCalibration.hpp"
#include "common/session/SessionFolder.hpp"

namespace thermolio::analyze::report {

struct ReportImage {
  std::filesystem::path png;  // in the report folder
  std::string title;          // short: "Front elevation"
  std::string caption;        // what it shows and how to read it
};

// The thermal frame shown of an anomaly (report --recording; AnomalyFrames.hpp chose it).
struct FrameFacts {
  int64_t stamp_ns = 0;  // the frame's exposure, UTC
  uint64_t frame_number = 0;
  std::size_t message_index = 0;  // in the recording, 1-based
  int frame_width_px = 0, frame_height_px = 0;
  Eigen::Vector2d centroid_px = Eigen::Vector2d::Zero();  // where the centroid projects in the frame
  std::array<double, 4> crop_px{};  // the part shown: x, y (its top-left corner's edge), width, height, frame px
  double range_m = 0, incidence_deg = 0, weight = 0;
};

struct AnomalyEntry {
  std::size_t id = 0;  // 1-based, in `thermolio-analyze anomalies`' order (strongest first)
  anomaly::Anomaly anomaly;
  // The component most of its voxels belong to (segment), if any.
  std::optional<uint32_t> component_id;
  std::string component_class;
  std::optional<ReportImage> crop;      // perspective view of the model around it
  std::optional<ReportImage> close_up;  // orthographic, looking along its surface's normal
  mapio::TemperatureRange view_range;   // the colours of crop, close-up and frame
  std::optional<ReportImage> frame;     // the best thermal frame, cropped around it (with a recording)
  std::optional<FrameFacts> frame_facts;
};

struct ClassEntry {
  segment::SurfaceClass surface_class = segment::SurfaceClass::kOther;
  std::size_t components = 0, voxels = 0;
  double area_m2 = 0;
  TemperatureStats temperature;
  std::vector<std::size_t> anomaly_ids;
};

struct ComponentEntry {
  segment::SegmentedComponent component;
  std::vector<std::size_t> anomaly_ids;
};

struct SessionReport {
  session::SessionFolder session;
  std::size_t voxels = 0;
  float voxel_size_m = 0;
  mapio::TemperatureRange range;  // of the renderings (1st..99th percentile of the model)
  std::vector<ReportImage> views;  // front, side, plan, perspective
  std::optional<ReportImage> overview;  // the anomalies' numbers on a view of the model
  std::string views_error;              // why renderings are missing, if they are
  // Anomalies (common/anomaly, as `thermolio-analyze anomalies`).
  std::vector<AnomalyEntry> anomalies;
  std::size_t anomalies_without_views = 0;  // beyond ReportConfig::max_anomaly_views: in the table only
  std::size_t set_aside = 0;
  double examined_area_m2 = 0;
  // The recording the frames come from (report --recording), how many of its frames lie within the session.
  std::string recording;
  std::size_t recording_frames = 0;
  double recording_emissivity = 0, recording_reflected_c = 0;  // the frames' surface correction
  std::string recording_note;
  // Components (`thermolio-analyze segment`).
  std::vector<ClassEntry> classes;            // classes present, by area
  std::vector<ComponentEntry> components;     // the ones the table lists (not clutter), by area
  std::size_t clutter_components = 0;
  std::vector<std::string> segment_notes;
  std::vector<ReportImage> histograms;  // the whole model first, then per class
  // Calibration and the run.
  std::optional<rig::RigCalibration> rig;
  std::string rig_error;
  StatusFacts status;
  TrajectoryFacts trajectory;
  std::vector<std::string> warnings;
  double seconds = 0;
};

}  // namespace thermolio::analyze::report
