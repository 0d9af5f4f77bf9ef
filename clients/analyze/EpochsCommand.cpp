#include "clients/analyze/EpochsCommand.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "clients/analyze/epochs/EpochsAnalysis.hpp"
#include "clients/analyze/epochs/EpochsOutputs.hpp"
#include "clients/analyze/session/SessionInputs.hpp"
#include "common/config/ConfigSchema.hpp"

namespace thermolio::analyze {

// A namespace of its own: the subcommands are one unity build, and their helpers' names must not meet.
namespace epochs_cli {

namespace {

constexpr const char* kProgram = "thermolio-analyze epochs";

struct EpochsOptions {
  SessionInputOptions inputs;
  std::string out_dir;
  bool json = false;
  std::vector<std::string> sets;  // --set KEY=VALUE over the configs below
  epochs::EpochsRequest request;   // --transform, --reference, --segment-from, --no-segment, --cell-m
  epochs::EpochsOutputConfig output;
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void print_summary(const EpochsOptions& o, const epochs::EpochsResult& r, double seconds) {
  using epochs::clock_of;
  const std::vector<epochs::Epoch>& list = r.epoch_list;
  const std::string classes =
      r.segmented ? "classes from " + list[r.segmented_epoch].name + "'s map" : std::string("not segmented");
  std::printf("%zu epochs, reference frame %s; %zu cells of %.3f m, %zu seen in every epoch; %s\n",
              list.size(), list[r.reference].name.c_str(), r.cells.size(), r.cells.cell_size_m,
              r.curves.cells, classes.c_str());
  std::printf("%-20s %6s %10s %9s  %s\n", "session", "time", "voxels", "cells", "transform");
  for (const epochs::Epoch& e : list)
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
  for (const epochs::Epoch& e : list) std::printf(" %7s", clock_of(e.start_h).c_str());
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
    schema.add_group("", &o.request.config).add_group("segment", &o.request.segment);
    schema.add_group("render", &o.output.render).add_group("curves", &o.output.curves);
    for (const std::string& assignment : o.sets) schema.set_assignment(assignment);
    config::validate_keys(o.request.config, "");
    o.output.render.validate("render");
  } catch (const std::exception& e) {  // ConfigError, KeyRefused, invalid_argument: all the user's input
    std::fprintf(stderr, "%s: %s\n", kProgram, e.what());
    return kExitBadInput;
  }

  SessionInputs inputs;  // the sessions' folders: the epochs point into it
  epochs::EpochsResult r;
  try {
    inputs = load_session_inputs(o.inputs, 2, 0, {"map"});
    for (const std::string& w : inputs.warnings) std::fprintf(stderr, "%s: warning: %s\n", kProgram, w.c_str());
    r = epochs::analyse_epochs(inputs.sessions, o.request,
                               [](const std::string& line) { std::fprintf(stderr, "%s: %s\n", kProgram, line.c_str()); });
    r.warnings.insert(r.warnings.begin(), inputs.warnings.begin(), inputs.warnings.end());
  } catch (const session::SessionError& e) {
    std::fprintf(stderr, "%s: %s\n", kProgram, e.what());
    return kExitBadInput;
  } catch (const epochs::EpochInputError& e) {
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
  nlohmann::json report = epochs::epochs_json(o.request, r);
  const auto t_write = std::chrono::steady_clock::now();
  const epochs::EpochsOutputs written = epochs::write_epochs_outputs(r, o.output, o.out_dir, report);
  int rc = kExitOk;
  for (const std::string& e : written.errors) {
    std::fprintf(stderr, "%s: %s\n", kProgram, e.c_str());
    rc = kExitOutputError;
  }
  report["timings_s"] = {{"load", r.load_s},
                         {"segment", r.segment_s},
                         {"compare", r.compare_s},
                         {"write", seconds_since(t_write)},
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
      "--transform", o->request.transforms,
      "NAME=FILE.json, repeatable: session NAME (its folder's name) is mapped into the reference frame "
      "by FILE's 4x4 `transform` (align --json); sessions without one are assumed in that frame");
  app->add_option("--reference", o->request.reference,
                  "The session (folder name) whose frame the others are compared in; default: the earliest");
  app->add_option("--cell-m", o->request.config.cell_size_m, "Edge of the common cells (key cell_size_m), m")
      ->check(CLI::Range(0.005, 1.0))
      ->capture_default_str();
  app->add_option(
      "--segment-from", o->request.segment_from,
      "The session (folder name) whose map is segmented into components; default: the reference. A "
      "night-time session shows the windows (glass mirrors the cold sky), a sunny one may not");
  app->add_flag("--no-segment", o->request.no_segment, "Skip the segmentation: no per-class figures");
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
