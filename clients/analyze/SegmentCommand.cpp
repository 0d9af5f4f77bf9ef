#include "clients/analyze/SegmentCommand.hpp"

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "clients/analyze/segment/ComponentTable.hpp"
#include "clients/analyze/segment/SurfaceSegmenter.hpp"
#include "clients/analyze/session/SessionInputs.hpp"
#include "common/config/ConfigSchema.hpp"
#include "common/config/KeyHelp.hpp"

namespace thermolio::analyze {

namespace {

using segment::Segmentation;
using segment::SegmentedComponent;
using segment::SurfaceClass;

struct SegmentOptions {
  SessionInputOptions sessions;
  bool json = false;
  std::string labels_out;
  std::vector<std::string> sets;  // --set KEY=VALUE over the segmenter's config
  segment::SegmenterConfig config;
};

nlohmann::json point_json(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

nlohmann::json component_json(const SegmentedComponent& c) {
  const segment::TemperatureSummary& t = c.temperature;
  return {{"id", c.id},
          {"class", std::string(segment::surface_class_name(c.surface_class))},
          {"voxels", c.voxels},
          {"area_m2", c.area_m2},
          {"min_m", point_json(c.min_m)},
          {"max_m", point_json(c.max_m)},
          {"temperature_mean_c", t.mean_c},
          {"temperature_min_c", t.min_c},
          {"temperature_max_c", t.max_c},
          {"temperature_p5_c", t.p5_c},
          {"temperature_p95_c", t.p95_c},
          {"hottest_m", point_json(t.hottest_m)},
          {"coldest_m", point_json(t.coldest_m)}};
}

// Every voxel: x y z (the map's frame), component id, class. CSV with a header line, or binary PLY whose
// comments name the classes by number.
void write_labels(const std::string& path, std::span<const fusion::VoxelRecord> voxels, const Segmentation& s) {
  const bool ply = path.size() > 4 && path.ends_with(".ply");
  if (!ply && !(path.size() > 4 && path.ends_with(".csv")))
    throw std::runtime_error(path + ": --labels-out takes a .csv or .ply file");
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  constexpr uint32_t kNone = Segmentation::kNoComponent;
  std::size_t rows = 0;
  for (const uint32_t c : s.voxel_component) rows += c != kNone ? 1 : 0;
  if (ply) {
    out << "ply\nformat binary_little_endian 1.0\ncomment thermolio-analyze segment: per voxel its component and "
           "class\n";
    for (std::size_t k = 0; k < segment::kSurfaceClassCount; ++k)
      out << "comment class " << k << " " << segment::kSurfaceClassNames[k] << "\n";
    out << "element vertex " << rows
        << "\nproperty float x\nproperty float y\nproperty float z\nproperty uint component\nproperty uchar "
           "class\nend_header\n";
  } else {
    out << "x,y,z,component,class\n";
  }
  char line[128];
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const uint32_t c = s.voxel_component[i];
    if (c == kNone) continue;
    const Eigen::Vector3f& p = voxels[i].position_m;
    const SurfaceClass k = s.components[c].surface_class;
    if (ply) {
      const float xyz[3] = {p.x(), p.y(), p.z()};
      const uint8_t class_index = static_cast<uint8_t>(k);
      out.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
      out.write(reinterpret_cast<const char*>(&c), sizeof c);
      out.write(reinterpret_cast<const char*>(&class_index), 1);
    } else {
      const int n = std::snprintf(line, sizeof line, "%.4f,%.4f,%.4f,%u,%s\n", p.x(), p.y(), p.z(), c,
                                  std::string(segment::surface_class_name(k)).c_str());
      out.write(line, n);
    }
  }
  out.flush();
  if (!out) throw std::runtime_error(path + ": write failed");
}

void print_table(const Segmentation& s, std::size_t voxels, double seconds) {
  std::printf("%zu voxels, %zu cells, %zu regions, %zu components in %.1f s\n", voxels, s.cells, s.regions,
              s.components.size(), seconds);
  if (s.ground_found)
    std::printf("ground: normal [%.4f %.4f %.4f], %.3f m below the origin\n", s.ground_normal.x(),
                s.ground_normal.y(), s.ground_normal.z(), s.ground_offset_m / s.ground_normal.z());
  std::printf("%-8s %9s %10s %8s %8s %8s %8s %8s\n", "class", "components", "voxels", "area_m2", "", "", "", "");
  const auto totals = segment::class_totals(s);
  for (std::size_t k = 0; k < totals.size(); ++k)
    if (totals[k].components)
      std::printf("%-8s %9zu %10zu %8.1f\n", std::string(segment::kSurfaceClassNames[k]).c_str(),
                  totals[k].components, totals[k].voxels, totals[k].area_m2);
  std::printf("\n%5s %-8s %9s %8s %7s %7s %7s %7s %7s  %-22s %-22s\n", "id", "class", "voxels", "area_m2",
              "mean_c", "min_c", "p5_c", "p95_c", "max_c", "hottest_m", "coldest_m");
  for (const SegmentedComponent& c : s.components) {
    if (segment::is_clutter(c)) continue;  // JSON and labels only
    const segment::TemperatureSummary& t = c.temperature;
    std::printf("%5u %-8s %9zu %8.2f %7.2f %7.2f %7.2f %7.2f %7.2f  %6.2f %6.2f %6.2f   %6.2f %6.2f %6.2f\n", c.id,
                std::string(segment::surface_class_name(c.surface_class)).c_str(), c.voxels, c.area_m2, t.mean_c,
                t.min_c, t.p5_c, t.p95_c, t.max_c, t.hottest_m.x(), t.hottest_m.y(), t.hottest_m.z(),
                t.coldest_m.x(), t.coldest_m.y(), t.coldest_m.z());
  }
  for (const std::string& n : s.notes) std::printf("note: %s\n", n.c_str());
}

int run_segment(SegmentOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<fusion::VoxelRecord> voxels;
  try {
    const SessionInputs inputs = load_session_inputs(o.sessions, 1, 1, {"map"});
    for (const std::string& w : inputs.warnings) std::fprintf(stderr, "thermolio-analyze segment: %s\n", w.c_str());
    voxels = load_session_voxels(inputs.sessions.front());
  } catch (const session::SessionError& e) {
    std::fprintf(stderr, "thermolio-analyze segment: %s\n", e.what());
    return kExitBadInput;
  }
  Segmentation s;
  try {
    config::ConfigSchema schema;
    schema.add_group("", &o.config);
    for (const std::string& assignment : o.sets) schema.set_assignment(assignment);
    s = segment::SurfaceSegmenter(o.config).segment(voxels);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "thermolio-analyze segment: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "thermolio-analyze segment: %s\n", e.what());
    return kExitBadInput;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  int rc = kExitOk;
  if (!o.labels_out.empty()) {
    try {
      write_labels(o.labels_out, voxels, s);
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "thermolio-analyze segment: %s\n", e.what());
      rc = kExitOutputError;
    }
  }
  if (o.json) {
    nlohmann::json j{{"voxels", voxels.size()}, {"cells", s.cells}, {"regions", s.regions}, {"seconds", seconds},
                     {"ground_found", s.ground_found}, {"ground_normal", point_json(s.ground_normal)},
                     {"ground_offset_m", s.ground_offset_m}, {"notes", s.notes},
                     {"components", nlohmann::json::array()}, {"classes", nlohmann::json::object()}};
    for (const SegmentedComponent& c : s.components) j["components"].push_back(component_json(c));
    const auto totals = segment::class_totals(s);
    for (std::size_t k = 0; k < totals.size(); ++k)
      j["classes"][std::string(segment::kSurfaceClassNames[k])] = {
          {"components", totals[k].components}, {"voxels", totals[k].voxels}, {"area_m2", totals[k].area_m2}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    print_table(s, voxels.size(), seconds);
  }
  return rc;
}

}  // namespace

Subcommand add_segment_command(CLI::App& parent) {
  auto o = std::make_shared<SegmentOptions>();
  CLI::App* app = parent.add_subcommand(
      "segment",
      "Split a saved session's thermal voxel map into structural components (ground, wall, window, column,\n"
      "stair, ramp, canopy, deck, railing, other): per component its class, voxels, area, box and\n"
      "temperatures (mean, min, max, p5, p95, where the hottest and coldest spots are).");
  add_session_input_options(app, o->sessions);
  app->add_flag("--json", o->json, "Print {\"components\": [...], \"classes\": {...}} as JSON instead of the table");
  app->add_option("--labels-out", o->labels_out,
                  "Write every voxel's x,y,z, component id and class to FILE.csv, or to FILE.ply (a uint "
                  "component and a uchar class property; comments name the classes)");
  app->add_option("--set", o->sets,
                  "KEY=VALUE, repeatable: a tunable of the segmentation. Keys:" +
                      config::key_help_lines(config::keys_of<segment::SegmenterConfig>()));
  return {app, [o] { return run_segment(*o); }};
}

}  // namespace thermolio::analyze
