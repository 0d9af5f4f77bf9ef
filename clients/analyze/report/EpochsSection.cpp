#include "clients/analyze/report/EpochsSection.hpp"

#include "clients/analyze/report/HtmlWriter.hpp"
#include "clients/analyze/report/ReportText.hpp"

namespace thermolio::analyze::report {

std::string epochs_section(std::span<const session::SessionFolder> sessions,
                           const std::optional<EpochFigures>& epochs) {
  std::string out = "<section class=\"major\" id=\"epochs\">\n<h2>Sessions and epochs</h2>\n";
  HtmlTable table({{"session"}, {"session id"}, {"local start"}, {"duration", true}, {"voxels", true}}, "sessions");
  for (const session::SessionFolder& s : sessions) {
    const session::SessionManifest& m = s.manifest;
    table.add_row({html_escape(s.name()), html_escape(m.session_id),
                   m.has_data_span() ? html_escape(local_time_text(m.start_ns, m.utc_offset_h)) : "\u2013",
                   m.has_data_span() ? html_escape(duration_text(1e-9 * static_cast<double>(m.end_ns - m.start_ns)))
                                     : "\u2013",
                   std::to_string(m.map_voxels)});
  }
  out += "<p>The sessions this report covers, by start time.</p>\n" + table.html();
  if (epochs) {
    for (const ReportImage& f : epochs->figures) out += html_figure(f.png, f.title, f.title + ": " + f.caption, "wide");
    for (const std::string& n : epochs->notes) out += "<p class=\"note\">" + html_escape(n) + "</p>\n";
  } else if (sessions.size() > 1) {
    out += "<p class=\"note\">How each anomaly's contrast changes across these sessions (curves over the time of day, "
           "and \u0394T maps between sessions) is the epochs analysis: <code>thermolio-analyze epochs</code>. Its "
           "figures are not part of this report yet.</p>\n";
  } else {
    out += "<p class=\"note\">One session gives each anomaly's contrast at one time of day only. Sessions of the same "
           "structure at other times (a site folder, <code>--site</code>) let the epochs analysis "
           "(<code>thermolio-analyze epochs</code>) tell, for example, a delamination (warm in the sun, neutral at "
           "night) from moisture (cool by day and night).</p>\n";
  }
  out += "</section>\n";
  return out;
}

}  // namespace thermolio::analyze::report
