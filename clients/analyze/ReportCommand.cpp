#include "clients/analyze/ReportCommand.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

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
};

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
  const report::ReportConfig config;
  for (const session::SessionFolder& s : inputs.sessions) {
    try {
      doc.sessions.push_back(report::build_session_report(s, out / "images" / s.name(), config, progress));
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
    for (const report::AnomalyEntry& e : r.anomalies) n += (e.crop ? 1 : 0) + (e.close_up ? 1 : 0);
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
      "histograms, the rig's calibration and the run's figures. Exit 1 when the PDF cannot be printed (the\n"
      "HTML is still written).\n"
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
  return {app, [o] { return run_report(*o); }};
}

}  // namespace thermolio::analyze
