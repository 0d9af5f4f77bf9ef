#include "clients/analyze/MergeCommand.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "clients/analyze/align/SessionAligner.hpp"
#include "clients/analyze/epochs/TransformFile.hpp"
#include "clients/analyze/merge/MergedMap.hpp"
#include "clients/analyze/merge/SessionMerger.hpp"
#include "clients/analyze/segment/AnomaliesOnGlass.hpp"
#include "clients/analyze/segment/SurfaceSegmenter.hpp"
#include "clients/analyze/session/AnomalyJson.hpp"
#include "clients/analyze/session/SessionAnomalies.hpp"
#include "clients/analyze/session/SessionInputs.hpp"
#include "common/config/ConfigSchema.hpp"
#include "common/fusion/ThermalMapFile.hpp"
#include "common/mapio/PlyWriter.hpp"
#include "common/util/Time.hpp"
#include "common/util/Version.hpp"

namespace thermolio::analyze {

// A namespace of its own: the subcommands are one unity build, and their helpers' names must not meet.
namespace merge_cli {

namespace {

constexpr const char* kProgram = "thermolio-analyze merge";

struct MergeOptions {
  SessionInputOptions inputs;
  std::string out_dir;
  std::vector<std::string> transforms;  // NAME=FILE
  bool json = false;
  bool quiet = false;
  bool glass_filter = true;  // --no-glass-filter: keep the anomalies on window components (as `anomalies`)
  std::vector<std::string> sets;
  merge::MergeConfig config;
  anomaly::AnomalyConfig anomaly;
  align::AlignConfig align;
};

// Bad input (exit 2); the message names the input.
class MergeInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// An output that could not be written (exit 1).
class MergeOutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

nlohmann::json matrix_json(const Eigen::Isometry3d& T) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  return rows;
}

struct View {
  const session::SessionFolder* session = nullptr;
  std::string name;
  std::vector<fusion::VoxelRecord> voxels;
  std::optional<Trajectory> trajectory;
  Eigen::Isometry3d reference_from_session = Eigen::Isometry3d::Identity();
  std::string registration = "reference";  // "reference", "align" or the transform file
  std::optional<double> fitness_m2;        // align's fitness (or the transform file's "fitness")
  double overlap = std::nan("");
};

// The "fitness" of an align JSON given as --transform, if it has one (the transform itself is read by
// epochs::read_transform_file).
std::optional<double> fitness_of_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_object() && j.contains("fitness") && j["fitness"].is_number()) return j["fitness"].get<double>();
  return std::nullopt;
}

void apply_transforms(std::vector<View>& views, const std::vector<std::string>& args) {
  std::map<std::string, std::size_t> by_name;
  for (std::size_t i = 0; i < views.size(); ++i) {
    if (!by_name.emplace(views[i].name, i).second)
      throw MergeInputError("two sessions are named " + views[i].name + " (" +
                            views[by_name[views[i].name]].session->dir.string() + ", " +
                            views[i].session->dir.string() + "): --transform could not tell them apart");
  }
  std::string names;
  for (const View& v : views) names += (names.empty() ? "" : ", ") + v.name;
  for (const std::string& arg : args) {
    const std::size_t eq = arg.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
      throw MergeInputError("--transform " + arg + ": want NAME=FILE.json (NAME a session's folder name)");
    const std::string name = arg.substr(0, eq), file = arg.substr(eq + 1);
    const auto it = by_name.find(name);
    if (it == by_name.end())
      throw MergeInputError("--transform " + arg + ": no session named '" + name + "' among " + names);
    View& v = views[it->second];
    if (it->second == 0)
      throw MergeInputError("--transform " + arg + ": " + name +
                            " is the reference (the first session): the others are taken into its frame");
    if (v.registration != "reference")
      throw MergeInputError("--transform " + arg + ": a second transform for " + name);
    try {
      v.reference_from_session = epochs::read_transform_file(file);
    } catch (const epochs::TransformFileError& e) {
      throw MergeInputError("--transform " + name + ": " + e.what());
    }
    v.registration = file;
    v.fitness_m2 = fitness_of_file(file);
  }
  for (std::size_t i = 1; i < views.size(); ++i)
    if (views[i].registration == "reference") views[i].registration = "align";
}

// Registers every view without a transform file onto the first with align's SessionAligner; a refusal is an
// error naming both sessions and every failed rule.
void register_views(std::vector<View>& views, const align::AlignConfig& config,
                    const std::function<void(std::string_view)>& progress) {
  const View& ref = views.front();
  align::SessionAligner aligner(config);
  aligner.set_progress(progress);
  for (std::size_t i = 1; i < views.size(); ++i) {
    View& v = views[i];
    if (v.registration != "align") continue;
    progress("registering " + v.name + " onto " + ref.name + " (align)");
    const align::AlignResult r =
        aligner.align({ref.session->dir.string(), ref.voxels, ref.trajectory ? &*ref.trajectory : nullptr},
                      {v.session->dir.string(), v.voxels, v.trajectory ? &*v.trajectory : nullptr});
    if (!r.trustworthy) {
      std::string why;
      for (const std::string& s : r.refusals) why += (why.empty() ? "" : "; ") + s;
      throw MergeInputError("refused to register " + v.name + " (" + v.session->dir.string() + ") onto " +
                            ref.name + " (" + ref.session->dir.string() + "): " + why +
                            "; give --transform " + v.name + "=FILE.json if you know the pose");
    }
    v.reference_from_session = r.a_from_b;
    v.fitness_m2 = r.figures.agreement.fitness_m2;
    v.overlap = r.figures.agreement.overlap_fraction;
  }
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw MergeOutputError(path.string() + ": cannot write");
}

void copy_into(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::error_code ec;
  std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing, ec);
  if (ec) throw MergeOutputError("cannot copy " + from.string() + " to " + to.string() + ": " + ec.message());
}

nlohmann::json anomaly_json(std::size_t id, const anomaly::Anomaly& a, const merge::PersistentAnomaly& p,
                            const std::vector<View>& views, const merge::MergeResult& r) {
  nlohmann::json detected = nlohmann::json::array(), observed = nlohmann::json::array(),
                 matches = nlohmann::json::array();
  for (std::size_t s = 0; s < views.size(); ++s) {
    if (p.observed_mask >> s & 1u) observed.push_back(views[s].name);
    if (p.detected_mask >> s & 1u) {
      detected.push_back(views[s].name);
      const anomaly::Anomaly& own = r.session_anomalies[s][static_cast<std::size_t>(p.match[s])];
      matches.push_back({{"session", views[s].name},
                         {"index", p.match[s] + 1},
                         {"distance_m", p.match_distance_m[s]},
                         {"kind", std::string(anomaly::to_string(own.kind))},
                         {"delta_temperature_c", own.delta_temperature_c},
                         {"confidence", own.confidence}});
    }
  }
  nlohmann::json j = analyze::anomaly_json(a);
  j["id"] = id + 1;
  j["views"] = p.views;
  j["detected_by"] = detected;
  j["observed_by"] = p.observed_by;
  j["observed_by_sessions"] = observed;
  j["merged_confidence"] = p.merged_confidence;
  j["best_single_confidence"] = p.best_single_confidence;
  j["confidence"] = p.confidence;  // the merged one (persistence), not the single map's
  j["matches"] = matches;
  return j;
}

// A session's own anomalies (detected on its map alone): where, in its frame and in the reference's.
nlohmann::json own_anomalies_json(const std::vector<anomaly::Anomaly>& anomalies,
                                  const Eigen::Isometry3d& T) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < anomalies.size(); ++i) {
    const anomaly::Anomaly& a = anomalies[i];
    nlohmann::json j = analyze::anomaly_json(a);
    j["index"] = i + 1;
    j["centroid_reference_m"] = vec3_json(T * a.centroid_m);
    out.push_back(j);
  }
  return out;
}

int run_merge(MergeOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto progress = [&o, t0](std::string_view line) {
    if (!o.quiet)
      std::fprintf(stderr, "[merge %6.1f s] %.*s\n", seconds_since(t0), static_cast<int>(line.size()),
                   line.data());
  };
  try {
    config::ConfigSchema schema;
    schema.add_group("", &o.config).add_group("anomaly", &o.anomaly).add_group("align", &o.align);
    for (const std::string& assignment : o.sets) schema.set_assignment(assignment);
    schema.check("--set");
    o.align.validate("align");
  } catch (const std::exception& e) {  // ConfigError, KeyRefused, invalid_argument: the user's input
    std::fprintf(stderr, "%s: %s\n", kProgram, e.what());
    return kExitBadInput;
  }

  SessionInputs inputs;
  std::vector<View> views;
  std::optional<fusion::FusionConfig> grid;
  std::vector<std::string> warnings;
  const std::filesystem::path out_dir(o.out_dir);
  nlohmann::json timings;
  try {
    inputs = load_session_inputs(o.inputs, 2, merge::kMaxViews, {"map"});
    warnings = inputs.warnings;
    for (const std::string& w : warnings) progress("warning: " + w);
    std::error_code ec;
    for (const session::SessionFolder& s : inputs.sessions)
      if (std::filesystem::equivalent(s.dir, out_dir, ec))
        throw MergeInputError("--out " + o.out_dir + " is the input session " + s.dir.string());
    if (std::filesystem::exists(out_dir) &&
        !(std::filesystem::is_directory(out_dir) && std::filesystem::is_empty(out_dir)))
      throw MergeInputError("--out " + o.out_dir + ": exists and is not an empty folder (not overwritten)");
    for (const session::SessionFolder& s : inputs.sessions) {
      View& v = views.emplace_back();
      v.session = &s;
      v.name = s.name();
    }
    apply_transforms(views, o.transforms);  // before the maps: a wrong argument costs no loading
    const auto t_load = std::chrono::steady_clock::now();
    for (View& v : views) {
      const session::SessionFolder& s = *v.session;
      progress("loading " + v.name + " " + s.dir.string());
      const std::string path = s.file("map").string();
      try {
        const fusion::ThermalVoxelMap map = fusion::load_map(path);
        if (!grid) grid = map.config();
        v.voxels = map.all_voxels();
      } catch (const std::exception& e) {
        throw MergeInputError(e.what());  // load_map names the file and the offset
      }
      if (v.voxels.empty()) throw MergeInputError(path + ": the map holds no voxels");
      if (s.manifest.files.count("trajectory"))
        v.trajectory = read_tum_trajectory(s.file("trajectory").string());
    }
    timings["load"] = seconds_since(t_load);
    const auto t_register = std::chrono::steady_clock::now();
    register_views(views, o.align, progress);
    timings["register"] = seconds_since(t_register);
  } catch (const session::SessionError& e) {
    std::fprintf(stderr, "%s: %s\n", kProgram, e.what());
    return kExitBadInput;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: %s\n", kProgram, e.what());
    return kExitBadInput;
  } catch (const MergeInputError& e) {
    std::fprintf(stderr, "%s: %s\n", kProgram, e.what());
    return kExitBadInput;
  }

  std::vector<merge::MergeInput> merge_inputs;
  for (const View& v : views)
    merge_inputs.push_back({v.name, v.session->manifest.session_id, v.voxels, v.reference_from_session});
  merge::MergeResult r;
  try {
    merge::SessionMerger merger(o.config, o.anomaly);
    merger.set_progress(progress);
    // Anomalies as `anomalies --session` finds them, so that the merged folder lists the same: the
    // segmentation (for the windows) beside the detection, the anomalies on glass set aside.
    merger.set_anomaly_finder([&o](std::span<const fusion::VoxelRecord> records) {
      std::future<segment::Segmentation> segmenting;
      if (o.glass_filter)
        segmenting = std::async(std::launch::async,
                                [records] { return segment::SurfaceSegmenter().segment(records); });
      anomaly::DetectionResult found = detect_session_anomalies(records, o.anomaly).result;
      if (o.glass_filter) segment::set_aside_anomalies_on_glass(found, segmenting.get());
      return found;
    });
    r = merger.merge(merge_inputs, *grid);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "%s: %s\n", kProgram, e.what());
    return kExitBadInput;
  }
  for (const merge::StageTime& st : r.stages) timings[st.stage] = st.seconds;
  for (std::size_t s = 1; s < views.size(); ++s) {
    const merge::ViewCoverage& c = r.coverage[s];
    // A view that shares (almost) nothing with those before it is either another structure or misplaced.
    if (c.area_m2 > 0 && c.added_area_m2 >= 0.98 * c.area_m2) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "%s shares no surface with the sessions before it (adds %.1f of its %.1f m2): "
                    "check its registration (%s)",
                    views[s].name.c_str(), c.added_area_m2, c.area_m2, views[s].registration.c_str());
      warnings.push_back(line);
      progress(std::string("warning: ") + line);
    }
  }

  // The merged session folder.
  const auto t_write = std::chrono::steady_clock::now();
  const View& ref = views.front();
  nlohmann::json outputs = nlohmann::json::array();
  std::vector<uint32_t> view_counts(r.fused.views_mask.size());
  for (std::size_t i = 0; i < view_counts.size(); ++i)
    view_counts[i] = static_cast<uint32_t>(std::popcount(r.fused.views_mask[i]));
  std::map<uint32_t, std::size_t> histogram;
  for (const uint32_t c : view_counts) ++histogram[c];
  nlohmann::json summary;
  int rc = kExitOk;
  try {
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) throw MergeOutputError("cannot create " + out_dir.string() + ": " + ec.message());
    session::SessionManifest m;
    m.device_id = ref.session->manifest.device_id;
    m.site = ref.session->manifest.site;
    m.session_id = ref.session->manifest.session_id + "-merged";
    m.software_version = std::string(util::software_version());
    m.utc_offset_h = ref.session->manifest.utc_offset_h;
    for (const View& v : views) {
      const session::SessionManifest& vm = v.session->manifest;
      m.merged_from.push_back({v.name, vm.session_id});
      if (!vm.has_data_span()) continue;
      m.start_ns = m.start_ns == 0 ? vm.start_ns : std::min(m.start_ns, vm.start_ns);
      m.end_ns = std::max(m.end_ns, vm.end_ns);
    }
    try {
      fusion::save_map(r.merged_map->map, (out_dir / "map.tlmap").string());
    } catch (const std::exception& e) {
      throw MergeOutputError(e.what());
    }
    m.files["map"] = "map.tlmap";
    mapio::ExportOptions ply;
    ply.extra_properties.push_back({"views", view_counts});
    try {
      mapio::write_ply((out_dir / "map.ply").string(), r.fused.voxels, ply);
    } catch (const std::exception& e) {
      throw MergeOutputError(e.what());
    }
    m.files["cloud"] = "map.ply";
    m.map_voxels = r.merged_map->map.voxel_count();
    // The reference's frame is the merged model's: its trajectory, calibration and configuration stand for
    // the folder (the others' are in their own folders, named in merged_from).
    for (const auto& [role, file] : {std::pair{"trajectory", "trajectory.tum"}, std::pair{"rig", "rig.yaml"},
                                     std::pair{"config", "config.yaml"}}) {
      if (!ref.session->manifest.files.count(role)) continue;
      copy_into(ref.session->file(role), out_dir / file);
      m.files[role] = file;
    }
    m.poses = ref.session->manifest.poses;
    m.trajectory_segments = ref.session->manifest.trajectory_segments;
    m.files["merge"] = "merge.json";
    for (const auto& [role, file] : m.files) outputs.push_back((out_dir / file).string());
    outputs.push_back((out_dir / session::kManifestFile).string());

    nlohmann::json sessions = nlohmann::json::array();
    for (std::size_t s = 0; s < views.size(); ++s) {
      const View& v = views[s];
      const merge::ViewCoverage& c = r.coverage[s];
      sessions.push_back(
          {{"name", v.name},
           {"folder", v.session->dir.string()},
           {"session_id", v.session->manifest.session_id},
           {"voxels", v.voxels.size()},
           {"area_m2", c.area_m2},
           {"added_area_m2", c.added_area_m2},
           {"patches", c.patches},
           {"added_patches", c.added_patches},
           {"voxels_kept", r.fused.voxels_kept[s]},
           {"patches_best", r.fused.patches_won[s]},
           {"anomalies", own_anomalies_json(r.session_anomalies[s], v.reference_from_session)},
           {"registration", v.registration},
           {"fitness", v.fitness_m2 ? nlohmann::json(*v.fitness_m2) : nlohmann::json(nullptr)},
           {"overlap", std::isfinite(v.overlap) ? nlohmann::json(v.overlap) : nlohmann::json(nullptr)},
           {"transform", matrix_json(v.reference_from_session)}});
    }
    nlohmann::json views_histogram = nlohmann::json::object();
    for (const auto& [count, voxels] : histogram) views_histogram[std::to_string(count)] = voxels;
    nlohmann::json anomalies = nlohmann::json::array();
    for (std::size_t i = 0; i < r.merged_anomalies.anomalies.size(); ++i)
      anomalies.push_back(anomaly_json(i, r.merged_anomalies.anomalies[i], r.persistence[i], views, r));
    summary = {{"output", out_dir.string()},
               {"reference", ref.name},
               {"sessions", sessions},
               {"merged_area_m2", r.merged_area_m2},
               {"merged_patches", r.merged_patches},
               {"patch_size_m", o.config.patch_size_m},
               {"voxels", r.fused.voxels.size()},
               {"voxel_size_m", grid->voxel_size_m},
               {"views_histogram", views_histogram},
               {"gap_voxels", r.fused.gap_voxels},
               {"dropped_voxels", r.fused.dropped_voxels},
               {"same_cell_voxels", r.fused.same_cell_voxels},
               {"anomalies", anomalies},
               {"outputs", outputs},
               {"warnings", warnings}};
    timings["write"] = seconds_since(t_write);
    timings["total"] = seconds_since(t0);
    summary["timings_s"] = timings;
    write_text(out_dir / "merge.json", summary.dump(2) + "\n");
    m.saved_ns = util::now_ns();
    // The manifest last: a folder with a session.json is a whole session.
    write_text(out_dir / session::kManifestFile, session::to_json(m).dump(2) + "\n");
  } catch (const MergeOutputError& e) {
    std::fprintf(stderr, "%s: %s\n", kProgram, e.what());
    rc = kExitOutputError;
  }
  if (summary.is_null()) return rc;

  if (o.json) {
    std::printf("%s\n", summary.dump(2).c_str());
  } else {
    std::printf("merge: %zu sessions into %s (frame and grid of %s, %.3f m voxels)\n", views.size(),
                out_dir.string().c_str(), ref.name.c_str(), grid->voxel_size_m);
    std::printf("  %-16s %10s %12s %14s %10s %12s  %s\n", "session", "voxels", "area m2", "added m2", "kept",
                "fitness m2", "registration");
    for (std::size_t s = 0; s < views.size(); ++s) {
      const View& v = views[s];
      std::printf("  %-16s %10zu %12.2f %14.2f %10zu %12s  %s\n", v.name.c_str(), v.voxels.size(),
                  r.coverage[s].area_m2, r.coverage[s].added_area_m2, r.fused.voxels_kept[s],
                  v.fitness_m2 ? (std::to_string(*v.fitness_m2)).c_str() : "-", v.registration.c_str());
    }
    std::printf("  merged: %zu voxels, %.2f m2", r.fused.voxels.size(), r.merged_area_m2);
    for (const auto& [count, voxels] : histogram) std::printf(", %zu voxels seen by %u", voxels, count);
    std::printf("\n  anomalies: %zu on the merged model\n", r.merged_anomalies.anomalies.size());
    for (std::size_t i = 0; i < r.merged_anomalies.anomalies.size(); ++i) {
      const anomaly::Anomaly& a = r.merged_anomalies.anomalies[i];
      const merge::PersistentAnomaly& p = r.persistence[i];
      std::printf(
          "    %3zu %-14s (%7.2f %7.2f %7.2f) dT %+5.2f  %.2f m2  views %d of %d observing  "
          "confidence %.2f (merged %.2f)\n",
          i + 1, std::string(anomaly::to_string(a.kind)).c_str(), a.centroid_m.x(), a.centroid_m.y(),
          a.centroid_m.z(), a.delta_temperature_c, a.area_m2, p.views, p.observed_by, p.confidence,
          p.merged_confidence);
    }
    for (const std::string& w : warnings) std::printf("  warning: %s\n", w.c_str());
  }
  std::fflush(stdout);
  return rc;
}

}  // namespace

}  // namespace merge_cli

Subcommand add_merge_command(CLI::App& parent) {
  auto o = std::make_shared<merge_cli::MergeOptions>();
  CLI::App* app = parent.add_subcommand(
      "merge",
      "Fuse sessions of one structure taken from different viewpoints into one model: every session "
      "registered\n"
      "into the first (align, unless --transform NAME=FILE gives its pose; a refused registration is an "
      "error\n"
      "naming the session), each patch of surface from its best view by the fusion's quality weight, "
      "per-voxel\n"
      "view counts; the area each view adds; anomalies with the views that detected them and a confidence\n"
      "raised by persistence. OUT becomes a session folder (anomalies, render, export, report take it).\n"
      "Example:\n"
      "  thermolio-analyze merge --session site/west --session site/east --out site/merged --json");
  add_session_input_options(app, o->inputs);
  app->add_option("--out", o->out_dir, "The merged session folder to write (new, or an empty folder)")
      ->required();
  app->add_option("--transform", o->transforms,
                  "NAME=FILE.json, repeatable: session NAME's pose in the first's frame, as `align --json` "
                  "prints it (instead of registering it)");
  app->add_flag("--json", o->json, "Print the summary (merge.json) as JSON");
  app->add_flag("-q,--quiet", o->quiet, "No progress on stderr");
  app->add_flag("!--no-glass-filter", o->glass_filter,
                "Keep anomalies on window components (by default each model is segmented, as `anomalies` "
                "does, and anomalies on glass are set aside)");
  std::string keys;
  for (const config::KeyDecl& k : config::keys_of<merge::MergeConfig>()) {
    const std::string allowed = k.kind->allowed();
    keys += "\n  " + k.name + (allowed.empty() ? "" : " (" + allowed + ")") + ": " + k.help;
  }
  keys +=
      "\n  anomaly.KEY: a key of `anomalies` (anomalies --help); align.KEY: a key of `align` (align --help)";
  app->add_option("--set", o->sets, "KEY=VALUE, repeatable: a key of the merge. Keys:" + keys);
  return {app, [o] { return merge_cli::run_merge(*o); }};
}

}  // namespace thermolio::analyze
