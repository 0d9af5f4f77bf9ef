#pragma once
// Gathers one session's part of the report: loads its map, runs the anomaly detector (as `anomalies`) and
// the segmentation (as `segment`) side by side on two threads, places each anomaly on its component,
// computes the temperature statistics, renders the views and histograms into the report folder, and reads
// the calibration and the run's figures. No HTML here (ReportSections.cpp writes it).
#include <filesystem>
#include <functional>
#include <string>

#include "clients/analyze/report/AnomalyFrames.hpp"
#include "clients/analyze/report/ReportContent.hpp"
#include "clients/analyze/report/ReportViews.hpp"
#include "clients/analyze/report/TemperatureHistogram.hpp"
#include "clients/analyze/segment/SegmenterConfig.hpp"
#include "common/anomaly/AnomalyConfig.hpp"
#include "common/session/SessionFolder.hpp"

namespace thermolio::analyze::report {

struct ReportConfig {
  anomaly::AnomalyConfig anomaly;
  segment::SegmenterConfig segment;
  ReportViewConfig views;
  FrameChoiceConfig frames;  // which thermal frame shows an anomaly best (with a recording)
  HistogramConfig histogram;
  // Classes with fewer voxels get no histogram of their own (they are in the whole model's).
  std::size_t min_class_histogram_voxels = 5000;
  // Anomalies beyond this many (the weakest) are listed in the table without views of their own: a bound on
  // the report's time and size when a noisy session yields hundreds.
  std::size_t max_anomaly_views = 60;
};

// A line of progress for the long stages ("walk: rendering the views").
using ProgressFn = std::function<void(const std::string&)>;

// Images go to `image_dir` (created). `recording` (empty: none) is the MCAP file the session was made from:
// each anomaly with views gets its best thermal frame (AnomalyFrames.hpp) beside its crop. Throws
// session::SessionError when the map cannot be read or holds no voxel, or a recording is given and the session
// has no trajectory or rig; RecordingError for a recording that is not MCAP or does not cover the session;
// InputError for a trajectory that cannot be read; std::invalid_argument for a config the segmenter refuses;
// std::runtime_error naming the file when an image cannot be written.
SessionReport build_session_report(const session::SessionFolder& session, const std::filesystem::path& image_dir,
                                   const ReportConfig& config, const ProgressFn& progress,
                                   const std::filesystem::path& recording = {});

}  // namespace thermolio::analyze::report
