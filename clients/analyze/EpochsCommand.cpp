#include "clients/analyze/EpochsCommand.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "clients/analyze/epochs/CurvesPlot.hpp"
#include "clients/analyze/epochs/EpochGrid.hpp"
#include "clients/analyze/epochs/EpochStatistics.hpp"
#include "clients/analyze/epochs/EpochsConfig.hpp"
#include "clients/analyze/epochs/TransformFile.hpp"
#include "clients/analyze/segment/SurfaceSegmenter.hpp"
#include "clients/analyze/session/SessionInputs.hpp"
#include "common/config/ConfigSchema.hpp"
#include "common/mapio/CloudWriter.hpp"
#include "common/render/Renderer.hpp"

namespace thermolio::analyze {

// A namespace of its own: the subcommands are one unity build, and their helpers' names must not meet.
namespace epochs_cli {

namespace {

constexpr const char* kProgram = "thermolio-analyze epochs";

struct EpochsOptions {
  SessionInputOptions inputs;
  std::string out_dir;
  bool json = false;
  std::vector<std::string> transforms;  // NAME=FILE
  std::string reference;
  std::string segment_from;  // the session whose map is segmented; "" the reference
  bool no_segment = false;
  std::vector<std::string> sets;  // --set KEY=VALUE over the configs below
  epochs::EpochsConfig config;
  segment::SegmenterConfig segment;
  render::RenderConfig render;
  epochs::CurvesPlotConfig curves;
};

// Bad input found while putting the epochs together (exit 2); the message names the input.
class EpochInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Epoch {
  const session::SessionFolder* session = nullptr;
  std::string name;
  double start_h = 0, end_h = 0, mid_h = 0;  // local time of day at the site
  int64_t mid_ns = 0;                        // UTC, the middle of the session's trajectory
  Eigen::Isometry3d T_reference_epoch = Eigen::Isometry3d::Identity();
  std::string transform_source;  // "reference", "assumed" (the same frame) or the transform file
  std::size_t voxels = 0;
  std::size_t cells = 0;  // cells of the grid holding this epoch's temperature
};

std::string clock_of(double h) {
  const long minutes = std::lround(h * 60.0);
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02ld:%02ld", (minutes / 60) % 24, minutes % 60);
  return buf;
}

// The sessions as epochs, ordered by their local time of day at the start (then by the UTC start).
std::vector<Epoch> order_epochs(const std::vector<session::SessionFolder>& sessions) {
  std::vector<Epoch> out;
  for (const session::SessionFolder& s : sessions) {
    const session::SessionManifest& m = s.manifest;
    if (!m.has_data_span())
      throw EpochInputError(s.dir.string() +
                            ": session.json has no data span (start_ns, end_ns), so no time of day");
    Epoch e;
    e.session = &s;
    e.name = s.name();
    e.start_h = session::local_time_of_day_h(m.start_ns, m.utc_offset_h);
    e.end_h = session::local_time_of_day_h(m.end_ns, m.utc_offset_h);
    e.mid_ns = m.start_ns + (m.end_ns - m.start_ns) / 2;
    e.mid_h = session::local_time_of_day_h(e.mid_ns, m.utc_offset_h);
    out.push_back(e);
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t j = i + 1; j < out.size(); ++j)
      if (out[i].name == out[j].name)
        throw EpochInputError("two sessions are named " + out[i].name + " (" + out[i].session->dir.string() +
                              ", " + out[j].session->dir.string() +
                              "): --transform and --reference could not tell them apart");
  std::stable_sort(out.begin(), out.end(), [](const Epoch& a, const Epoch& b) {
    if (a.start_h != b.start_h) return a.start_h < b.start_h;
    return a.session->manifest.start_ns < b.session->manifest.start_ns;
  });
  return out;
}

std::string names_of(const std::vector<Epoch>& epoch_list) {
  std::string names;
  for (const Epoch& e : epoch_list) names += (names.empty() ? "" : ", ") + e.name;
  return names;
}

std::size_t find_epoch(const std::vector<Epoch>& epoch_list, const std::string& name,
                       const std::string& option) {
  for (std::size_t i = 0; i < epoch_list.size(); ++i)
    if (epoch_list[i].name == name) return i;
  throw EpochInputError(option + ": no session named '" + name + "' among the sessions given (" +
                        names_of(epoch_list) + ")");
}

// --transform NAME=FILE for each session not in the reference's frame.
void apply_transforms(std::vector<Epoch>& epoch_list, std::size_t reference,
                      const std::vector<std::string>& args) {
  for (Epoch& e : epoch_list) e.transform_source = "assumed";
  epoch_list[reference].transform_source = "reference";
  for (const std::string& arg : args) {
    const std::size_t eq = arg.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
      throw EpochInputError("--transform " + arg + ": want NAME=FILE.json (NAME a session's folder name)");
    const std::string name = arg.substr(0, eq), file = arg.substr(eq + 1);
    const std::size_t i = find_epoch(epoch_list, name, "--transform " + arg);
    if (i == reference)
      throw EpochInputError("--transform " + arg + ": " + name +
                            " is the reference: its frame is the one the others "
                            "are taken into");
    if (epoch_list[i].transform_source != "assumed")
      throw EpochInputError("--transform " + arg + ": a second transform for " + name);
    try {
      epoch_list[i].T_reference_epoch = epochs::read_transform_file(file);
    } catch (const epochs::TransformFileError& e) {
      throw EpochInputError("--transform " + name + ": " + e.what());
    }
    epoch_list[i].transform_source = file;
  }
}

nlohmann::json summary_json(const epochs::ValueSummary& v) {
  return {{"cells", v.count}, {"mean_c", v.mean},  {"median_c", v.median},
          {"rms_c", v.rms},   {"std_c", v.stddev}, {"min_c", v.min},
          {"max_c", v.max},   {"p5_c", v.p5},      {"p95_c", v.p95}};
}

nlohmann::json matrix_json(const Eigen::Isometry3d& T) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  return rows;
}

// A cell as a voxel record for the cloud writers and the renderer: its position, `value_c` as the
// temperature.
fusion::VoxelRecord cell_record(const epochs::EpochCells& cells, std::size_t cell, float value_c,
                                uint32_t observations) {
  fusion::VoxelRecord r;
  r.position_m = cells.position_m[cell];
  r.temperature_c = r.temperature_min_c = r.temperature_max_c = value_c;
  r.observations = observations;
  r.weight_sum = static_cast<float>(observations);
  r.voxel_size_m = static_cast<float>(cells.cell_size_m);
  return r;
}

std::string pair_stem(const std::vector<Epoch>& epoch_list, const epochs::PairComparison& p) {
  return "delta_" + epoch_list[p.earlier].name + "_" + epoch_list[p.later].name;
}

// The symmetric colour range of a dT map: the larger of |1st| and |99th percentile|, to 0.1 degC up, at least
// 0.5 degC, so that no change is white and the sign reads from the hue.
mapio::TemperatureRange symmetric_range(std::span<const fusion::VoxelRecord> records) {
  const mapio::TemperatureRange r = mapio::robust_range(records, 1, 99);
  const double half = std::max(0.5, std::ceil(10 * std::max(std::abs(r.min_c), std::abs(r.max_c))) / 10);
  return {-half, half};
}

void write_cells_csv(const std::string& path, const epochs::EpochCells& cells,
                     const std::vector<Epoch>& epoch_list) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << "x_m,y_m,z_m,class";
  for (const Epoch& e : epoch_list) out << "," << e.name << "_c";
  out << "\n";
  std::string line;
  char buf[64];
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const Eigen::Vector3f& p = cells.position_m[c];
    std::snprintf(buf, sizeof buf, "%.4f,%.4f,%.4f,", p.x(), p.y(), p.z());
    line = buf;
    line += cells.surface_class[c] ? std::string(segment::surface_class_name(*cells.surface_class[c])) : "-";
    for (std::size_t e = 0; e < cells.epochs; ++e) {
      if (cells.seen(c, e)) {
        std::snprintf(buf, sizeof buf, ",%.3f", cells.temperature(c, e));
        line += buf;
      } else {
        line += ",nan";
      }
    }
    line += '\n';
    out.write(line.data(), static_cast<std::streamsize>(line.size()));
  }
  out.flush();
  if (!out) throw std::runtime_error(path + ": write failed");
}

// What the command computed, for its outputs.
struct EpochsResult {
  std::vector<Epoch> epoch_list;  // by time of day
  std::size_t reference = 0, segmented_epoch = 0;
  bool segmented = false;
  std::vector<std::string> segmentation_notes, warnings;
  epochs::EpochCells cells;
  std::vector<epochs::PairComparison> pairs;  // every pair, earlier first
  epochs::EpochCurves curves;
  double load_s = 0, segment_s = 0, compare_s = 0, write_s = 0;
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

bool is_consecutive(const epochs::PairComparison& p) { return p.later == p.earlier + 1; }

// The grid: the reference's map first, then the others', one map in memory at a time; the segmented session's
// voxels carry their classes into the cells. Throws session::SessionError (a map that cannot be read) and
// EpochInputError (an empty map, segment.* keys that contradict each other).
void fill_cells(const EpochsOptions& o, EpochsResult& r) {
  epochs::EpochGrid grid(r.epoch_list.size(), o.config.cell_size_m);
  std::vector<std::size_t> load_order{r.reference};
  for (std::size_t i = 0; i < r.epoch_list.size(); ++i)
    if (i != r.reference) load_order.push_back(i);
  for (const std::size_t i : load_order) {
    Epoch& e = r.epoch_list[i];
    const auto t_load = std::chrono::steady_clock::now();
    const std::vector<fusion::VoxelRecord> voxels = load_session_voxels(*e.session);
    r.load_s += seconds_since(t_load);
    if (voxels.empty()) throw EpochInputError(e.session->dir.string() + ": the map holds no voxels");
    e.voxels = voxels.size();
    const bool segment_this = i == r.segmented_epoch && !o.no_segment;
    std::fprintf(stderr, "%s: %s (%s): %zu voxels%s\n", kProgram, e.name.c_str(), clock_of(e.start_h).c_str(),
                 voxels.size(), segment_this ? "; segmenting" : "");
    std::vector<segment::SurfaceClass> classes;
    if (segment_this) {
      const auto t_segment = std::chrono::steady_clock::now();
      try {
        const segment::Segmentation s = segment::SurfaceSegmenter(o.segment).segment(voxels);
        classes.resize(voxels.size());
        for (std::size_t v = 0; v < voxels.size(); ++v) classes[v] = s.class_of_voxel(v);
        r.segmentation_notes = s.notes;
        r.segmented = true;
      } catch (const std::invalid_argument& err) {
        throw EpochInputError(std::string("--set segment.*: ") + err.what());
      }
      r.segment_s = seconds_since(t_segment);
    }
    grid.add(i, voxels, e.T_reference_epoch, classes);
  }
  r.cells = grid.cells(o.config.min_cell_fill);
  for (std::size_t c = 0; c < r.cells.size(); ++c)
    for (std::size_t e = 0; e < r.cells.epochs; ++e) r.epoch_list[e].cells += r.cells.seen(c, e) ? 1 : 0;
}

// Every pair and the curves. Throws EpochInputError when consecutive epochs share no cell.
void compare_epochs(const EpochsOptions& o, EpochsResult& r) {
  const auto min_class_cells = static_cast<std::size_t>(o.config.min_class_cells);
  const std::vector<Epoch>& list = r.epoch_list;
  for (std::size_t a = 0; a < list.size(); ++a)
    for (std::size_t b = a + 1; b < list.size(); ++b) {
      r.pairs.push_back(epochs::compare_pair(r.cells, a, b, min_class_cells));
      if (!is_consecutive(r.pairs.back()) || !r.pairs.back().cells.empty()) continue;
      std::string hint =
          "a session in another frame needs --transform NAME=FILE (thermolio-analyze align --json)";
      for (const std::size_t i : {a, b})
        if (i != r.reference && list[i].transform_source != "assumed")
          hint = "check " + list[i].name + "'s --transform " + list[i].transform_source;
      char cell[32];
      std::snprintf(cell, sizeof cell, "%.3f m", r.cells.cell_size_m);
      throw EpochInputError("sessions " + list[a].session->dir.string() + " (" + clock_of(list[a].start_h) +
                            ") and " + list[b].session->dir.string() + " (" + clock_of(list[b].start_h) +
                            ") share no cell of " + cell + ": they do not overlap in the reference frame (" +
                            list[r.reference].name + "'s); " + hint);
    }
  r.curves = epochs::class_curves(r.cells, min_class_cells);
  if (!r.curves.common_to_all)
    r.warnings.push_back("no cell is seen in every epoch: the curves are over each epoch's own cells");
}

nlohmann::json pair_json(const EpochsResult& r, const epochs::PairComparison& p) {
  const Epoch &a = r.epoch_list[p.earlier], &b = r.epoch_list[p.later];
  nlohmann::json j{{"earlier", a.name},
                   {"later", b.name},
                   {"consecutive", is_consecutive(p)},
                   {"hours_apart", b.mid_h - a.mid_h},
                   {"cells", p.cells.size()},
                   {"delta_c", summary_json(p.all.delta_c)},
                   {"earlier_mean_c", p.all.earlier_mean_c},
                   {"later_mean_c", p.all.later_mean_c},
                   {"classes", nlohmann::json::object()}};
  for (const epochs::ClassDelta& c : p.classes)
    j["classes"][std::string(epochs::class_label(c.surface_class))] = {{"delta_c", summary_json(c.delta_c)},
                                                                       {"earlier_mean_c", c.earlier_mean_c},
                                                                       {"later_mean_c", c.later_mean_c}};
  return j;
}

// The files of --out; what was written goes into `report` ("outputs", and per pair its cloud and PNG). An
// output that cannot be written is reported and the others still are: kExitOutputError, else kExitOk.
int write_outputs(const EpochsOptions& o, const EpochsResult& r, nlohmann::json& report) {
  const std::filesystem::path out_dir(o.out_dir);
  const epochs::EpochCells& cells = r.cells;
  int rc = kExitOk;
  const auto attempt = [&rc](const auto& write) {
    try {
      write();
    } catch (const std::exception& err) {
      std::fprintf(stderr, "%s: %s\n", kProgram, err.what());
      rc = kExitOutputError;
    }
  };
  nlohmann::json& outputs = report["outputs"];
  for (std::size_t e = 0; e < r.epoch_list.size(); ++e) {
    std::vector<fusion::VoxelRecord> records;
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (cells.seen(c, e))
        records.push_back(cell_record(cells, c, cells.temperature(c, e), cells.voxels[c * cells.epochs + e]));
    const std::string file = "epoch_" + r.epoch_list[e].name + ".ply";
    attempt([&] {
      mapio::write_cloud((out_dir / file).string(), records);
      outputs["epoch_clouds"][r.epoch_list[e].name] = file;
    });
  }
  for (std::size_t k = 0; k < r.pairs.size(); ++k) {
    const epochs::PairComparison& p = r.pairs[k];
    if (!is_consecutive(p)) continue;
    nlohmann::json& j = report["pairs"][k];
    std::vector<fusion::VoxelRecord> records;
    records.reserve(p.cells.size());
    for (std::size_t i = 0; i < p.cells.size(); ++i)
      records.push_back(cell_record(cells, p.cells[i], p.delta_c[i], 1));
    const std::string stem = pair_stem(r.epoch_list, p);
    attempt([&] {
      mapio::write_cloud((out_dir / (stem + ".ply")).string(), records);
      j["delta_cloud"] = stem + ".ply";
    });
    const Epoch &a = r.epoch_list[p.earlier], &b = r.epoch_list[p.later];
    render::RenderConfig view = o.render;
    view.range = symmetric_range(records);
    view.title = (o.render.title.empty() ? "" : o.render.title + " \u2013 ") + "\u0394T " + b.name +
                 " \u2212 " + a.name + " (" + clock_of(b.start_h) + " \u2212 " + clock_of(a.start_h) + ")";
    attempt([&] {
      render::render_png(records, view, (out_dir / (stem + ".png")).string());
      j["delta_png"] = stem + ".png";
      j["delta_png_range_c"] = {view.range->min_c, view.range->max_c};
    });
  }
  attempt([&] {
    write_cells_csv((out_dir / "cells.csv").string(), cells, r.epoch_list);
    outputs["cells"] = "cells.csv";
  });
  std::vector<std::string> names;
  std::vector<double> times;
  for (const Epoch& e : r.epoch_list) {
    names.push_back(e.name);
    times.push_back(e.mid_h);
  }
  attempt([&] {
    epochs::write_curves_plot((out_dir / "curves.png").string(), {&r.curves, names, times, cells.cell_size_m},
                              o.curves);
    outputs["curves_png"] = "curves.png";
  });
  return rc;
}

nlohmann::json report_json(const EpochsOptions& o, const EpochsResult& r) {
  nlohmann::json sessions = nlohmann::json::array();
  for (const Epoch& e : r.epoch_list) {
    const session::SessionManifest& m = e.session->manifest;
    sessions.push_back({{"name", e.name},
                        {"folder", e.session->dir.string()},
                        {"session_id", m.session_id},
                        {"device_id", m.device_id},
                        {"start_ns", m.start_ns},
                        {"end_ns", m.end_ns},
                        {"mid_ns", e.mid_ns},
                        {"time_of_day_start_h", e.start_h},
                        {"time_of_day_mid_h", e.mid_h},
                        {"time_of_day_end_h", e.end_h},
                        {"voxels", e.voxels},
                        {"cells", e.cells},
                        {"transform", matrix_json(e.T_reference_epoch)},
                        {"transform_source", e.transform_source}});
  }
  nlohmann::json pairs = nlohmann::json::array();
  for (const epochs::PairComparison& p : r.pairs) pairs.push_back(pair_json(r, p));
  nlohmann::json curves = nlohmann::json::object();
  for (const epochs::ClassCurve& c : r.curves.curves) {
    nlohmann::json per_epoch = nlohmann::json::array();
    for (std::size_t e = 0; e < r.epoch_list.size(); ++e) {
      const epochs::ValueSummary& v = c.temperature_c[e];
      per_epoch.push_back({{"session", r.epoch_list[e].name},
                           {"time_of_day_h", r.epoch_list[e].mid_h},
                           {"cells", v.count},
                           {"mean_c", v.mean},
                           {"min_c", v.min},
                           {"max_c", v.max},
                           {"p5_c", v.p5},
                           {"p95_c", v.p95},
                           {"std_c", v.stddev}});
    }
    curves[std::string(epochs::class_label(c.surface_class))] = per_epoch;
  }
  return {{"reference", r.epoch_list[r.reference].name},
          {"cell_size_m", r.cells.cell_size_m},
          {"min_cell_fill", o.config.min_cell_fill},
          {"min_class_cells", o.config.min_class_cells},
          {"segmented", r.segmented},
          {"segmented_session",
           r.segmented ? nlohmann::json(r.epoch_list[r.segmented_epoch].name) : nlohmann::json()},
          {"segmentation_notes", r.segmentation_notes},
          {"sessions", sessions},
          {"cells", r.cells.size()},
          {"cells_in_every_epoch", r.curves.cells},
          {"pairs", pairs},
          {"curves", {{"common_to_all", r.curves.common_to_all}, {"classes", curves}}},
          {"outputs", nlohmann::json::object()},
          {"warnings", r.warnings}};
}

void print_summary(const EpochsOptions& o, const EpochsResult& r, double seconds) {
  const std::vector<Epoch>& list = r.epoch_list;
  const std::string classes =
      r.segmented ? "classes from " + list[r.segmented_epoch].name + "'s map" : std::string("not segmented");
  std::printf("%zu epochs, reference frame %s; %zu cells of %.3f m, %zu seen in every epoch; %s\n",
              list.size(), list[r.reference].name.c_str(), r.cells.size(), r.cells.cell_size_m,
              r.curves.cells, classes.c_str());
  std::printf("%-20s %6s %10s %9s  %s\n", "session", "time", "voxels", "cells", "transform");
  for (const Epoch& e : list)
    std::printf("%-20s %6s %10zu %9zu  %s\n", e.name.c_str(), clock_of(e.start_h).c_str(), e.voxels, e.cells,
                e.transform_source.c_str());
  std::printf("\n%-34s %9s %8s %8s %7s %7s %7s\n", "dT (later - earlier)", "cells", "mean_c", "median_c",
              "rms_c", "p5_c", "p95_c");
  for (const epochs::PairComparison& p : r.pairs) {
    const epochs::ValueSummary& d = p.all.delta_c;
    const std::string label = list[p.later].name + " - " + list[p.earlier].name;
    std::printf("%-34s %9zu %8.2f %8.2f %7.2f %7.2f %7.2f\n", label.c_str(), d.count, d.mean, d.median, d.rms,
                d.p5, d.p95);
  }
  std::printf("\nmean temperature per class (degC) over the cells %s\n%-8s %9s",
              r.curves.common_to_all ? "seen in every epoch" : "of each epoch", "class", "cells");
  for (const Epoch& e : list) std::printf(" %7s", clock_of(e.start_h).c_str());
  std::printf("\n");
  for (const epochs::ClassCurve& c : r.curves.curves) {
    std::printf("%-8s %9zu", std::string(epochs::class_label(c.surface_class)).c_str(),
                c.temperature_c[0].count);
    for (const epochs::ValueSummary& v : c.temperature_c) std::printf(" %7.2f", v.mean);
    std::printf("\n");
  }
  for (const std::string& n : r.segmentation_notes) std::printf("segmentation note: %s\n", n.c_str());
  std::printf("wrote %s (epochs.json, cells.csv, epoch_*.ply, delta_*.ply/png, curves.png) in %.1f s\n",
              o.out_dir.c_str(), seconds);
}

int run_epochs(EpochsOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    config::ConfigSchema schema;
    schema.add_group("", &o.config).add_group("segment", &o.segment).add_group("render", &o.render);
    schema.add_group("curves", &o.curves);
    for (const std::string& assignment : o.sets) schema.set_assignment(assignment);
    config::validate_keys(o.config, "");
    o.render.validate("render");
  } catch (const std::exception& e) {  // ConfigError, KeyRefused, invalid_argument: all the user's input
    std::fprintf(stderr, "%s: %s\n", kProgram, e.what());
    return kExitBadInput;
  }

  SessionInputs inputs;  // the sessions' folders: the epochs point into it
  EpochsResult r;
  try {
    inputs = load_session_inputs(o.inputs, 2, 0, {"map"});
    r.warnings = inputs.warnings;
    for (const std::string& w : r.warnings) std::fprintf(stderr, "%s: warning: %s\n", kProgram, w.c_str());
    r.epoch_list = order_epochs(inputs.sessions);
    if (!o.reference.empty())
      r.reference = find_epoch(r.epoch_list, o.reference, "--reference " + o.reference);
    r.segmented_epoch = o.segment_from.empty()
                            ? r.reference
                            : find_epoch(r.epoch_list, o.segment_from, "--segment-from " + o.segment_from);
    apply_transforms(r.epoch_list, r.reference, o.transforms);
    fill_cells(o, r);
    const auto t_compare = std::chrono::steady_clock::now();
    compare_epochs(o, r);
    r.compare_s = seconds_since(t_compare);
  } catch (const session::SessionError& e) {
    std::fprintf(stderr, "%s: %s\n", kProgram, e.what());
    return kExitBadInput;
  } catch (const EpochInputError& e) {
    std::fprintf(stderr, "%s: %s\n", kProgram, e.what());
    return kExitBadInput;
  }

  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "%s: %s: cannot create the output folder: %s\n", kProgram, o.out_dir.c_str(),
                 ec.message().c_str());
    return kExitOutputError;
  }
  nlohmann::json report = report_json(o, r);
  const auto t_write = std::chrono::steady_clock::now();
  int rc = write_outputs(o, r, report);
  r.write_s = seconds_since(t_write);
  report["timings_s"] = {{"load", r.load_s},
                         {"segment", r.segment_s},
                         {"compare", r.compare_s},
                         {"write", r.write_s},
                         {"total", seconds_since(t0)}};
  const std::string path = (std::filesystem::path(o.out_dir) / "epochs.json").string();
  std::ofstream out(path);
  out << report.dump(2) << '\n';
  if (!out) {
    std::fprintf(stderr, "%s: cannot write %s\n", kProgram, path.c_str());
    rc = kExitOutputError;
  }
  if (o.json)
    std::printf("%s\n", report.dump(2).c_str());
  else
    print_summary(o, r, seconds_since(t0));
  return rc;
}

}  // namespace

}  // namespace epochs_cli

Subcommand add_epochs_command(CLI::App& parent) {
  auto o = std::make_shared<epochs_cli::EpochsOptions>();
  o->render.colormap = mapio::Colormap::kRainbow;  // dT maps: a hue per sign (render.colormap overrides)
  CLI::App* app = parent.add_subcommand(
      "epochs",
      "Sessions of one structure at different times of day compared cell by cell: each epoch's temperature\n"
      "per cell of a common grid in the reference session's frame, the change between epochs (dT = later -\n"
      "earlier; statistics overall and per structural class, a cloud and a rendering per consecutive pair) "
      "and\n"
      "per class the curves of mean, 5-95 % and min-max over the day.\n"
      "Sessions are ordered by local time of day (session.json). The first, or --reference, defines the "
      "frame;\n"
      "the others are ASSUMED TO SHARE IT unless --transform NAME=FILE gives the 4x4 rigid `transform` that\n"
      "maps session NAME's frame into the reference's: the JSON `thermolio-analyze align --json` prints\n"
      "({\"transform\": [[...], [...], [...], [0, 0, 0, 1]], \"fitness\": ...}).\n"
      "Writes into --out: epochs.json, cells.csv (per cell x, y, z, class and each epoch's temperature),\n"
      "epoch_NAME.ply per session, delta_A_B.ply and .png per consecutive pair, curves.png.\n"
      "Example: thermolio-analyze epochs --site site/ --out out/epochs");
  add_session_input_options(app, o->inputs);
  app->add_option("--out", o->out_dir, "Folder to write the outputs into (created if missing)")->required();
  app->add_flag("--json", o->json, "Print epochs.json to stdout instead of the table");
  app->add_option(
      "--transform", o->transforms,
      "NAME=FILE.json, repeatable: session NAME (its folder's name) is mapped into the reference frame "
      "by FILE's 4x4 `transform` (align --json); sessions without one are assumed in that frame");
  app->add_option("--reference", o->reference,
                  "The session (folder name) whose frame the others are compared in; default: the earliest");
  app->add_option("--cell-m", o->config.cell_size_m, "Edge of the common cells (key cell_size_m), m")
      ->check(CLI::Range(0.005, 1.0))
      ->capture_default_str();
  app->add_option(
      "--segment-from", o->segment_from,
      "The session (folder name) whose map is segmented into components; default: the reference. A "
      "night-time session shows the windows (glass mirrors the cold sky), a sunny one may not");
  app->add_flag("--no-segment", o->no_segment, "Skip the segmentation: no per-class figures");
  std::string keys;
  const auto list_keys = [&keys](const std::string& prefix, const std::vector<config::KeyDecl>& decls) {
    for (const config::KeyDecl& k : decls) {
      const std::string allowed = k.kind->allowed();
      keys += "\n  " + prefix + k.name + (allowed.empty() ? "" : " (" + allowed + ")") + ": " + k.help;
    }
  };
  list_keys("", config::keys_of<epochs::EpochsConfig>());
  list_keys("curves.", config::keys_of<epochs::CurvesPlotConfig>());
  keys +=
      "\n  segment.KEY: a key of `segment` (segment --help); render.KEY: a key of `render` (render --help)";
  app->add_option("--set", o->sets,
                  "KEY=VALUE, repeatable: a key of the comparison or its outputs. Keys:" + keys);
  return {app, [o] { return epochs_cli::run_epochs(*o); }};
}

}  // namespace thermolio::analyze
