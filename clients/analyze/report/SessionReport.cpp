#include "clients/analyze/report/SessionReport.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <future>
#include <map>

#include "clients/analyze/report/HtmlWriter.hpp"
#include "clients/analyze/segment/AnomaliesOnGlass.hpp"
#include "clients/analyze/segment/ComponentTable.hpp"
#include "clients/analyze/segment/SurfaceSegmenter.hpp"
#include "clients/analyze/session/SessionAnomalies.hpp"
#include "clients/analyze/session/SessionInputs.hpp"

namespace thermolio::analyze::report {

namespace {

// The component most of the anomaly's voxels belong to.
std::optional<uint32_t> majority_component(const anomaly::Anomaly& a, const segment::Segmentation& s) {
  std::map<uint32_t, std::size_t> votes;
  for (const uint32_t i : a.voxel_indices) {
    if (i >= s.voxel_component.size()) continue;
    const uint32_t c = s.voxel_component[i];
    if (c != segment::Segmentation::kNoComponent) ++votes[c];
  }
  if (votes.empty()) return std::nullopt;
  return std::max_element(votes.begin(), votes.end(), [](const auto& x, const auto& y) { return x.second < y.second; })
      ->first;
}

}  // namespace

SessionReport build_session_report(const session::SessionFolder& session, const std::filesystem::path& image_dir,
                                   const ReportConfig& config, const ProgressFn& progress,
                                   const std::filesystem::path& recording) {
  const auto t0 = std::chrono::steady_clock::now();
  SessionReport r;
  r.session = session;
  const std::string name = session.name();
  const auto say = [&](const std::string& what) {
    if (progress) progress(name + ": " + what);
  };
  std::error_code ec;
  std::filesystem::create_directories(image_dir, ec);
  if (ec) throw std::runtime_error(image_dir.string() + ": cannot create the folder: " + ec.message());

  say("reading the map");
  const std::vector<fusion::VoxelRecord> voxels = load_session_voxels(session);
  if (voxels.empty()) throw session::SessionError(session.file("map").string() + ": the map holds no voxels");
  r.voxels = voxels.size();
  r.voxel_size_m = map_voxel_size_m(voxels);

  // The two analyses are independent single-threaded classes: one on a thread of its own.
  say(printf_string("%zu voxels; finding anomalies and components (two threads)", voxels.size()));
  std::future<segment::Segmentation> segmenting = std::async(std::launch::async, [&voxels, &config] {
    return segment::SurfaceSegmenter(config.segment).segment(voxels);
  });
  SessionAnomalies found = detect_session_anomalies(voxels, config.anomaly);
  const segment::Segmentation seg = segmenting.get();
  segment::set_aside_anomalies_on_glass(found.result, seg);  // as `anomalies` does
  say(printf_string("%zu anomalies, %zu components", found.result.anomalies.size(), seg.components.size()));
  r.set_aside = found.result.set_aside.size();
  r.examined_area_m2 = found.result.examined_area_m2;
  r.segment_notes = seg.notes;

  // Anomalies on components.
  std::map<uint32_t, std::vector<std::size_t>> anomalies_of_component;
  std::array<std::vector<std::size_t>, segment::kSurfaceClassCount> anomalies_of_class;
  for (std::size_t i = 0; i < found.result.anomalies.size(); ++i) {
    AnomalyEntry e;
    e.id = i + 1;
    e.anomaly = std::move(found.result.anomalies[i]);
    e.component_id = majority_component(e.anomaly, seg);
    if (e.component_id) {
      const segment::SurfaceClass k = seg.components[*e.component_id].surface_class;
      e.component_class = std::string(segment::surface_class_name(k));
      anomalies_of_component[*e.component_id].push_back(e.id);
      anomalies_of_class[static_cast<std::size_t>(k)].push_back(e.id);
    }
    e.anomaly.voxel_indices.clear();  // not needed further, and large
    e.anomaly.voxel_indices.shrink_to_fit();
    r.anomalies.push_back(std::move(e));
  }

  // Classes: totals, temperature statistics over their voxels, histograms.
  std::array<std::vector<float>, segment::kSurfaceClassCount> class_temperatures;
  std::vector<float> all_temperatures;
  all_temperatures.reserve(voxels.size());
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    all_temperatures.push_back(voxels[i].temperature_c);
    if (seg.voxel_component[i] != segment::Segmentation::kNoComponent)
      class_temperatures[static_cast<std::size_t>(seg.class_of_voxel(i))].push_back(voxels[i].temperature_c);
  }
  const auto totals = segment::class_totals(seg);
  for (std::size_t k = 0; k < totals.size(); ++k) {
    if (totals[k].components == 0) continue;
    ClassEntry c;
    c.surface_class = static_cast<segment::SurfaceClass>(k);
    c.components = totals[k].components;
    c.voxels = totals[k].voxels;
    c.area_m2 = totals[k].area_m2;
    c.temperature = temperature_stats(class_temperatures[k]);
    c.anomaly_ids = anomalies_of_class[k];
    r.classes.push_back(c);
  }
  std::sort(r.classes.begin(), r.classes.end(), [](const ClassEntry& a, const ClassEntry& b) { return a.area_m2 > b.area_m2; });
  for (const segment::SegmentedComponent& c : seg.components) {
    if (segment::is_clutter(c)) {
      ++r.clutter_components;
      continue;
    }
    ComponentEntry e{c, {}};
    if (const auto it = anomalies_of_component.find(c.id); it != anomalies_of_component.end()) e.anomaly_ids = it->second;
    r.components.push_back(std::move(e));
  }
  std::sort(r.components.begin(), r.components.end(),
            [](const ComponentEntry& a, const ComponentEntry& b) { return a.component.area_m2 > b.component.area_m2; });

  // The calibration and the run.
  if (session.manifest.files.count("status")) {
    r.status = read_status_facts(session.file("status"));
  } else {
    r.status.error = "the session saved no status.json";
  }
  if (session.manifest.files.count("trajectory")) {
    r.trajectory = read_trajectory_facts(session.file("trajectory"));
  } else {
    r.trajectory.error = "the session has no trajectory (lio.enabled was false)";
  }
  if (session.manifest.files.count("rig")) {
    try {
      r.rig = rig::RigCalibration::load_file(session.file("rig").string());
    } catch (const std::exception& e) {
      r.rig_error = e.what();
    }
  } else {
    r.rig_error = "the session saved no rig.yaml";
  }

  // Renderings.
  r.range = mapio::robust_range(voxels);
  if (!(r.range.max_c - r.range.min_c >= 0.1)) {
    const double mid = 0.5 * (r.range.min_c + r.range.max_c);
    r.range = {mid - 0.5, mid + 0.5};
  }
  const double front = front_azimuth_deg(voxels, r.trajectory.positions_m);
  say("rendering the model's views");
  ModelViews views = render_model_views(voxels, r.anomalies, front, r.range, image_dir, "", config.views);
  r.views = std::move(views.views);
  r.overview = std::move(views.overview);
  say(printf_string("rendering %zu anomalies' crops and close-ups",
                    std::min(r.anomalies.size(), config.max_anomaly_views)));
  for (AnomalyEntry& e : r.anomalies) {
    if (e.id > config.max_anomaly_views) {
      ++r.anomalies_without_views;
      continue;
    }
    try {
      render_anomaly_views(voxels, e, observer_side_normal(e.anomaly, r.trajectory.positions_m),
                           r.trajectory.positions_m, image_dir, "", config.views);
    } catch (const std::invalid_argument& ex) {
      r.warnings.push_back(printf_string("anomaly %zu: ", e.id) + ex.what());
    }
  }

  if (!recording.empty()) {
    if (!session.manifest.files.count("trajectory"))
      throw session::SessionError(session.dir.string() + ": no trajectory.tum: the frames of --recording " +
                                  recording.string() + " are placed by it");
    if (!r.rig)
      throw session::SessionError(session.dir.string() + ": the frames of --recording " + recording.string() +
                                  " need the rig's camera and extrinsics: " + r.rig_error);
    say("choosing each anomaly's best thermal frame in " + recording.string());
    const Trajectory trajectory = read_tum_trajectory(session.file("trajectory").string());
    std::vector<AnomalyTarget> targets;
    for (const AnomalyEntry& e : r.anomalies) {
      if (e.id > config.max_anomaly_views) break;
      targets.push_back({e.anomaly.centroid_m, observer_side_normal(e.anomaly, r.trajectory.positions_m)});
    }
    std::string correction_note;
    const radiometry::SurfaceCorrection correction = session_surface_correction(session, correction_note);
    const OcclusionCells occlusion(voxels, config.frames.occlusion_cell_m);
    const RecordingFrames frames = choose_anomaly_frames(recording, session.manifest.device_id, trajectory, *r.rig,
                                                         targets, config.frames, correction, &occlusion);
    r.recording = recording.string();
    r.recording_frames = frames.frames_in_span;
    r.recording_emissivity = correction.emissivity;
    r.recording_reflected_c = correction.reflected_temperature_c;
    for (const std::string* n : {&frames.note, static_cast<const std::string*>(&correction_note)})
      if (!n->empty()) r.recording_note += (r.recording_note.empty() ? "" : "; ") + *n;
    std::size_t shown = 0;
    for (std::size_t i = 0; i < targets.size(); ++i) {
      if (!frames.frames[i]) continue;
      render_frame_crop(r.anomalies[i], *frames.frames[i], r.rig->camera.intrinsics, session.manifest.utc_offset_h,
                        image_dir, "", config.views);
      ++shown;
    }
    say(printf_string("%zu of %zu anomalies seen in the %zu frames within the session (%zu better views hidden "
                      "behind the model)",
                      shown, targets.size(), frames.frames_in_span, frames.occluded));
  }

  say("drawing the histograms");
  const std::filesystem::path all_png = image_dir / "histogram-model.png";
  write_temperature_histogram(all_png.string(), all_temperatures, r.range, "The whole model", config.histogram);
  r.histograms.push_back({all_png, "The whole model",
                          "Share of the model's voxels per temperature bin over the renderings' range; the bars "
                          "wear the renderings' colours."});
  // The classes' plots are shown half as wide: twice the pixels' text size, no info line (the table has it).
  HistogramConfig small = config.histogram;
  small.width_px = config.histogram.width_px * 4 / 7;
  small.height_px = config.histogram.height_px;
  small.font_px = 1.25 * config.histogram.font_px;
  small.show_info = false;
  for (const ClassEntry& c : r.classes) {
    const std::size_t k = static_cast<std::size_t>(c.surface_class);
    if (class_temperatures[k].size() < config.min_class_histogram_voxels) continue;
    const std::string cls(segment::surface_class_name(c.surface_class));
    const std::filesystem::path png = image_dir / ("histogram-" + cls + ".png");
    write_temperature_histogram(png.string(), class_temperatures[k], r.range,
                                printf_string("%s (%zu component%s)", cls.c_str(), c.components,
                                              c.components == 1 ? "" : "s"),
                                small);
    r.histograms.push_back({png, cls, ""});
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace thermolio::analyze::report
