#include "clients/analyze/report/ReportSections.hpp"

#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <numbers>

#include "clients/analyze/report/HtmlWriter.hpp"
#include "clients/analyze/report/ReportText.hpp"
#include "common/util/Time.hpp"

namespace thermolio::analyze::report {

namespace {

// Print first: A4 pages, a major section per page; on a screen a page-wide column.
constexpr const char* kReportCss = R"css(
@page { size: A4; margin: 13mm 12mm 14mm 12mm; }
html { font-family: "DejaVu Sans", "Helvetica", "Arial", sans-serif; font-size: 9.5pt; color: #1e1e1e; }
body { max-width: 186mm; margin: 0 auto; padding: 4mm 0; line-height: 1.38; }
h1 { font-size: 19pt; margin: 0 0 2mm 0; }
h2 { font-size: 14pt; margin: 0 0 3mm 0; padding-bottom: 1mm; border-bottom: 0.5mm solid #b4441c; }
h3 { font-size: 11pt; margin: 4mm 0 1.5mm 0; }
p { margin: 1.5mm 0; }
.subtitle { color: #555; margin-bottom: 4mm; }
.note { color: #444; font-size: 8.8pt; }
.warning { color: #8a1c00; }
section.major { break-before: page; }
section.first, section.follows { break-before: auto; }
section.follows { margin-top: 8mm; }
table { border-collapse: collapse; width: 100%; margin: 2mm 0 3mm 0; font-size: 8.2pt; }
th, td { border-bottom: 0.2mm solid #d0d0d0; padding: 0.8mm 1.4mm; text-align: left; vertical-align: top; }
th { background: #f1ece8; font-weight: bold; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; }
td.num { white-space: nowrap; }
tr { break-inside: avoid; }
thead { display: table-header-group; }
table.facts th { background: none; width: 42mm; }
figure { margin: 2mm 0 4mm 0; break-inside: avoid; }
figure img { width: 100%; height: auto; display: block; border: 0.2mm solid #ddd; }
figcaption { font-size: 8.4pt; color: #444; margin-top: 1mm; }
.pair { display: grid; grid-template-columns: 1fr 1fr; gap: 3mm; }
.pair figure { margin: 0; }
.card { break-inside: avoid; margin: 0 0 3mm 0; padding: 1.5mm 0 0 0; border-top: 0.3mm solid #e0d4cc; }
.card p { margin: 0.5mm 0 1.5mm 0; font-size: 8.8pt; }
.card h3 { margin-top: 0; }
.howto { background: #f7f4f1; border-left: 1mm solid #b4441c; padding: 2mm 4mm; margin: 3mm 0; }
.howto h2 { border: none; font-size: 12pt; margin-bottom: 1mm; }
.howto dt { font-weight: bold; margin-top: 1.2mm; }
.howto dd { margin: 0 0 0 5mm; }
.hist { display: grid; grid-template-columns: 1fr 1fr; gap: 3mm; margin-bottom: 0; }
.hist figure { margin: 0; }
section.major > :last-child { margin-bottom: 0; }
code { font-family: "DejaVu Sans Mono", monospace; font-size: 8.5pt; }
a { color: #8a2f10; text-decoration: none; }
@media screen { body { padding: 8mm; } section.major { margin-top: 12mm; } }
)css";

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

std::string num(double v, int decimals) { return number_text(v, decimals); }
std::string signed_num(double v, int decimals) { return signed_number_text(v, decimals); }
std::string point_text(const Eigen::Vector3d& p) { return num(p.x(), 2) + ", " + num(p.y(), 2) + ", " + num(p.z(), 2); }
std::string thousands(std::size_t n) {
  const std::string d = std::to_string(n);
  std::string out;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (i > 0 && (d.size() - i) % 3 == 0) out += "\u2009";
    out += d[i];
  }
  return out;
}

// HTML ids within the document: a session's prefix and the anomaly number.
std::string anchor_prefix(const SessionReport& r) {
  std::string out;
  for (const char c : r.session.name()) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return out;
}
std::string anomaly_anchor(const SessionReport& r, std::size_t id) {
  return anchor_prefix(r) + "-anomaly-" + std::to_string(id);
}
std::string anomaly_links(const SessionReport& r, const std::vector<std::size_t>& ids) {
  if (ids.empty()) return "\u2013";
  std::string out;
  for (const std::size_t id : ids)
    out += (out.empty() ? "" : ", ") + std::string("<a href=\"#") + anomaly_anchor(r, id) + "\">" + std::to_string(id) +
           "</a>";
  return out;
}

std::string kind_explained(anomaly::AnomalyKind k) {
  switch (k) {
    case anomaly::AnomalyKind::kMoisture: return "colder than its surface (evaporation; wet material)";
    case anomaly::AnomalyKind::kCrack: return "narrow and long";
    case anomaly::AnomalyKind::kDelamination: return "warmer and compact (a hollow layer)";
    case anomaly::AnomalyKind::kThermalBridge: return "warmer and elongated (heat leaking through)";
    case anomaly::AnomalyKind::kUnknown: break;
  }
  return "not classified";
}

std::string how_to_read() {
  return R"html(<div class="howto">
<h2>How to read this report</h2>
<dl>
<dt>The model</dt>
<dd>A 3D model of the surfaces the rig scanned, each small cube of surface (a voxel) coloured by the temperature
the thermal camera measured there. Colours follow the <em>iron</em> palette: black and purple are cold, red and
orange warmer, yellow and white warmest; the colour bar beside each image gives the °C. Positions are in metres in
the session's own frame: its origin is where the rig started, z points up.</dd>
<dt>Anomalies</dt>
<dd>Places warmer or colder than the rest of the same surface around them. <strong>ΔT</strong> is the difference
to that surface's own typical temperature (its background): negative is colder. The <em>kind</em> is read from the
shape and the sign: <em>moisture</em> colder than its surface, <em>crack</em> narrow and long, <em>delamination</em>
warmer and compact, <em>thermal bridge</em> warmer and elongated. <em>Confidence</em> (0–1) rises with the contrast
against the local noise and with the size. Large sharp-edged regions (glass mirroring the sky) are set aside and
not listed.</dd>
<dt>One time of day</dt>
<dd>A session shows the contrast at the time it was recorded only. A delamination warms in the sun but is
about neutral at night, and one seen cooler than its surface is listed as moisture; compare sessions at other
times before deciding on a repair.</dd>
<dt>Components</dt>
<dd>The model split into structural parts (ground, wall, window, column, stair, ramp, canopy, deck, railing,
other), with each part's area and temperatures: the mean, the extremes, and the 5th and 95th percentiles (90 % of
the surface lies between them).</dd>
<dt>Accuracy</dt>
<dd>The last pages give the rig's calibration and how the run went (tracking, lost data). They hold no
reference measurement: the model's absolute accuracy is checked separately against surveyed points.</dd>
</dl>
</div>
)html";
}

std::string facts_table(const SessionReport& r) {
  const session::SessionManifest& m = r.session.manifest;
  HtmlTable t({{"", false}, {"", false}}, "facts");
  const auto row = [&t](const std::string& key, const std::string& value) { t.add_row({html_escape(key), value}); };
  row("Site", html_escape(m.site));
  row("Device", html_escape(m.device_id));
  row("Session", html_escape(m.session_id) + " <span class=\"note\">(folder " + html_escape(r.session.name()) + ")</span>");
  if (m.has_data_span()) {
    row("Recorded", html_escape(local_time_text(m.start_ns, m.utc_offset_h) + " local time, for " +
                                duration_text(1e-9 * static_cast<double>(m.end_ns - m.start_ns))));
    row("Time of day", html_escape(printf_string("%.2f h to %.2f h (the heat flow through a wall depends on it)",
                                                 session::local_time_of_day_h(m.start_ns, m.utc_offset_h),
                                                 session::local_time_of_day_h(m.end_ns, m.utc_offset_h))));
  } else {
    row("Recorded", "unknown (the session has no trajectory)");
  }
  row("Model", html_escape(thousands(r.voxels) + " voxels of " + num(100.0 * r.voxel_size_m, 1) + " cm; " +
                           num(r.range.min_c, 1) + " to " + num(r.range.max_c, 1) + " °C (1st to 99th percentile)"));
  row("Recorded with", html_escape("thermolio " + m.software_version));
  return t.html();
}

std::string views_section(const SessionReport& r) {
  std::string out = "<section class=\"major\" id=\"" + anchor_prefix(r) + "-model\">\n<h2>The thermal model</h2>\n";
  if (!r.views_error.empty()) out += "<p class=\"warning\">" + html_escape(r.views_error) + "</p>\n";
  for (const ReportImage& v : r.views) out += html_figure(v.png, v.title, v.title + ". " + v.caption);
  out += "</section>\n";
  return out;
}

std::string anomalies_section(const SessionReport& r) {
  std::string out = "<section class=\"major\" id=\"" + anchor_prefix(r) + "-anomalies\">\n<h2>Anomalies</h2>\n";
  out += "<p>" +
         html_escape(printf_string("%zu anomal%s on %.0f m² of examined surface (surfaces away from edges and "
                                   "corners); %zu region%s set aside as reflections.",
                                   r.anomalies.size(), r.anomalies.size() == 1 ? "y" : "ies", r.examined_area_m2,
                                   r.set_aside, r.set_aside == 1 ? "" : "s")) +
         " Strongest first (peak |ΔT| × area). Centroids in metres in the session's frame.</p>\n";
  if (r.overview) out += html_figure(r.overview->png, r.overview->title, r.overview->title + ". " + r.overview->caption);
  HtmlTable t({{"id", true},
               {"kind"},
               {"centroid x, y, z (m)", true},
               {"area (m²)", true},
               {"length (m)", true},
               {"mean ΔT (°C)", true},
               {"peak ΔT (°C)", true},
               {"confidence", true},
               {"on component"}},
              "anomalies");
  for (const AnomalyEntry& e : r.anomalies) {
    const anomaly::Anomaly& a = e.anomaly;
    t.add_row({"<a href=\"#" + anomaly_anchor(r, e.id) + "\">" + std::to_string(e.id) + "</a>",
               html_escape(std::string(anomaly::to_string(a.kind))), point_text(a.centroid_m), num(a.area_m2, 3),
               num(a.length_m, 2), signed_num(a.delta_temperature_c, 2), signed_num(a.peak_delta_temperature_c, 2),
               num(a.confidence, 2),
               e.component_id ? html_escape(e.component_class) + " " + std::to_string(*e.component_id) : "\u2013"});
  }
  out += t.html();
  if (r.anomalies.empty()) return out + "</section>\n";
  out += "<h3>Each anomaly</h3>\n";
  out += "<p>Left: the model around the anomaly in perspective; right: its surface seen straight on (along its "
         "normal), to true scale. A ring marks the anomaly; the colours span its surface's background temperature "
         "plus and minus 1.5 times its peak ΔT (at least 1 °C), so that its contrast fills the palette.</p>\n";
  if (r.recording.empty()) {
    out += "<p class=\"note\">A session folder holds the model, not the thermal camera's frames, so no camera frame "
           "of an anomaly is shown here; the close-up stands in for it. To see the frames, replay the session's "
           "recording (<code>thermolio-view --recording FILE</code>), or give it to the report "
           "(<code>--recording FILE</code>).</p>\n";
  } else {
    out += "<p>" +
           html_escape(printf_string("Beside the model: the thermal camera's own frame that sees the anomaly best, "
                                     "chosen among the %zu frames of the recording %s within this session: the "
                                     "anomaly in front of the camera, well inside the image, as near and as "
                                     "head-on as the walk came. Its pixels are converted to °C as the model's were "
                                     "(emissivity %.2f, reflected temperature %.1f °C) and wear the same colours; a "
                                     "ring marks the anomaly's centre. Frames in which the model stands between "
                                     "the camera and the anomaly are passed over.",
                                     r.recording_frames, r.recording.c_str(), r.recording_emissivity,
                                     r.recording_reflected_c)) +
           "</p>\n";
    if (!r.recording_note.empty()) out += "<p class=\"note\">" + html_escape(r.recording_note) + "</p>\n";
  }
  if (r.anomalies_without_views > 0)
    out += "<p class=\"note\">" +
           html_escape(printf_string("The %zu weakest anomalies are in the table only, without views.",
                                     r.anomalies_without_views)) +
           "</p>\n";
  for (const AnomalyEntry& e : r.anomalies) {
    const anomaly::Anomaly& a = e.anomaly;
    out += "<div class=\"card\" id=\"" + anomaly_anchor(r, e.id) + "\">\n<h3>" +
           html_escape(printf_string("Anomaly %zu: ", e.id) + std::string(anomaly::to_string(a.kind))) + "</h3>\n";
    out += "<p>" +
           html_escape(kind_explained(a.kind) + "; mean ΔT " + signed_num(a.delta_temperature_c, 2) + " °C, peak " +
                       signed_num(a.peak_delta_temperature_c, 2) + " °C against its surface's " +
                       num(a.background_c, 2) + " °C (local noise " + num(a.noise_c, 2) + " °C); " +
                       num(a.area_m2, 3) + " m², " + num(a.length_m, 2) + " m long and " + num(a.width_m, 2) +
                       " m wide; at " + point_text(a.centroid_m) + " m") +
           (e.component_id ? html_escape(", on " + e.component_class + " " + std::to_string(*e.component_id)) : "") +
           html_escape("; confidence " + num(a.confidence, 2) + ".") +
           (e.crop || e.close_up
                ? html_escape(" Colours " + num(e.view_range.min_c, 2) + " to " + num(e.view_range.max_c, 2) + " °C.")
                : "") +
           "</p>\n";
    if (!e.crop && !e.close_up) {
      out += "</div>\n";
      continue;
    }
    out += "<div class=\"pair\">\n";
    if (e.crop) out += html_figure(e.crop->png, e.crop->title, e.crop->caption);
    if (e.frame) out += html_figure(e.frame->png, e.frame->title, e.frame->caption);
    if (e.close_up) out += html_figure(e.close_up->png, e.close_up->title, e.close_up->caption);
    out += "</div>\n";
    if (!r.recording.empty() && !e.frame)
      out += "<p class=\"note\">No frame of the recording shows it: none within the view range, in front of the "
             "camera and well inside the image.</p>\n";
    out += "</div>\n";
  }
  return out + "</section>\n";
}

std::string components_section(const SessionReport& r) {
  std::string out = "<section class=\"major\" id=\"" + anchor_prefix(r) + "-components\">\n<h2>Components</h2>\n";
  out += "<p>The model split into structural components. Temperatures in °C over each class's or component's "
         "voxels; p5 and p95 are the 5th and 95th percentiles.</p>\n";
  HtmlTable classes({{"class"},
                     {"components", true},
                     {"area (m²)", true},
                     {"mean", true},
                     {"min", true},
                     {"p5", true},
                     {"p95", true},
                     {"max", true},
                     {"anomalies"}},
                    "classes");
  for (const ClassEntry& c : r.classes) {
    const TemperatureStats& s = c.temperature;
    classes.add_row({html_escape(std::string(segment::surface_class_name(c.surface_class))), std::to_string(c.components),
                     num(c.area_m2, 1), num(s.mean_c, 2), num(s.min_c, 2), num(s.p5_c, 2), num(s.p95_c, 2),
                     num(s.max_c, 2), anomaly_links(r, c.anomaly_ids)});
  }
  out += "<h3>By class</h3>\n" + classes.html();
  HtmlTable comps({{"id", true},
                   {"class"},
                   {"area (m²)", true},
                   {"mean", true},
                   {"min", true},
                   {"p5", true},
                   {"p95", true},
                   {"max", true},
                   {"hottest spot (m)", true},
                   {"coldest spot (m)", true},
                   {"anomalies"}},
                  "components");
  for (const ComponentEntry& e : r.components) {
    const segment::SegmentedComponent& c = e.component;
    const segment::TemperatureSummary& t = c.temperature;
    comps.add_row({std::to_string(c.id), html_escape(std::string(segment::surface_class_name(c.surface_class))),
                   num(c.area_m2, 2), num(t.mean_c, 2), num(t.min_c, 2), num(t.p5_c, 2), num(t.p95_c, 2),
                   num(t.max_c, 2), point_text(t.hottest_m), point_text(t.coldest_m), anomaly_links(r, e.anomaly_ids)});
  }
  out += "<h3>Each component</h3>\n<p class=\"note\">" +
         html_escape(printf_string("Largest first; %zu small pieces of class other (under 0.5 m² each) are left out.",
                                   r.clutter_components)) +
         " The hottest and coldest spots are the centres of the component's warmest and coldest 5 cm cells.</p>\n" +
         comps.html();
  for (const std::string& n : r.segment_notes) out += "<p class=\"note\">" + html_escape(n) + "</p>\n";
  return out + "</section>\n";
}

std::string histograms_section(const SessionReport& r) {
  std::string out = "<section class=\"major\" id=\"" + anchor_prefix(r) + "-temperatures\">\n<h2>Temperatures</h2>\n";
  if (r.histograms.empty()) return out + "</section>\n";
  const ReportImage& all = r.histograms.front();
  out += html_figure(all.png, all.title, all.title + ". " + all.caption);
  if (r.histograms.size() > 1) {
    out += "<p>Per class of component, over the same range:</p>\n<div class=\"hist\">\n";
    for (std::size_t i = 1; i < r.histograms.size(); ++i)
      out += html_figure(r.histograms[i].png, r.histograms[i].title, "");
    out += "</div>\n";
  }
  return out + "</section>\n";
}

void translation_row(HtmlTable& t, const std::string& name, const Eigen::Isometry3d& T) {
  const Eigen::Vector3d p = T.translation();
  t.add_row({html_escape(name + " translation"),
             html_escape(num(1000 * p.x(), 1) + ", " + num(1000 * p.y(), 1) + ", " + num(1000 * p.z(), 1) + " mm")});
}

std::string quaternion_text(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return "quaternion x y z w " + num(q.x(), 6) + " " + num(q.y(), 6) + " " + num(q.z(), 6) + " " + num(q.w(), 6);
}

// Roll, pitch, yaw (degrees) of R = Rz(yaw) Ry(pitch) Rx(roll).
std::string rpy_text(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d ypr = R.eulerAngles(2, 1, 0) * kDegPerRad;
  // eulerAngles keeps the first angle in [0, pi]: take the equivalent triple with the smaller angles.
  Eigen::Vector3d alt(ypr[0] - 180.0, 180.0 - ypr[1], ypr[2] - 180.0);
  for (int k = 0; k < 3; ++k) alt[k] = alt[k] > 180.0 ? alt[k] - 360.0 : alt[k] < -180.0 ? alt[k] + 360.0 : alt[k];
  const Eigen::Vector3d& a = ypr.cwiseAbs().sum() <= alt.cwiseAbs().sum() ? ypr : alt;
  return "roll " + num(a[2], 3) + "°, pitch " + num(a[1], 3) + "°, yaw " + num(a[0], 3) + "°";
}

std::string calibration_section(const SessionReport& r) {
  std::string out =
      "<section class=\"major\" id=\"" + anchor_prefix(r) + "-calibration\">\n<h2>Calibration of the rig</h2>\n";
  if (!r.rig) return out + "<p class=\"warning\">" + html_escape(r.rig_error) + "</p>\n</section>\n";
  const rig::RigCalibration& rig = *r.rig;
  const camera::CameraIntrinsics& k = rig.camera.intrinsics;
  const radiometry::RadiometricParameters& rad = rig.camera.radiometry;
  out += "<p>The calibration the model was painted with (the session's <code>rig.yaml</code>).</p>\n";
  HtmlTable cam({{"thermal camera"}, {""}}, "facts");
  cam.add_row({"image", html_escape(printf_string("%d × %d px", k.width_px, k.height_px))});
  cam.add_row({"focal length", html_escape("fx " + num(k.fx_px, 2) + " px, fy " + num(k.fy_px, 2) + " px")});
  cam.add_row({"principal point", html_escape("cx " + num(k.cx_px, 2) + " px, cy " + num(k.cy_px, 2) + " px")});
  cam.add_row({"distortion", html_escape("k1 " + num(k.k1, 4) + ", k2 " + num(k.k2, 4) + ", p1 " + num(k.p1, 5) +
                                         ", p2 " + num(k.p2, 5) + ", k3 " + num(k.k3, 4) + " (OpenCV model)")});
  cam.add_row({"radiometry", html_escape("DN = K · L(T) + B with K " + num(rad.gain_k, 3) + " DN per W/(m² sr), B " +
                                         num(rad.offset_b, 2) + " DN")});
  cam.add_row({"band", html_escape(num(rad.band_min_um, 2) + " to " + num(rad.band_max_um, 2) + " µm" +
                                   (rad.response_wavelengths_um.empty()
                                        ? std::string(", flat response")
                                        : printf_string(", measured response at %zu wavelengths",
                                                        rad.response_wavelengths_um.size())))});
  cam.add_row({"emissivity", html_escape(num(rad.default_emissivity, 3) + " where none is known")});
  if (!rig.camera.serial.empty()) cam.add_row({"serial", html_escape(rig.camera.serial)});
  cam.add_row({"frame time offset", html_escape(num(1000 * rig.camera.fixed_offset_s, 2) + " ms")});
  out += cam.html();
  HtmlTable ext({{"LiDAR and extrinsics"}, {""}}, "facts");
  ext.add_row({"LiDAR", html_escape("Livox " + rig.lidar.model + ", time offset " +
                                    num(1000 * rig.lidar.fixed_offset_s, 2) + " ms")});
  translation_row(ext, "T_cam_lidar", rig.T_cam_lidar);
  // The camera's rotation as its turn away from looking exactly along the LiDAR's x axis: small angles a reader
  // can judge (the rotation itself, into optical axes, is near a gimbal lock in roll/pitch/yaw).
  const Eigen::Matrix3d R_cam_lidar = rig.T_cam_lidar.rotation();
  // p_cam = R p_lidar and R = R0 when the camera looks along x (R0 = optical_from_lidar_rotation): the camera's
  // axes in the LiDAR's frame are R^T, so R^T R0 is the turn that takes the nominal camera to the real one.
  const Eigen::Matrix3d turn = R_cam_lidar.transpose() * rig::optical_from_lidar_rotation();
  ext.add_row({"T_cam_lidar rotation", html_escape("looking along the LiDAR's x axis, turned by " + rpy_text(turn) +
                                                   " (" + quaternion_text(R_cam_lidar) + ")")});
  translation_row(ext, "T_imu_lidar", rig.T_imu_lidar);
  ext.add_row({"T_imu_lidar rotation", html_escape(rpy_text(rig.T_imu_lidar.rotation()) + " (" +
                                                   quaternion_text(rig.T_imu_lidar.rotation()) + ")")});
  out += ext.html();
  out += "<p class=\"note\">T_cam_lidar maps a point from the LiDAR's frame (x forward, y left, z up) into the "
         "camera's (z forward, x right, y down); T_imu_lidar into the IMU's. Roll, pitch and yaw about the fixed "
         "x, y, z axes of the LiDAR.</p>\n";
  const rig::CalibrationProvenance& p = rig.calibration;
  if (p.is_set()) {
    out += "<p>" +
           html_escape(printf_string("Calibration revision %lld", static_cast<long long>(p.revision)) +
                       (p.source.empty() ? "" : ", from " + p.source) +
                       (p.applied_utc.empty() ? "" : ", applied " + p.applied_utc) +
                       (p.applied_by.empty() ? "" : " by " + p.applied_by)) +
           ".</p>\n";
  } else {
    out += "<p class=\"note\">Calibration revision 0: never applied through the daemon (the rig file as installed).</p>\n";
  }
  return out + "</section>\n";
}

std::string run_section(const SessionReport& r) {
  std::string out = "<section class=\"major follows\" id=\"" + anchor_prefix(r) + "-run\">\n<h2>The run</h2>\n";
  const TrajectoryFacts& tr = r.trajectory;
  HtmlTable t({{"trajectory"}, {""}}, "facts");
  if (tr.error.empty()) {
    t.add_row({"poses", std::to_string(tr.poses)});
    t.add_row({"duration", html_escape(duration_text(tr.duration_s))});
    t.add_row({"path length", html_escape(num(tr.path_length_m, 1) + " m" +
                                          (tr.duration_s > 0 ? ", " + num(tr.path_length_m / tr.duration_s, 2) +
                                                                   " m/s on average"
                                                             : ""))});
    t.add_row({"start to end", html_escape(num(tr.start_to_end_m, 2) + " m in a straight line")});
    t.add_row({"largest step", html_escape(num(100 * tr.largest_step_m, 1) + " cm between consecutive poses")});
    t.add_row({"extent", html_escape(num(tr.max_m.x() - tr.min_m.x(), 1) + " × " + num(tr.max_m.y() - tr.min_m.y(), 1) +
                                     " × " + num(tr.max_m.z() - tr.min_m.z(), 1) + " m")});
    const std::size_t segments = r.session.manifest.trajectory_segments;
    t.add_row({"segments",
               html_escape(std::to_string(segments) +
                           (segments > 1 ? ": tracking restarted during the run (the pieces may not line up)"
                                         : ": tracked from start to end without a restart"))});
    double degenerate_s = 0;
    for (const auto& d : tr.degenerate) degenerate_s += d.duration_s();
    t.add_row({"geometry",
               tr.degenerate.empty()
                   ? html_escape("constrained the pose throughout (the LIO never reported degenerate)")
                   : "<span class=\"warning\">" +
                         html_escape("did not constrain the pose for " + duration_text(degenerate_s) + " in " +
                                     std::to_string(tr.degenerate.size()) +
                                     (tr.degenerate.size() == 1 ? " stretch" : " stretches") +
                                     ": the model from there is less certain (below)") +
                         "</span>"});
  } else {
    t.add_row({"trajectory", "<span class=\"warning\">" + html_escape(tr.error) + "</span>"});
  }
  out += t.html();
  if (tr.error.empty() && !tr.degenerate.empty()) {
    // Where the rig could not see its own motion: the poses there are the IMU's prediction along the weak
    // directions, and what was fused from them may sit off by what that prediction drifted.
    HtmlTable d({{"degenerate from (s)", true}, {"for (s)", true}, {"weak directions"}}, "degenerate");
    for (const auto& s : tr.degenerate) {
      const double from_s = double(s.start_ns - tr.first_stamp_ns) * 1e-9;
      d.add_row({num(from_s, 1), num(s.duration_s(), 1) + (s.ended ? "" : " (to the end)"), html_escape(s.detail)});
    }
    out += d.html();
  }
  const StatusFacts& st = r.status;
  if (!st.error.empty()) {
    out += "<p class=\"warning\">" + html_escape(st.error) + "</p>\n";
  } else {
    out += "<p>" +
           html_escape("At the save: LIO " + (st.lio_status.empty() ? "unknown" : st.lio_status) + ", daemon " +
                       (st.state.empty() ? "unknown" : st.state) + ", up " + duration_text(st.uptime_s) + ".") +
           "</p>\n";
    HtmlTable sensors({{"sensor"},
                       {"state"},
                       {"rate (Hz)", true},
                       {"received", true},
                       {"dropped", true},
                       {"malformed", true},
                       {"reconnects", true},
                       {"clock offset (ms)", true},
                       {"drift (ppm)", true},
                       {"residual (ms)", true}},
                      "sensors");
    for (const SensorFacts& s : st.sensors)
      sensors.add_row({html_escape(s.name), html_escape(s.state), num(s.rate_hz, 1), std::to_string(s.received),
                       std::to_string(s.dropped), std::to_string(s.malformed), std::to_string(s.reconnects),
                       num(1000 * s.sync_offset_s, 3), num(s.sync_drift_ppm, 2), num(1000 * s.sync_residual_s, 3)});
    out += sensors.html();
    HtmlTable queues({{"queue between stages"}, {"capacity", true}, {"dropped", true}}, "queues");
    uint64_t dropped = 0;
    for (const QueueFacts& q : st.queues) {
      queues.add_row({html_escape(q.name), std::to_string(q.capacity),
                      q.dropped ? "<strong>" + std::to_string(q.dropped) + "</strong>" : "0"});
      dropped += q.dropped;
    }
    out += queues.html();
    out += "<p class=\"note\">" +
           html_escape(dropped ? printf_string("%llu items were dropped between the daemon's stages: the model may miss "
                                               "a few scans or frames there (it does not shift what it holds).",
                                               static_cast<unsigned long long>(dropped))
                               : std::string("No data was dropped between the daemon's stages.")) +
           " Clock offset, drift and residual are the time synchronisation's last estimates per sensor.</p>\n";
  }
  out += "<p class=\"note\">A session holds no reference trajectory, so this report gives no absolute accuracy; "
         "<code>thermolio-analyze traj</code> measures it against one (ATE, RPE, end drift).</p>\n";
  return out + "</section>\n";
}

}  // namespace

std::string report_html(const ReportDocument& doc) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                    html_escape(doc.title) + "</title>\n<style>" + kReportCss + "</style>\n</head>\n<body>\n";
  out += "<header>\n<h1>" + html_escape(doc.title) + "</h1>\n<p class=\"subtitle\">" +
         html_escape("Written " + util::format_utc(doc.generated_utc_ns).substr(0, 16) + " UTC by thermolio-analyze " +
                     doc.software_version + " (report).") +
         "</p>\n</header>\n";
  for (const std::string& w : doc.warnings) out += "<p class=\"warning\">" + html_escape(w) + "</p>\n";
  std::vector<session::SessionFolder> folders;
  for (std::size_t i = 0; i < doc.sessions.size(); ++i) {
    const SessionReport& r = doc.sessions[i];
    folders.push_back(r.session);
    out += std::string("<section class=\"major") + (i == 0 ? " first" : "") + "\" id=\"" + anchor_prefix(r) +
           "\">\n<h2>" + html_escape("Session " + r.session.name()) + "</h2>\n" + facts_table(r);
    for (const std::string& w : r.warnings) out += "<p class=\"warning\">" + html_escape(w) + "</p>\n";
    if (i == 0) out += how_to_read();
    out += "</section>\n";
    out += views_section(r) + anomalies_section(r) + components_section(r) + histograms_section(r) +
           calibration_section(r) + run_section(r);
  }
  out += epochs_section(folders, doc.epochs);
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace thermolio::analyze::report
