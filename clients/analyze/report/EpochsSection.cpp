#include "clients/analyze/report/EpochsSection.hpp"

#include "clients/analyze/report/HtmlWriter.hpp"
#include "clients/analyze/report/ReportText.hpp"

namespace thermolio::analyze::report {

namespace {

std::string epoch_label(const epochs::Epoch& e) { return epochs::clock_of(e.start_h) + " (" + e.name + ")"; }

std::string cells_text(double cell_size_m) { return number_text(100 * cell_size_m, 0) + " cm"; }

}  // namespace

EpochFigures epoch_figures(const epochs::EpochsResult& r, const epochs::EpochsOutputs& outputs,
                           const std::string& data_dir) {
  EpochFigures f;
  const std::vector<epochs::Epoch>& list = r.epoch_list;
  const std::string cell = cells_text(r.cells.cell_size_m);
  if (!outputs.curves_png.empty()) {
    std::string times;
    for (const epochs::Epoch& e : list) times += (times.empty() ? "" : ", ") + epochs::clock_of(e.mid_h);
    f.figures.push_back(
        {outputs.curves_png, "Temperatures through the day",
         printf_string(
             "each kind of surface at the middle of every session (%s, local time): the line is its "
             "mean temperature, the dark band holds 90 %% of its surface (5th to 95th percentile), the "
             "light band its coldest to warmest %s cell. ",
             times.c_str(), cell.c_str()) +
             (r.curves.common_to_all
                  ? printf_string(
                        "Every session is measured over the same %zu cells (the surface seen in all of "
                        "them), so the curves compare like with like. ",
                        r.curves.cells)
                  : std::string(
                        "No cell was seen in every session: each point is over that session's own cells. ")) +
             "Surfaces warm and cool at their own pace: sunlit walls and paving warm through the day and "
             "cool "
             "after dark; glass follows the sky it mirrors. Read an anomaly against its surface's curve: one "
             "that "
             "stays cold by day and by night points to moisture, one warm in the sun and neutral at night to "
             "a "
             "hollow layer (delamination)."});
  }
  for (const epochs::DeltaMapFile& d : outputs.delta_maps) {
    const epochs::PairComparison& p = r.pairs[d.pair];
    const epochs::Epoch &a = list[p.earlier], &b = list[p.later];
    const epochs::ValueSummary& s = p.all.delta_c;
    f.figures.push_back(
        {d.png, "Change from " + epochs::clock_of(a.start_h) + " to " + epochs::clock_of(b.start_h),
         "\u0394T = the temperature at " + epoch_label(b) + " minus that at " + epoch_label(a) + ", per " +
             cell + " cell seen in both sessions (" + std::to_string(p.cells.size()) +
             " cells), in the reference session's frame. Red and orange warmed, blue and violet cooled, "
             "green "
             "stayed the same; the colours span " +
             number_text(d.range.min_c, 1) + " to +" + number_text(d.range.max_c, 1) +
             " \u00b0C. Over every cell: median " + signed_number_text(s.median, 2) +
             " \u00b0C, 90 % between " + signed_number_text(s.p5, 2) + " and " +
             signed_number_text(s.p95, 2) +
             " \u00b0C. A patch that changes unlike the surface around it responds to the sun and the air "
             "differently: a different material, moisture or a hollow behind it."});
  }
  for (const epochs::PairComparison& p : r.pairs) {
    if (!epochs::is_consecutive(p)) continue;
    EpochChange c;
    c.earlier = epoch_label(list[p.earlier]);
    c.later = epoch_label(list[p.later]);
    c.hours_apart = list[p.later].mid_h - list[p.earlier].mid_h;
    c.cells = p.cells.size();
    c.mean_c = p.all.delta_c.mean;
    c.median_c = p.all.delta_c.median;
    c.p5_c = p.all.delta_c.p5;
    c.p95_c = p.all.delta_c.p95;
    for (const epochs::ClassDelta& d : p.classes)
      c.class_mean_c.emplace_back(std::string(epochs::class_label(d.surface_class)), d.delta_c.mean);
    f.changes.push_back(std::move(c));
  }
  const epochs::Epoch& ref = list[r.reference];
  std::string frames = "Compared in the frame of " + epoch_label(ref) + ".";
  for (const epochs::Epoch& e : list) {
    if (&e == &ref) continue;
    frames += e.transform_source == "assumed"
                  ? " " + e.name +
                        " is assumed to share that frame (no registration given: right only when the rig "
                        "started at the same spot; otherwise register it with thermolio-analyze align "
                        "and pass --transform " +
                        e.name + "=FILE)."
                  : " " + e.name + " is taken into it by the registration in " + e.transform_source + ".";
  }
  f.notes.push_back(frames);
  f.notes.push_back(r.segmented ? "Surface classes from " + epoch_label(list[r.segmented_epoch]) + "'s model."
                                : std::string("Not segmented: no classes."));
  for (const std::string& w : r.warnings) f.notes.push_back("Warning: " + w);
  f.notes.push_back(
      "The analysis' data (each session's cells, the \u0394T clouds, cells.csv, epochs.json) is in " +
      data_dir + ".");
  return f;
}

std::string epochs_section(std::span<const session::SessionFolder> sessions,
                           const std::optional<EpochFigures>& epochs) {
  std::string out = "<section class=\"major\" id=\"epochs\">\n<h2>Sessions and epochs</h2>\n";
  HtmlTable table({{"session"}, {"session id"}, {"local start"}, {"duration", true}, {"voxels", true}},
                  "sessions");
  for (const session::SessionFolder& s : sessions) {
    const session::SessionManifest& m = s.manifest;
    table.add_row({html_escape(s.name()), html_escape(m.session_id),
                   m.has_data_span() ? html_escape(local_time_text(m.start_ns, m.utc_offset_h)) : "\u2013",
                   m.has_data_span()
                       ? html_escape(duration_text(1e-9 * static_cast<double>(m.end_ns - m.start_ns)))
                       : "\u2013",
                   std::to_string(m.map_voxels)});
  }
  out += "<p>The sessions this report covers, by start time.</p>\n" + table.html();
  if (epochs) {
    out +=
        "<p>The same structure at several times of day: each session's model is cut into the same small "
        "cubes, "
        "so a cube's temperature can be followed from one session to the next. The sun, the air and the sky "
        "heat and cool each material at its own pace; a defect shows as a place that does not follow its "
        "surface.</p>\n";
    if (!epochs->changes.empty()) {
      std::vector<HtmlTable::Column> columns{
          {"from"},         {"to"},       {"hours", true}, {"cells", true}, {"mean ΔT (°C)", true},
          {"median", true}, {"p5", true}, {"p95", true}};
      std::vector<std::string> classes;
      for (const auto& [name, mean] : epochs->changes.front().class_mean_c) {
        (void)mean;
        if (name == "all") continue;
        classes.push_back(name);
        columns.push_back({html_escape(name) + " (°C)", true});
      }
      HtmlTable changes(std::move(columns), "epoch-changes");
      for (const EpochChange& c : epochs->changes) {
        std::vector<std::string> row{html_escape(c.earlier),          html_escape(c.later),
                                     number_text(c.hours_apart, 1),   std::to_string(c.cells),
                                     signed_number_text(c.mean_c, 2), signed_number_text(c.median_c, 2),
                                     signed_number_text(c.p5_c, 2),   signed_number_text(c.p95_c, 2)};
        for (const std::string& k : classes) {
          std::string cell = "\u2013";
          for (const auto& [name, mean] : c.class_mean_c)
            if (name == k) cell = signed_number_text(mean, 2);
          row.push_back(cell);
        }
        changes.add_row(std::move(row));
      }
      out +=
          "<h3>How much each session changed from the one before</h3>\n<p>ΔT is the later temperature minus "
          "the "
          "earlier one over the cells both sessions saw; p5 and p95 bound 90 % of the cells; the last "
          "columns "
          "give the mean ΔT of each kind of surface.</p>\n" +
          changes.html();
    }
    for (const ReportImage& f : epochs->figures)
      out += html_figure(f.png, f.title, f.title + ": " + f.caption, "wide");
    for (const std::string& n : epochs->notes) out += "<p class=\"note\">" + html_escape(n) + "</p>\n";
  } else if (sessions.size() > 1) {
    out +=
        "<p class=\"note\">How each anomaly's contrast changes across these sessions (curves over the time "
        "of day, "
        "and \u0394T maps between sessions) is the epochs analysis: <code>thermolio-analyze epochs</code>. "
        "Its "
        "figures are not part of this report.</p>\n";
  } else {
    out +=
        "<p class=\"note\">One session gives each anomaly's contrast at one time of day only. Sessions of "
        "the same "
        "structure at other times (a site folder, <code>--site</code>) let the epochs analysis "
        "(<code>thermolio-analyze epochs</code>) tell, for example, a delamination (warm in the sun, neutral "
        "at "
        "night) from moisture (cool by day and night).</p>\n";
  }
  out += "</section>\n";
  return out;
}

}  // namespace thermolio::analyze::report
