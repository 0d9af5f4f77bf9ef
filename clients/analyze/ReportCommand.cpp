#include "clients/analyze/ReportCommand.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "clients/analyze/epochs/EpochsAnalysis.hpp"
#include "clients/analyze/epochs/EpochsOutputs.hpp"
#include "clients/analyze/report/AnomalyFrames.hpp"
#include "clients/analyze/report/EpochsSection.hpp"
#include "clients/analyze/report/PdfPrinter.hpp"
#include "clients/analyze/report/ReportSections.hpp"
#include "clients/analyze/report/SessionReport.hpp"
#include "clients/analyze/session/SessionInputs.hpp"
#include "common/util/Time.hpp"
#include "common/util/Version.hpp"

namespace thermolio::analyze {

namespace {

struct ReportOptions {
  SessionInputOptions inputs;
  std::string out_dir;
  std::string chromium;  // empty: search PATH
  bool no_pdf = false;
  double pdf_timeout_s = 180;
  bool json = false;
  std::string title;
  epochs::EpochsRequest epochs;  // --transform, --reference, --segment-from: several sessions only
  std::vector<std::string> recordings;  // --recording: the MCAP files the sessions were made from
};

// Which session each --recording belongs to: the one whose span its messages overlap most. Throws
// report::RecordingError naming the file for a file that is not MCAP, one that overlaps no session, or two
// recordings of one session.
std::vector<std::filesystem::path> recordings_of_sessions(const std::vector<session::SessionFolder>& sessions,
                                                          const std::vector<std::string>& recordings) {
  std::vector<std::filesystem::path> of(sessions.size());
  for (const std::string& file : recordings) {
    const auto [first_ns, last_ns] = report::recording_time_span(file);
    std::size_t best = sessions.size();
    int64_t best_overlap = 0;
    std::string spans;
    for (std::size_t i = 0; i < sessions.size(); ++i) {
      const session::SessionManifest& m = sessions[i].manifest;
      if (!m.has_data_span()) continue;
      spans += (spans.empty() ? "" : "; ") + sessions[i].name() + " " + util::format_utc(m.start_ns) + " .. " +
               util::format_utc(m.end_ns);
      const int64_t overlap = std::min(last_ns, m.end_ns) - std::max(first_ns, m.start_ns);
      if (overlap > best_overlap) best = i, best_overlap = overlap;
    }
    if (best == sessions.size())
      throw report::RecordingError(file + ": its messages (" + util::format_utc(first_ns) + " .. " +
                                   util::format_utc(last_ns) + ") do not cover the session" +
                                   (sessions.size() == 1 ? "" : "s") + " (" + spans +
                                   "): not the recording a session was made from");
    if (!of[best].empty())
      throw report::RecordingError("--recording " + file + " and " + of[best].string() + " both cover session " +
                                   sessions[best].name());
    of[best] = file;
  }
  return of;
}

// The epochs analysis of several sessions, its files into `dir` (epochs.json among them), its figures for the
// report. Throws session::SessionError and epochs::EpochInputError (bad input: the command exits 2) and
// std::runtime_error when the folder or epochs.json cannot be written.
report::EpochFigures report_epochs(const std::vector<session::SessionFolder>& sessions, const ReportOptions& o,
                                   const std::filesystem::path& dir, const std::string& label,
                                   const report::ProgressFn& progress) {
  progress(std::to_string(sessions.size()) + " sessions: the epochs analysis (curves through the day, \u0394T maps)");
  const epochs::EpochsResult r = epochs::analyse_epochs(sessions, o.epochs, progress);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create the folder: " + ec.message());
  epochs::EpochsOutputConfig config;
  // Half the pixels of `epochs`' default: Chromium's time grows with the pixels embedded.
  config.render.width_px = 1200;
  config.render.height_px = 750;
  config.curves.width_px = 1400;
  config.curves.label = label;
  nlohmann::json j = epochs::epochs_json(o.epochs, r);
  const epochs::EpochsOutputs written = epochs::write_epochs_outputs(r, config, dir, j);
  if (!written.errors.empty()) throw std::runtime_error(written.errors.front());
  std::ofstream f(dir / "epochs.json");
  f << j.dump(2) << '\n';
  if (!f) throw std::runtime_error((dir / "epochs.json").string() + ": cannot write");
  return report::epoch_figures(r, written, dir.string());
}

// Per anomaly with a thermal frame: what the test and a reader need to find it again in the recording.
nlohmann::json frames_json(const report::SessionReport& r) {
  nlohmann::json out = nlohmann::json::array();
  for (const report::AnomalyEntry& e : r.anomalies) {
    if (!e.frame_facts) continue;
    const report::FrameFacts& f = *e.frame_facts;
    out.push_back({{"id", e.id},
                   {"centroid_m", {e.anomaly.centroid_m.x(), e.anomaly.centroid_m.y(), e.anomaly.centroid_m.z()}},
                   {"stamp_ns", f.stamp_ns},
                   {"frame_number", f.frame_number},
                   {"message_index", f.message_index},
                   {"frame_size_px", {f.frame_width_px, f.frame_height_px}},
                   {"centroid_px", {f.centroid_px.x(), f.centroid_px.y()}},
                   {"crop_px", {f.crop_px[0], f.crop_px[1], f.crop_px[2], f.crop_px[3]}},
                   {"range_m", f.range_m},
                   {"incidence_deg", f.incidence_deg},
                   {"weight", f.weight},
                   {"png", e.frame->png.string()}});
  }
  return out;
}

int run_report(const ReportOptions& o) {
  const char* name = "thermolio-analyze report";
  const auto t0 = std::chrono::steady_clock::now();
  const auto since = [&t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  SessionInputs inputs;
  try {
    inputs = load_session_inputs(o.inputs, 1, 0, {"map"});
  } catch (const session::SessionError& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return kExitBadInput;
  }
  for (const std::string& w : inputs.warnings) std::fprintf(stderr, "%s: warning: %s\n", name, w.c_str());
  const std::filesystem::path out = o.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "%s: cannot create %s: %s\n", name, out.c_str(), ec.message().c_str());
    return kExitOutputError;
  }
  const auto progress = [name, &since](const std::string& line) {
    std::fprintf(stderr, "%s: [%5.1f s] %s\n", name, since(), line.c_str());
  };

  report::ReportDocument doc;
  doc.software_version = std::string(util::software_version());
  doc.generated_utc_ns = util::now_ns();
  doc.site_dir = o.inputs.site_dir;
  doc.warnings = inputs.warnings;
  const session::SessionFolder& first = inputs.sessions.front();
  doc.title = !o.title.empty() ? o.title
              : inputs.sessions.size() == 1
                  ? "Thermal inspection: " + first.manifest.site + ", " + first.name()
                  : "Thermal inspection: " + first.manifest.site + ", " + std::to_string(inputs.sessions.size()) +
                        " sessions";
  std::vector<std::filesystem::path> recordings;
  try {
    recordings = recordings_of_sessions(inputs.sessions, o.recordings);
  } catch (const report::RecordingError& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return kExitBadInput;
  }
  if (inputs.sessions.size() > 1) {
    // First: bad input here (a --transform, sessions that do not overlap) should not wait for the long part.
    try {
      doc.epochs = report_epochs(inputs.sessions, o, out / "epochs", first.manifest.site, progress);
    } catch (const session::SessionError& e) {
      std::fprintf(stderr, "%s: %s\n", name, e.what());
      return kExitBadInput;
    } catch (const epochs::EpochInputError& e) {
      std::fprintf(stderr, "%s: the epochs analysis: %s\n", name, e.what());
      return kExitBadInput;
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "%s: %s\n", name, e.what());
      return kExitOutputError;
    }
  }
  const report::ReportConfig config;
  for (std::size_t i = 0; i < inputs.sessions.size(); ++i) {
    const session::SessionFolder& s = inputs.sessions[i];
    try {
      doc.sessions.push_back(
          report::build_session_report(s, out / "images" / s.name(), config, progress, recordings[i]));
    } catch (const report::RecordingError& e) {
      std::fprintf(stderr, "%s: %s\n", name, e.what());
      return kExitBadInput;
    } catch (const InputError& e) {
      std::fprintf(stderr, "%s: %s\n", name, e.what());
      return kExitBadInput;
    } catch (const session::SessionError& e) {
      std::fprintf(stderr, "%s: %s\n", name, e.what());
      return kExitBadInput;
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "%s: %s: %s\n", name, s.dir.c_str(), e.what());
      return kExitBadInput;
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "%s: %s\n", name, e.what());
      return kExitOutputError;
    }
  }

  const std::filesystem::path html_path = out / "report.html", pdf_path = out / "report.pdf";
  progress("writing " + html_path.string());
  std::string html;
  try {
    html = report::report_html(doc);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return kExitOutputError;
  }
  {
    std::ofstream f(html_path, std::ios::binary);
    f << html;
    f.flush();
    if (!f) {
      std::fprintf(stderr, "%s: cannot write %s\n", name, html_path.c_str());
      return kExitOutputError;
    }
  }
  int rc = kExitOk;
  std::string pdf_error;
  if (!o.no_pdf) {
    try {
      const std::filesystem::path chromium = report::find_chromium(o.chromium);
      progress("printing " + pdf_path.string() + " with " + chromium.string());
      report::print_pdf(chromium, html_path, pdf_path, o.pdf_timeout_s);
    } catch (const report::PdfError& e) {
      pdf_error = e.what();
      std::fprintf(stderr, "%s: no PDF: %s (the HTML is written: %s)\n", name, e.what(), html_path.c_str());
      rc = kExitOutputError;
    }
  }
  std::size_t anomalies = 0;
  for (const report::SessionReport& r : doc.sessions) anomalies += r.anomalies.size();
  const auto images_of = [](const report::SessionReport& r) {
    std::size_t n = r.views.size() + r.histograms.size() + (r.overview ? 1 : 0);
    for (const report::AnomalyEntry& e : r.anomalies) n += (e.crop ? 1 : 0) + (e.close_up ? 1 : 0) + (e.frame ? 1 : 0);
    return n;
  };
  const double seconds = since();
  if (o.json) {
    nlohmann::json j{{"html", html_path.string()},
                     {"html_bytes", html.size()},
                     {"pdf", o.no_pdf || !pdf_error.empty() ? nlohmann::json() : nlohmann::json(pdf_path.string())},
                     {"pdf_error", pdf_error},
                     {"seconds", seconds},
                     {"anomalies", anomalies},
                     {"sessions", nlohmann::json::array()}};
    for (const report::SessionReport& r : doc.sessions)
      j["sessions"].push_back({{"name", r.session.name()},
                               {"session_id", r.session.manifest.session_id},
                               {"voxels", r.voxels},
                               {"anomalies", r.anomalies.size()},
                               {"components", r.components.size() + r.clutter_components},
                               {"images", images_of(r)},
                               {"recording", r.recording.empty() ? nlohmann::json() : nlohmann::json(r.recording)},
                               {"recording_frames", r.recording_frames},
                               {"anomaly_frames", frames_json(r)},
                               {"seconds", r.seconds},
                               {"warnings", r.warnings}});
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("wrote %s (%.1f MB)%s: %zu session%s, %zu anomal%s, in %.1f s\n", html_path.c_str(),
                static_cast<double>(html.size()) / 1e6,
                o.no_pdf || !pdf_error.empty() ? "" : (" and " + pdf_path.string()).c_str(), doc.sessions.size(),
                doc.sessions.size() == 1 ? "" : "s", anomalies, anomalies == 1 ? "y" : "ies", seconds);
  }
  return rc;
}

}  // namespace

Subcommand add_report_command(CLI::App& parent) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* app = parent.add_subcommand(
      "report",
      "An inspection report of a saved session (or a section per session of a --site) for a structural\n"
      "engineer: REPORT_DIR/report.html (self-contained: images embedded, no script, no network) and\n"
      "REPORT_DIR/report.pdf (A4, printed by headless Chromium). The model's views, the anomalies (as\n"
      "`anomalies` finds them) with a crop and close-up each, the components (as `segment`), temperature\n"
      "histograms, the rig's calibration and the run's figures. Several sessions (times of day): the epochs'\n"
      "curves and dT maps (as `epochs`). --recording FILE.mcap: each anomaly's best thermal frame beside its\n"
      "crop. Exit 1 when the PDF cannot be printed (the HTML is still written).\n"
      "Example: thermolio-analyze report --session out/sessions/walk --out out/report");
  add_session_input_options(app, o->inputs);
  app->add_option("--out", o->out_dir, "The report folder: report.html, report.pdf and the images (created)")
      ->required();
  app->add_option("--chromium", o->chromium, "The browser that prints the PDF (default: chromium on PATH)");
  app->add_flag("--no-pdf", o->no_pdf, "Write the HTML only");
  app->add_option("--pdf-timeout-s", o->pdf_timeout_s, "Give up printing after this long")
      ->check(CLI::Range(1.0, 3600.0))
      ->capture_default_str();
  app->add_option("--title", o->title, "The report's title (default: the site and the session)");
  app->add_flag("--json", o->json, "Print the summary as JSON (files, sessions, anomalies, seconds)");
  app->add_option("--recording", o->recordings,
                  "FILE.mcap, repeatable: the recording a session was made from (its raw thermal frames): each "
                  "anomaly gets the camera frame that sees it best beside its crop. A recording belongs to the "
                  "session whose time span it covers");
  app->add_option("--transform", o->epochs.transforms,
                  "NAME=FILE.json, repeatable, several sessions only: session NAME is mapped into the reference "
                  "session's frame by FILE's 4x4 `transform` (align --json), as `epochs` takes it; sessions "
                  "without one are assumed in that frame");
  app->add_option("--reference", o->epochs.reference,
                  "Several sessions: the session (folder name) whose frame the epochs are compared in; default: "
                  "the earliest by time of day");
  app->add_option("--segment-from", o->epochs.segment_from,
                  "Several sessions: the session whose map gives the epochs' classes; default: the reference");
  return {app, [o] { return run_report(*o); }};
}

}  // namespace thermolio::analyze
