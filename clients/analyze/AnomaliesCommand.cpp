#include "clients/analyze/AnomaliesCommand.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <future>
#include <memory>
#include <nlohmann/json.hpp>

#include "clients/analyze/session/AnomalyJson.hpp"
#include "clients/analyze/session/SessionAnomalies.hpp"
#include "clients/analyze/segment/AnomaliesOnGlass.hpp"
#include "clients/analyze/segment/SurfaceSegmenter.hpp"
#include "clients/analyze/session/SessionInputs.hpp"
#include "common/config/ConfigSchema.hpp"
#include "common/config/KeyHelp.hpp"
#include "common/mapio/CloudWriter.hpp"

namespace thermolio::analyze {

namespace {

struct AnomaliesOptions {
  SessionInputOptions inputs;
  bool json = false;
  std::string out_path;
  std::string delta_map_path;
  std::vector<std::string> sets;
  anomaly::AnomalyConfig config;
  bool glass_filter = true;  // --no-glass-filter: keep the anomalies on window components
};

nlohmann::json anomaly_json(const anomaly::Anomaly& a, std::size_t id) {
  nlohmann::json j = analyze::anomaly_json(a);
  j["id"] = id;
  return j;
}

int run_anomalies(AnomaliesOptions o) {
  const char* name = "thermolio-analyze anomalies";
  try {
    config::ConfigSchema schema;
    schema.add_group("", &o.config);
    for (const std::string& assignment : o.sets) schema.set_assignment(assignment);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: --set: %s\n", name, e.what());
    return kExitBadInput;
  }
  SessionInputs inputs;
  std::vector<fusion::VoxelRecord> records;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    inputs = load_session_inputs(o.inputs, 1, 1, {"map"});
    records = load_session_voxels(inputs.sessions.front());
  } catch (const session::SessionError& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return kExitBadInput;
  }
  for (const std::string& w : inputs.warnings) std::fprintf(stderr, "%s: warning: %s\n", name, w.c_str());
  const session::SessionFolder& s = inputs.sessions.front();
  if (records.empty()) {
    std::fprintf(stderr, "%s: %s: the map holds no voxels\n", name, s.dir.c_str());
    return kExitBadInput;
  }
  const auto t1 = std::chrono::steady_clock::now();
  std::fprintf(stderr, "%s: %s: %zu voxels of %.3f m; examining the surfaces\n", name, s.dir.c_str(), records.size(),
               map_voxel_size_m(records));
  // The segmentation (for the windows) runs beside the detection.
  std::future<segment::Segmentation> segmenting;
  if (o.glass_filter)
    segmenting = std::async(std::launch::async, [&records] { return segment::SurfaceSegmenter().segment(records); });
  SessionAnomalies found = detect_session_anomalies(records, o.config);
  std::size_t on_glass = 0;
  if (o.glass_filter) on_glass = segment::set_aside_anomalies_on_glass(found.result, segmenting.get());
  const float voxel_size_m = found.voxel_size_m;
  const anomaly::DetectionResult& result = found.result;
  const auto t2 = std::chrono::steady_clock::now();
  const auto seconds = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };

  nlohmann::json j{{"session", {{"folder", s.dir.string()}, {"name", s.name()}, {"session_id", s.manifest.session_id},
                                {"device_id", s.manifest.device_id}}},
                   {"voxel_size_m", voxel_size_m},
                   {"voxels", result.voxels},
                   {"examined_voxels", result.examined_voxels},
                   {"examined_area_m2", result.examined_area_m2},
                   {"edge_voxels", result.edge_voxels},
                   {"clutter_voxels", result.clutter_voxels},
                   {"surface_patches", result.patches},
                   {"anomalies", nlohmann::json::array()},
                   {"set_aside", nlohmann::json::array()},
                   {"set_aside_on_glass", on_glass},
                   {"warnings", inputs.warnings},
                   {"timings_s", {{"load", seconds(t0, t1)}, {"detect", seconds(t1, t2)}}}};
  for (std::size_t i = 0; i < result.anomalies.size(); ++i) j["anomalies"].push_back(anomaly_json(result.anomalies[i], i + 1));
  for (const anomaly::SetAside& a : result.set_aside)
    j["set_aside"].push_back({{"centroid_m", vec3_json(a.centroid_m)},
                              {"area_m2", a.area_m2},
                              {"delta_temperature_c", a.delta_temperature_c},
                              {"edge_width_m", a.edge_width_m},
                              {"reason", a.reason}});
  if (!o.delta_map_path.empty()) {
    std::vector<fusion::VoxelRecord> delta;
    delta.reserve(records.size());
    for (std::size_t i = 0; i < records.size(); ++i) {
      if (std::isnan(result.delta_temperature_c[i])) continue;
      fusion::VoxelRecord r = records[i];
      r.temperature_c = result.delta_temperature_c[i];
      delta.push_back(r);
    }
    try {
      mapio::write_cloud(o.delta_map_path, delta, mapio::ExportOptions{});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", name, e.what());
      return kExitOutputError;
    }
  }
  if (!o.out_path.empty()) {
    std::ofstream out(o.out_path);
    out << j.dump(2) << '\n';
    if (!out) {
      std::fprintf(stderr, "%s: cannot write %s\n", name, o.out_path.c_str());
      return kExitOutputError;
    }
  }
  if (o.json) {
    std::printf("%s\n", j.dump(2).c_str());
    return kExitOk;
  }
  std::printf("%s: %zu anomalies on %.1f m^2 of examined surface (%zu voxels; %zu at edges, %zu clutter), %zu set "
              "aside; %.1f s\n",
              s.name().c_str(), result.anomalies.size(), result.examined_area_m2, result.examined_voxels,
              result.edge_voxels, result.clutter_voxels, result.set_aside.size(), seconds(t1, t2));
  std::printf("%4s %-15s %26s %9s %8s %8s %7s %6s\n", "id", "kind", "centroid (m)", "area m2", "length", "dT C",
              "peak C", "conf");
  for (std::size_t i = 0; i < result.anomalies.size(); ++i) {
    const anomaly::Anomaly& a = result.anomalies[i];
    std::printf("%4zu %-15s %8.2f %8.2f %8.2f %9.3f %8.2f %8.2f %7.2f %6.2f\n", i + 1,
                std::string(anomaly::to_string(a.kind)).c_str(), a.centroid_m.x(), a.centroid_m.y(), a.centroid_m.z(),
                a.area_m2, a.length_m, a.delta_temperature_c, a.peak_delta_temperature_c, a.confidence);
  }
  for (const anomaly::SetAside& a : result.set_aside)
    std::printf("  set aside at %.2f %.2f %.2f (%.2f m^2, dT %.2f C, edge %.3f m): %s\n", a.centroid_m.x(),
                a.centroid_m.y(), a.centroid_m.z(), a.area_m2, a.delta_temperature_c, a.edge_width_m, a.reason);
  return kExitOk;
}

}  // namespace

Subcommand add_anomalies_command(CLI::App& parent) {
  auto o = std::make_shared<AnomaliesOptions>();
  CLI::App* app = parent.add_subcommand(
      "anomalies",
      "Thermal anomalies on a saved session's model: clusters of voxels warmer or colder than their own\n"
      "surface's background (moisture, cracks, delamination, thermal bridges), each with its centroid, extent,\n"
      "area, mean dT and confidence. Edges between surfaces and large sharp-edged regions (reflections in glass)\n"
      "are not reported as anomalies.\n"
      "Example: thermolio-analyze anomalies --session out/sessions/walk --json");
  add_session_input_options(app, o->inputs);
  app->add_flag("--json", o->json, "Print the result as JSON (anomalies, set_aside, examined area, timings)");
  app->add_option("--out", o->out_path, "Also write the JSON result to this file");
  app->add_flag("!--no-glass-filter", o->glass_filter,
                "Keep the anomalies on window components (by default the session is segmented, as `segment` "
                "does, and anomalies on glass are set aside: a pane shows a reflection, not its temperature)");
  app->add_option("--delta-map", o->delta_map_path,
                  "Write the examined voxels with dT against their surface's background in place of the "
                  "temperature (.ply, .pcd, .las, .csv): `render --cloud` shows where the detector looks");
  app->add_option("--set", o->sets,
                  "KEY=VALUE, repeatable: a key of the detection. Keys:" +
                      config::key_help_lines(config::keys_of<anomaly::AnomalyConfig>()));
  return {app, [o] { return run_anomalies(*o); }};
}

}  // namespace thermolio::analyze
