// The whole document from a made-up session: its sections, the anomaly table's rows, escaping, embedded
// images and no script or outside reference; the epochs section from a made-up analysis of two sessions.
#include <gtest/gtest.h>

#include <string>

#include "clients/analyze/report/ReportSections.hpp"
#include "clients/analyze/report/TemperatureHistogram.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::analyze::report {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

SessionReport made_up_session(const test::ScratchDir& dir) {
  SessionReport r;
  r.session.dir = dir / "walk";
  r.session.manifest.site = "Hall <A&B>";
  r.session.manifest.device_id = "sim-rig";
  r.session.manifest.session_id = "20261225T054139Z-sim-rig";
  r.session.manifest.start_ns = 1784470201'000'000'000;
  r.session.manifest.end_ns = 1784470231'900'000'000;
  r.session.manifest.utc_offset_h = 8;
  r.session.manifest.trajectory_segments = 1;
  r.voxels = 1000;
  r.voxel_size_m = 0.02f;
  r.range = {20, 25};
  const std::vector<float> t{20.5f, 21.0f, 22.0f};
  write_temperature_histogram(dir.file("h.png"), t, r.range, "all", HistogramConfig{});
  r.histograms.push_back({dir / "h.png", "The whole model", "all voxels"});
  for (std::size_t i = 1; i <= 3; ++i) {
    AnomalyEntry e;
    e.id = i;
    e.anomaly.kind = anomaly::AnomalyKind::kMoisture;
    e.anomaly.centroid_m = {1.0 * i, -2.0, 0.5};
    e.anomaly.delta_temperature_c = -1.25;
    if (i == 2) {
      e.component_id = 8;
      e.component_class = "wall";
    }
    r.anomalies.push_back(e);
  }
  ClassEntry wall;
  wall.surface_class = segment::SurfaceClass::kWall;
  wall.components = 1;
  wall.area_m2 = 12.5;
  wall.anomaly_ids = {2};
  r.classes.push_back(wall);
  r.status.error = "the session saved no status.json";
  r.trajectory.error = "no trajectory";
  r.rig_error = "no rig";
  return r;
}

TEST(ReportDocument, SectionsTableRowsEscapingAndNothingOutside) {
  const test::ScratchDir dir("report-doc");
  ReportDocument doc;
  doc.title = "Thermal inspection: Hall <A&B>, walk";
  doc.software_version = "0.1.0";
  doc.generated_utc_ns = 1798177308'000'000'000;
  doc.sessions.push_back(made_up_session(dir));
  const std::string html = report_html(doc);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  for (const char* id : {"id=\"walk\"", "id=\"walk-model\"", "id=\"walk-anomalies\"", "id=\"walk-components\"",
                         "id=\"walk-temperatures\"", "id=\"walk-calibration\"", "id=\"walk-run\"", "id=\"epochs\""})
    EXPECT_NE(html.find(id), std::string::npos) << id;
  EXPECT_NE(html.find("How to read this report"), std::string::npos);
  EXPECT_NE(html.find("Hall &lt;A&amp;B&gt;"), std::string::npos);
  EXPECT_EQ(html.find("Hall <A&B>"), std::string::npos);
  EXPECT_NE(html.find("2026-07-19 22:10 (UTC+8)"), std::string::npos);
  // The anomaly table: a row per anomaly, linked to its card; the component where known.
  const std::size_t table = html.find("<table class=\"anomalies\">");
  ASSERT_NE(table, std::string::npos);
  const std::string body = html.substr(table, html.find("</table>", table) - table);
  EXPECT_EQ(count(body, "<tr>"), 1u + 3u);  // header and rows
  EXPECT_NE(body.find("wall 8"), std::string::npos);
  EXPECT_NE(html.find("id=\"walk-anomaly-3\""), std::string::npos);
  EXPECT_NE(html.find("\u22121.25"), std::string::npos);  // a real minus sign
  // Self-contained: images inline, no script, no link out.
  EXPECT_EQ(count(html, "<img src=\"data:image/png;base64,"), 1u);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  // What could not be read is said.
  EXPECT_NE(html.find("the session saved no status.json"), std::string::npos);
  EXPECT_NE(html.find("no rig"), std::string::npos);
}

TEST(ReportDocument, AMissingImageNamesTheFile) {
  const test::ScratchDir dir("report-doc-missing");
  ReportDocument doc;
  doc.sessions.push_back(made_up_session(dir));
  doc.sessions.back().views.push_back({dir / "gone.png", "Front", ""});
  try {
    report_html(doc);
    FAIL() << "a missing image was not reported";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gone.png"), std::string::npos) << e.what();
  }
}

TEST(ReportDocument, EpochsSectionShowsTheFiguresTheChangesAndTheRegistration) {
  const test::ScratchDir dir("report-epochs");
  const std::vector<float> t{20.5f, 21.0f, 22.0f};
  write_temperature_histogram(dir.file("curves.png"), t, {20, 25}, "curves", HistogramConfig{});
  write_temperature_histogram(dir.file("delta.png"), t, {20, 25}, "delta", HistogramConfig{});
  std::vector<session::SessionFolder> folders(2);
  folders[0].dir = dir / "noon";
  folders[1].dir = dir / "night";
  epochs::EpochsResult r;
  r.epoch_list.resize(2);
  r.epoch_list[0].name = "noon";
  r.epoch_list[0].start_h = r.epoch_list[0].mid_h = 12.75;
  r.epoch_list[0].transform_source = "reference";
  r.epoch_list[1].name = "night";
  r.epoch_list[1].start_h = r.epoch_list[1].mid_h = 22 + 1.0 / 6;
  r.epoch_list[1].transform_source = "night-onto-noon.json";
  r.cells.cell_size_m = 0.05;
  r.curves.cells = 1234;
  epochs::PairComparison p;
  p.earlier = 0;
  p.later = 1;
  p.cells = {0, 1, 2};
  p.all.delta_c.mean = -5.25;
  p.all.delta_c.median = -4.5;
  p.all.delta_c.p5 = -17.75;
  p.all.delta_c.p95 = -1.5;
  epochs::ClassDelta wall;
  wall.surface_class = segment::SurfaceClass::kWall;
  wall.delta_c.mean = -3.75;
  p.classes.push_back(wall);
  r.pairs.push_back(p);
  epochs::EpochsOutputs written;
  written.curves_png = dir / "curves.png";
  written.delta_maps.push_back({0, dir / "delta.png", {-18, 18}});

  const EpochFigures f = epoch_figures(r, written, "out/epochs");
  ASSERT_EQ(f.figures.size(), 2u);
  EXPECT_EQ(f.figures[1].title, "Change from 12:45 to 22:10");
  ASSERT_EQ(f.changes.size(), 1u);
  EXPECT_EQ(f.changes[0].earlier, "12:45 (noon)");
  const std::string html = epochs_section(folders, f);
  EXPECT_EQ(count(html, "<img"), 2u);
  EXPECT_EQ(count(html, "<tr>"), 3u + 2u);  // the sessions (a head, two rows) and the changes (a head, one row)
  for (const char* text : {"\u22125.25", "\u22124.50", "\u221217.75", "\u22123.75", "wall (°C)", "1234 cells",
                           "night-onto-noon.json", "out/epochs", "Temperatures through the day"})
    EXPECT_NE(html.find(text), std::string::npos) << text;
  EXPECT_EQ(html.find("One session gives"), std::string::npos);
  EXPECT_NE(epochs_section({folders.data(), 1}, std::nullopt).find("One session gives"), std::string::npos);
}

}  // namespace
}  // namespace thermolio::analyze::report
