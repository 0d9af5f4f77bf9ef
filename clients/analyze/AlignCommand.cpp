#include "clients/analyze/AlignCommand.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "clients/analyze/JsonFile.hpp"
#include "clients/analyze/align/SessionAligner.hpp"
#include "clients/analyze/session/SessionInputs.hpp"
#include "common/config/ConfigSchema.hpp"
#include "common/config/KeyHelp.hpp"

namespace thermolio::analyze {

namespace {

struct AlignOptions {
  SessionInputOptions sessions;
  bool json = false;
  std::string out_path;
  bool quiet = false;
  std::vector<std::string> sets;  // --set KEY=VALUE over the aligner's config
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double cpu_seconds_since(std::clock_t t0) { return static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC; }

// Wall clock and CPU time of the command's own parts (the aligner times its stages itself).
struct CommandTimes {
  double load_s = 0, load_cpu_s = 0, total_s = 0, total_cpu_s = 0;
};

// A finite number, or null (JSON has no infinity).
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json matrix_json(const Eigen::Isometry3d& T) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < 4; ++c) row.push_back(T.matrix()(r, c));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json free_space_json(const std::optional<align::FreeSpaceConflicts>& x) {
  if (!x) return nullptr;
  return {{"conflict_fraction", x->conflict_fraction},
          {"cells_seen_through", x->cells_seen_through},
          {"cells_observed", x->cells_observed},
          {"cells", x->cells},
          {"rays", x->rays}};
}

struct LoadedSession {
  const session::SessionFolder* folder = nullptr;
  std::vector<fusion::VoxelRecord> voxels;
  std::optional<Trajectory> trajectory;
};

nlohmann::json result_json(const align::AlignResult& r, const align::AlignConfig& c, const LoadedSession& a,
                           const LoadedSession& b, const CommandTimes& times,
                           const std::vector<std::string>& input_warnings) {
  const align::AlignmentFigures& f = r.figures;
  const align::SurfaceAgreement& s = f.agreement;
  const bool ok = r.trustworthy;
  nlohmann::json j;
  j["status"] = ok ? "ok" : "refused";
  j["session_a"] = a.folder->dir.string();
  j["session_b"] = b.folder->dir.string();
  // The pose and its fitness only when trustworthy: a refused pose is never reported as a registration.
  j["transform"] = ok ? matrix_json(r.a_from_b) : nlohmann::json(nullptr);
  j["fitness"] = ok ? nlohmann::json(s.fitness_m2) : nlohmann::json(nullptr);
  j["refusals"] = r.refusals;
  std::vector<std::string> warnings = input_warnings;
  warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
  j["warnings"] = warnings;
  // What was measured at the best pose found, trustworthy or not.
  const Eigen::Vector3d t = r.a_from_b.translation();
  j["figures"] = {
      {"overlap", s.overlap_fraction},
      {"rmse_m", s.rmse_m},
      {"fitness_m2", s.fitness_m2},
      {"inliers", s.inliers},
      {"points_b", s.points},
      {"constraint", s.weakest_constraint},
      {"constraint_weakest_direction", s.weakest_direction},
      {"structure_points", f.structure.points},
      {"structure_overlap", f.structure.overlap_fraction},
      {"structure_ratio", f.structure_ratio},
      {"yaw_deg", f.yaw_deg},
      {"tilt_deg", f.tilt_deg},
      {"translation_m", ok ? nlohmann::json{t.x(), t.y(), t.z()} : nlohmann::json(nullptr)},
      {"refinement_turn_deg", f.refinement_turn_deg},
      {"refinement_shift_m", f.refinement_shift_m},
      {"global_support", f.global_support},
      {"runner_up_support", f.runner_up_support},
      {"peak_ratio", number(f.peak_ratio)},
      {"free_space_a_sees_through_b", free_space_json(f.a_sees_through_b)},
      {"free_space_b_sees_through_a", free_space_json(f.b_sees_through_a)},
  };
  const align::AcceptanceConfig& acc = c.accept;
  j["limits"] = {{"min_overlap", acc.min_overlap_fraction},
                 {"max_rmse_m", acc.max_rmse_m},
                 {"min_constraint", acc.min_constraint},
                 {"min_structure_ratio", acc.min_structure_ratio},
                 {"max_tilt_deg", acc.max_tilt_deg},
                 {"max_refinement_turn_deg", acc.max_refinement_turn_deg},
                 {"max_refinement_shift_m", acc.max_refinement_shift_m},
                 {"min_peak_ratio", acc.min_peak_ratio},
                 {"max_free_space_conflict", acc.max_free_space_conflict},
                 {"surface_distance_m", c.surface_distance_m}};
  nlohmann::json hypotheses = nlohmann::json::array();
  for (const align::HypothesisOutcome& h : r.hypotheses) {
    hypotheses.push_back({{"yaw_deg", h.global.yaw_deg},
                          {"support", h.global.inlier_keypoints},
                          {"refined", h.refined},
                          {"joins", h.joins},
                          {"coarse_overlap", h.coarse_overlap_fraction}});
  }
  j["global"] = {{"keypoints_a", r.keypoints_a},
                 {"keypoints_b", r.keypoints_b},
                 {"pairs", r.pairs},
                 {"hypotheses", hypotheses},
                 {"chosen", r.chosen_hypothesis}};
  j["gicp"] = {{"coarse_iterations", r.coarse_iterations}, {"fine_iterations", r.fine_iterations}};
  j["points"] = {{"voxels_a", a.voxels.size()},   {"voxels_b", b.voxels.size()},
                 {"fine_a", r.fine_points_a},     {"fine_b", r.fine_points_b},
                 {"coarse_a", r.coarse_points_a}, {"coarse_b", r.coarse_points_b},
                 {"fine_leaf_m", c.fine_leaf_m},  {"coarse_leaf_m", c.coarse_leaf_m}};
  nlohmann::json timings{{"load", times.load_s}}, cpu{{"load", times.load_cpu_s}};
  for (const align::StageTime& st : r.stages) {
    timings[st.stage] = st.seconds;
    cpu[st.stage] = st.cpu_seconds;
  }
  timings["total"] = times.total_s;
  cpu["total"] = times.total_cpu_s;
  j["timings_s"] = timings;
  j["cpu_s"] = cpu;
  return j;
}

// The figures in one line, for the summary and the refusal message.
std::string figures_line(const align::AlignResult& r) {
  const align::AlignmentFigures& f = r.figures;
  const align::SurfaceAgreement& s = f.agreement;
  const auto fs = [](const std::optional<align::FreeSpaceConflicts>& x) {
    char t[32];
    if (!x) return std::string("-");
    std::snprintf(t, sizeof t, "%.3f", x->conflict_fraction);
    return std::string(t);
  };
  char line[512];
  std::snprintf(
      line, sizeof line,
      "overlap %.3f, RMSE %.4f m, constraint %.4f (weakest %s), structure %.3f (ratio %.2f), tilt %.2f deg, "
      "GICP from the global pose %.2f deg / %.2f m, peak ratio %.2f (%zu vs %zu), free space A through B %s, "
      "B through A %s",
      s.overlap_fraction, s.rmse_m, s.weakest_constraint,
      s.weakest_direction.empty() ? "-" : s.weakest_direction.c_str(), f.structure.overlap_fraction,
      f.structure_ratio, f.tilt_deg, f.refinement_turn_deg, f.refinement_shift_m, f.peak_ratio,
      f.global_support, f.runner_up_support, fs(f.a_sees_through_b).c_str(), fs(f.b_sees_through_a).c_str());
  return line;
}

void print_summary(const align::AlignResult& r, const LoadedSession& a, const LoadedSession& b,
                   const CommandTimes& times) {
  std::printf("align: B %s onto A %s\n", b.folder->dir.string().c_str(), a.folder->dir.string().c_str());
  for (const auto& [label, s, fine, coarse] : {std::tuple{"A", &a, r.fine_points_a, r.coarse_points_a},
                                               std::tuple{"B", &b, r.fine_points_b, r.coarse_points_b}}) {
    std::printf("  %s: %zu voxels, %zu fine / %zu coarse points%s\n", label, s->voxels.size(), fine, coarse,
                s->trajectory ? "" : " (no trajectory)");
  }
  if (r.trustworthy) {
    const Eigen::Matrix4d& M = r.a_from_b.matrix();
    std::printf("  T_A_B (maps B's points into A's frame):\n");
    for (int i = 0; i < 4; ++i)
      std::printf("    [%10.6f %10.6f %10.6f %10.4f]\n", M(i, 0), M(i, 1), M(i, 2), M(i, 3));
    const Eigen::Vector3d t = r.a_from_b.translation();
    std::printf("  yaw %.3f deg, tilt %.3f deg, translation (%.4f, %.4f, %.4f) m\n", r.figures.yaw_deg,
                r.figures.tilt_deg, t.x(), t.y(), t.z());
    std::printf("  fitness %.6f m^2 (%zu of %zu fine points of B on A's surface)\n",
                r.figures.agreement.fitness_m2, r.figures.agreement.inliers, r.figures.agreement.points);
  } else {
    std::printf("  REFUSED: no trustworthy registration\n");
    for (const std::string& why : r.refusals) std::printf("    - %s\n", why.c_str());
  }
  std::printf("  figures: %s\n", figures_line(r).c_str());
  for (const std::string& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
  std::string timings;
  for (const align::StageTime& st : r.stages) {
    char t[64];
    std::snprintf(t, sizeof t, "%s%s %.1f", timings.empty() ? "" : ", ", st.stage.c_str(), st.seconds);
    timings += t;
  }
  std::printf("  timings (s, wall): load %.1f, %s; total %.1f (CPU %.1f)\n", times.load_s, timings.c_str(),
              times.total_s, times.total_cpu_s);
}

int run_align(const AlignOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  CommandTimes times;
  const auto progress = [&o, t0](std::string_view line) {
    if (!o.quiet)
      std::fprintf(stderr, "[align %6.1f s] %.*s\n", seconds_since(t0), static_cast<int>(line.size()),
                   line.data());
  };
  align::AlignConfig config;
  try {
    config::ConfigSchema schema;
    schema.add_group("", &config);
    for (const std::string& assignment : o.sets) schema.set_assignment(assignment);
    config.validate();
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "thermolio-analyze align: %s\n", e.what());
    return kExitBadInput;
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "thermolio-analyze align: %s\n", e.what());
    return kExitBadInput;
  }

  SessionInputs inputs;
  LoadedSession loaded[2];
  try {
    inputs = load_session_inputs(o.sessions, 2, 2, {"map"});
    for (int i = 0; i < 2; ++i) {
      const session::SessionFolder& s = inputs.sessions[static_cast<std::size_t>(i)];
      loaded[i].folder = &s;
      progress("loading " + std::string(i == 0 ? "A " : "B ") + s.dir.string());
      loaded[i].voxels = load_session_voxels(s);
      if (s.manifest.files.count("trajectory"))
        loaded[i].trajectory = read_tum_trajectory(s.file("trajectory").string());
    }
  } catch (const session::SessionError& e) {
    std::fprintf(stderr, "thermolio-analyze align: %s\n", e.what());
    return kExitBadInput;
  } catch (const InputError& e) {
    std::fprintf(stderr, "thermolio-analyze align: %s\n", e.what());
    return kExitBadInput;
  }
  times.load_s = seconds_since(t0);
  times.load_cpu_s = cpu_seconds_since(cpu0);
  for (const std::string& w : inputs.warnings) progress("warning: " + w);

  align::SessionAligner aligner(config);
  aligner.set_progress(progress);
  const LoadedSession& a = loaded[0];
  const LoadedSession& b = loaded[1];
  const align::AlignResult r =
      aligner.align({a.folder->dir.string(), a.voxels, a.trajectory ? &*a.trajectory : nullptr},
                    {b.folder->dir.string(), b.voxels, b.trajectory ? &*b.trajectory : nullptr});
  times.total_s = seconds_since(t0);
  times.total_cpu_s = cpu_seconds_since(cpu0);
  const nlohmann::json j = result_json(r, config, a, b, times, inputs.warnings);
  if (o.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    print_summary(r, a, b, times);
  }
  std::fflush(stdout);
  int rc = kExitOk;
  if (!o.out_path.empty()) {
    try {
      write_json_file(o.out_path, j);
      if (!o.json) std::printf("  result: %s\n", o.out_path.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "thermolio-analyze align: %s\n", e.what());
      rc = kExitOutputError;
    }
  }
  if (!r.trustworthy) {
    std::string why;
    for (const std::string& s : r.refusals) why += (why.empty() ? "" : "; ") + s;
    std::fprintf(stderr, "thermolio-analyze align: refused to register B %s onto A %s: %s (figures: %s)\n",
                 b.folder->dir.string().c_str(), a.folder->dir.string().c_str(), why.c_str(),
                 figures_line(r).c_str());
    return kExitBadInput;
  }
  return rc;
}

}  // namespace

Subcommand add_align_command(CLI::App& parent) {
  auto o = std::make_shared<AlignOptions>();
  CLI::App* app = parent.add_subcommand("align",
                                        "Register session B onto session A on their maps' geometry: prints "
                                        "T_A_B (maps points of B's LIO world\n"
                                        "into A's) with its fitness and overlap, or refuses with exit 2 when "
                                        "the sessions do not overlap or the\n"
                                        "registration is not trustworthy (every check in "
                                        "clients/analyze/README.md). The first --session is A.\n"
                                        "Example:\n"
                                        "  thermolio-analyze align --session site/monday --session "
                                        "site/tuesday --json --out tuesday-on-monday.json");
  add_session_input_options(app, o->sessions);
  app->add_flag("--json", o->json, "Print the result as JSON (transform, fitness, figures, timings)");
  app->add_option("--out", o->out_path, "Also write the result JSON to this file");
  app->add_flag("-q,--quiet", o->quiet, "No progress on stderr");
  // The keys from their declarations (clients/analyze/align/*.hpp).
  app->add_option("--set", o->sets,
                  "KEY=VALUE, repeatable: a key of the alignment. Keys:" +
                      config::key_help_lines(config::keys_of<align::AlignConfig>()));
  return {app, [o] { return run_align(*o); }};
}

}  // namespace thermolio::analyze
