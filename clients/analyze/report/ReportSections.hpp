#pragma once
// The report's HTML: one self-contained document (CSS inline, images as data: URIs, no script) that reads on
// a screen and prints on A4 (print CSS: each major section on a new page, tables and anomaly cards not split).
// A header with what was inspected and how to read the report, then per session: its facts, the model's
// views, the anomalies (table, overview, a card each), the components, the temperature histograms, the
// rig's calibration and the run's figures; at the end the sessions of the site and the epochs' place.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "clients/analyze/report/EpochsSection.hpp"
#include "clients/analyze/report/ReportContent.hpp"

namespace thermolio::analyze::report {

struct ReportDocument {
  std::string title;
  std::string software_version;  // of this program
  int64_t generated_utc_ns = 0;
  std::string site_dir;  // --site, empty for --session
  std::vector<SessionReport> sessions;
  std::optional<EpochFigures> epochs;  // thermolio-analyze epochs' figures, once wired in
  std::vector<std::string> warnings;
};

// Throws std::runtime_error naming the PNG when an image cannot be embedded.
std::string report_html(const ReportDocument& doc);

}  // namespace thermolio::analyze::report
