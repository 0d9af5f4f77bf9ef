#include "clients/analyze/report/ReportViews.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "clients/analyze/report/HtmlWriter.hpp"
#include "clients/analyze/report/PlotText.hpp"
#include "common/render/Annotations.hpp"
#include "common/render/Renderer.hpp"
#include "common/session/SessionManifest.hpp"

namespace thermolio::analyze::report {

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
// The perspective views' vertical field of view (the renderer's default).
constexpr double kCropFovDeg = 50.0;
// The ring marking an anomaly: cyan with a dark edge reads on every colour of the iron palette.
const cv::Scalar kRingColour(255, 230, 0), kRingEdge(40, 40, 40);

double wrap_degrees(double deg) {
  deg = std::fmod(deg, 360.0);
  if (deg <= -180.0) deg += 360.0;
  if (deg > 180.0) deg -= 360.0;
  return deg;
}

std::string signed_c(double v) { return (v < 0 ? "\u2212" : "+") + printf_string("%.2f", std::abs(v)) + " \u00b0C"; }

cv::Mat to_mat(render::RenderedImage& img) {
  return cv::Mat(img.height_px, img.width_px, CV_8UC3, img.bgr.data());
}

void write_png(const std::filesystem::path& path, const cv::Mat& img) {
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), img, {cv::IMWRITE_PNG_COMPRESSION, 3});
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path.string() + ": cannot write PNG: " + e.what());
  }
  if (!ok) throw std::runtime_error(path.string() + ": cannot write PNG (folder missing or not writable?)");
}

render::RenderedImage render_or_throw(std::span<const fusion::VoxelRecord> voxels, const render::RenderConfig& c,
                                      const std::filesystem::path& png, render::RenderSummary& summary) {
  try {
    return render::render_image(voxels, c, &summary);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(png.string() + ": " + e.what());
  }
}

// A ring at `centre` and the label beside it on a white plate; labels already placed in `taken` are avoided
// by moving down.
void draw_mark(cv::Mat& img, const PlotText& text, cv::Point2f centre, float radius_px, const std::string& label,
               double font_px, std::vector<cv::Rect>& taken) {
  const cv::Point c(static_cast<int>(std::lround(centre.x)), static_cast<int>(std::lround(centre.y)));
  const int r = std::max(4, static_cast<int>(std::lround(radius_px)));
  const int t = std::max(2, static_cast<int>(std::lround(font_px / 7)));
  cv::circle(img, c, r, kRingEdge, t + 2, cv::LINE_AA);
  cv::circle(img, c, r, kRingColour, t, cv::LINE_AA);
  if (label.empty()) return;
  const TextBox b = text.size(label, font_px, true);
  const int pad = static_cast<int>(std::lround(font_px * 0.25));
  cv::Rect box(c.x + r * 7 / 10, c.y - r * 7 / 10 - b.height_px - 2 * pad, b.width_px + 2 * pad, b.height_px + 2 * pad);
  for (int tries = 0; tries < 8; ++tries) {
    const bool clash = std::any_of(taken.begin(), taken.end(), [&](const cv::Rect& o) { return (o & box).area() > 0; });
    if (!clash) break;
    box.y += box.height + 1;
  }
  taken.push_back(box);
  const cv::Rect inside = box & cv::Rect(0, 0, img.cols, img.rows);
  if (inside.empty()) return;
  cv::rectangle(img, inside, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::rectangle(img, inside, kRingEdge, 1);
  text.draw(img, label, box.x + pad, box.y + pad + b.height_px, font_px, 20, 20, 20, true);
}

bool inside_rect(const Eigen::Vector2f& p, const std::array<int, 4>& r) {
  return p.x() >= r[0] && p.y() >= r[1] && p.x() < r[0] + r[2] && p.y() < r[1] + r[3];
}

// The trajectory position nearest to `p` (the trajectory not empty).
const Eigen::Vector3d& nearest_position(std::span<const Eigen::Vector3d> trajectory_m, const Eigen::Vector3d& p) {
  const Eigen::Vector3d* nearest = &trajectory_m.front();
  for (const Eigen::Vector3d& q : trajectory_m)
    if ((q - p).squaredNorm() < (*nearest - p).squaredNorm()) nearest = &q;
  return *nearest;
}

// The colour range an anomaly's views use: its background +- k x its peak.
mapio::TemperatureRange anomaly_range(const anomaly::Anomaly& a, double peaks) {
  const double half = std::max(1.0, peaks * std::abs(a.peak_delta_temperature_c));
  return {a.background_c - half, a.background_c + half};
}

}  // namespace

double front_azimuth_deg(std::span<const fusion::VoxelRecord> voxels, std::span<const Eigen::Vector3d> trajectory_m) {
  if (voxels.empty() || trajectory_m.empty()) return -90.0;
  // The model's centre: the median of a sample of its positions, per axis (strays do not move it).
  const std::size_t stride = std::max<std::size_t>(1, voxels.size() / 50000);
  std::vector<float> xs, ys;
  for (std::size_t i = 0; i < voxels.size(); i += stride) {
    if (!voxels[i].position_m.allFinite()) continue;
    xs.push_back(voxels[i].position_m.x());
    ys.push_back(voxels[i].position_m.y());
  }
  if (xs.empty()) return -90.0;
  std::nth_element(xs.begin(), xs.begin() + static_cast<std::ptrdiff_t>(xs.size() / 2), xs.end());
  std::nth_element(ys.begin(), ys.begin() + static_cast<std::ptrdiff_t>(ys.size() / 2), ys.end());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& p : trajectory_m) mean += p.head<2>();
  mean /= static_cast<double>(trajectory_m.size());
  const Eigen::Vector2d d = mean - Eigen::Vector2d(xs[xs.size() / 2], ys[ys.size() / 2]);
  if (d.norm() < 0.1) return -90.0;
  return std::round(std::atan2(d.y(), d.x()) / kRadPerDeg);  // whole degrees: the views' captions read better
}

Eigen::Vector3d observer_side_normal(const anomaly::Anomaly& a, std::span<const Eigen::Vector3d> trajectory_m) {
  Eigen::Vector3d n = a.normal.norm() > 1e-9 ? a.normal.normalized() : Eigen::Vector3d::UnitZ();
  if (trajectory_m.empty()) return std::abs(n.z()) > 0.7 && n.z() < 0 ? Eigen::Vector3d(-n) : n;
  return n.dot(nearest_position(trajectory_m, a.centroid_m) - a.centroid_m) < 0 ? Eigen::Vector3d(-n) : n;
}

ModelViews render_model_views(std::span<const fusion::VoxelRecord> voxels, std::span<const AnomalyEntry> anomalies,
                              double front_az_deg, const mapio::TemperatureRange& range,
                              const std::filesystem::path& dir, const std::string& prefix,
                              const ReportViewConfig& config) {
  struct View {
    const char* file;
    const char* title;
    render::RenderConfig::Projection projection;
    double azimuth_deg, elevation_deg;
    const char* caption;
  };
  using P = render::RenderConfig::Projection;
  const View views[] = {
      {"view-front.png", "Front elevation", P::kOrthographic, front_az_deg, 0.0,
       "Orthographic (true scale) elevation facing the surfaces the rig walked past; the scale bar holds everywhere."},
      {"view-side.png", "Side elevation", P::kOrthographic, front_az_deg + 90.0, 0.0,
       "Orthographic elevation at right angles to the front view."},
      {"view-plan.png", "Plan", P::kOrthographic, front_az_deg, 90.0,
       "Orthographic view from above (the axes triad shows x and y)."},
      {"view-perspective.png", "Perspective", P::kPerspective, front_az_deg + 35.0, 30.0,
       "Perspective from the front, above and to the side; the scale bar holds at the centre of the view."},
  };
  ModelViews out;
  const PlotText text;
  for (const View& v : views) {
    render::RenderConfig c;
    c.width_px = config.view_width_px;
    c.height_px = config.view_height_px;
    c.projection = v.projection;
    c.azimuth_deg = wrap_degrees(v.azimuth_deg);
    c.elevation_deg = v.elevation_deg;
    c.colormap = config.colormap;
    c.range = range;
    c.title = v.title;
    const std::filesystem::path png = dir / (prefix + v.file);
    render::RenderSummary summary;
    render::RenderedImage img = render_or_throw(voxels, c, png, summary);
    cv::Mat mat = to_mat(img);
    write_png(png, mat);
    out.views.push_back({png, v.title, v.caption});
    if (v.projection != P::kPerspective || anomalies.empty()) continue;
    // The same view with the anomalies' numbers: the strongest drawn last, on top.
    const double s = config.view_width_px / 1600.0;
    std::vector<cv::Rect> taken;
    std::size_t shown = 0;
    for (auto it = anomalies.rbegin(); it != anomalies.rend(); ++it) {
      const auto p = render::image_point(summary, it->anomaly.centroid_m.cast<float>());
      if (!p || !inside_rect(*p, summary.view_rect)) continue;
      draw_mark(mat, text, {p->x(), p->y()}, static_cast<float>(13 * s), std::to_string(it->id), 19 * s, taken);
      ++shown;
    }
    const std::filesystem::path marked = dir / (prefix + "view-anomalies.png");
    write_png(marked, mat);
    out.overview = ReportImage{
        marked, "Where the anomalies are",
        printf_string("The perspective view with each anomaly's number (as in the table) in a ring at its centre: "
                      "%zu of %zu in view. A ring marks the place also where something nearer hides it.",
                      shown, anomalies.size())};
  }
  return out;
}

void render_anomaly_views(std::span<const fusion::VoxelRecord> voxels, AnomalyEntry& entry,
                          const Eigen::Vector3d& normal, std::span<const Eigen::Vector3d> trajectory_m,
                          const std::filesystem::path& dir, const std::string& prefix, const ReportViewConfig& config) {
  const anomaly::Anomaly& a = entry.anomaly;
  const Eigen::Vector3d c = a.centroid_m;
  const double half = std::max(config.crop_min_half_m, 1.2 * a.length_m);
  const mapio::TemperatureRange range = anomaly_range(a, config.crop_range_peaks);
  entry.view_range = range;
  const std::string kind(anomaly::to_string(a.kind));
  const std::string title = printf_string("Anomaly %zu: ", entry.id) + kind + ", mean \u0394T " +
                            signed_c(a.delta_temperature_c);
  const PlotText text;
  const double s = config.crop_width_px / 1600.0;

  // The window of the model around it (a cube), and the slab of its own surface: a rectangle across the normal,
  // as wide as the image's view is (its first direction is horizontal on a wall).
  const Eigen::Vector3d across1 =
      (std::abs(normal.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX()).cross(normal).normalized();
  const Eigen::Vector3d across2 = normal.cross(across1);
  std::vector<fusion::VoxelRecord> window, slab;
  const double reach = 1.6 * half, slab_reach = 1.4 * half;
  const double slab_aspect = std::max(1.0, 0.85 * config.crop_width_px / config.crop_height_px);
  for (const fusion::VoxelRecord& r : voxels) {
    const Eigen::Vector3d d = r.position_m.cast<double>() - c;
    if (!(d.cwiseAbs().maxCoeff() < reach)) continue;
    window.push_back(r);
    if (std::abs(d.dot(normal)) < config.close_up_slab_m && std::abs(d.dot(across1)) < slab_aspect * slab_reach &&
        std::abs(d.dot(across2)) < slab_reach)
      slab.push_back(r);
  }
  const auto ring_radius = [&](const render::RenderSummary& summary) {
    float u = 0, v = 0, depth = 0;
    if (!summary.camera.project(c.cast<float>(), u, v, depth)) return 0.0f;
    return static_cast<float>((0.5 * std::max(a.length_m, 0.1) + 0.05) * summary.camera.pixels_per_m_at(depth));
  };
  const auto render_marked = [&](const std::vector<fusion::VoxelRecord>& cloud, const render::RenderConfig& rc,
                                 const std::filesystem::path& png) {
    render::RenderSummary summary;
    render::RenderedImage img = render_or_throw(cloud, rc, png, summary);
    cv::Mat mat = to_mat(img);
    std::vector<cv::Rect> taken;
    if (const auto p = render::image_point(summary, c.cast<float>()); p && inside_rect(*p, summary.view_rect))
      draw_mark(mat, text, {p->x(), p->y()}, ring_radius(summary), "", 19 * s, taken);
    write_png(png, mat);
  };

  // Perspective: leaning from the normal towards where the rig stood, and a little from above on a wall.
  Eigen::Vector3d eye_dir = normal;
  if (!trajectory_m.empty()) {
    const Eigen::Vector3d to_rig = nearest_position(trajectory_m, c) - c;
    const Eigen::Vector3d along = to_rig - to_rig.dot(normal) * normal;
    if (along.norm() > 1e-3) eye_dir += 0.6 * along.normalized();
  }
  if (std::abs(normal.z()) < 0.7) eye_dir += 0.35 * Eigen::Vector3d::UnitZ();
  eye_dir.normalize();
  if (!window.empty()) {
    render::RenderConfig rc;
    rc.width_px = config.crop_width_px;
    rc.height_px = config.crop_height_px;
    rc.projection = render::RenderConfig::Projection::kPerspective;
    rc.vertical_fov_deg = kCropFovDeg;
    const double distance = 1.1 * half / std::tan(0.5 * kCropFovDeg * kRadPerDeg);
    rc.eye_m = c + distance * eye_dir;
    rc.target_m = c;
    rc.colormap = config.colormap;
    rc.range = range;
    rc.title = title;
    rc.show_info = false;
    const std::filesystem::path png = dir / printf_string("%sanomaly-%03zu-crop.png", prefix.c_str(), entry.id);
    render_marked(window, rc, png);
    entry.crop = ReportImage{png, "The model around it",
                             printf_string("Around it: the model within %.1f m, in perspective.", reach)};
  }
  if (!slab.empty()) {
    render::RenderConfig rc;
    rc.width_px = config.crop_width_px;
    rc.height_px = config.crop_height_px;
    rc.projection = render::RenderConfig::Projection::kOrthographic;
    rc.eye_m = c + 2.0 * normal;
    rc.target_m = c;
    rc.colormap = config.colormap;
    rc.range = range;
    rc.title = title + " \u2013 close-up";
    rc.show_info = false;
    const std::filesystem::path png = dir / printf_string("%sanomaly-%03zu-close-up.png", prefix.c_str(), entry.id);
    render_marked(slab, rc, png);
    entry.close_up = ReportImage{png, "Close-up of its surface",
                                 printf_string("Its surface seen straight on, true scale (within %.2f m of it).",
                                               config.close_up_slab_m)};
  }
}

void render_frame_crop(AnomalyEntry& entry, const AnomalyFrame& frame, const camera::CameraIntrinsics& intrinsics,
                       double utc_offset_h, const std::filesystem::path& dir, const std::string& prefix,
                       const ReportViewConfig& config) {
  const anomaly::Anomaly& a = entry.anomaly;
  const radiometry::TemperatureImage& image = *frame.image;
  const double tod_h = session::local_time_of_day_h(frame.stamp_ns, utc_offset_h);
  const long tenths = std::lround(tod_h * 36000.0);  // of a second
  const std::string clock = printf_string("%02ld:%02ld:%04.1f", (tenths / 36000) % 24, (tenths / 600) % 60,
                                          static_cast<double>(tenths % 600) / 10.0);
  render::RenderConfig rc;
  rc.width_px = config.crop_width_px;
  rc.height_px = config.crop_height_px;
  rc.colormap = config.colormap;
  rc.range = entry.view_range;
  rc.title = printf_string("Anomaly %zu: camera frame at ", entry.id) + clock;
  rc.show_info = false;
  const render::Layout layout = render::make_layout(rc);
  const render::Viewport& view = layout.view;

  // The part of the frame: as much as the 3D crop shows (1.1 x its half-width each way) at the anomaly's
  // distance, in the view's aspect, inside the frame. Coordinates of pixel edges: pixel i spans [i, i + 1).
  const double focal_px = 0.5 * (intrinsics.fx_px + intrinsics.fy_px);
  const double aspect = static_cast<double>(view.width_px) / view.height_px;
  const double half_m = std::max(config.crop_min_half_m, 1.2 * a.length_m);
  double h = std::max(24.0, 2.2 * half_m * focal_px / frame.view.range_m), w = h * aspect;
  if (w > image.width_px) w = image.width_px, h = w / aspect;
  if (h > image.height_px) h = image.height_px, w = h * aspect;
  const Eigen::Vector2d centre = frame.view.centroid_px + Eigen::Vector2d(0.5, 0.5);
  const double x0 = std::clamp(centre.x() - 0.5 * w, 0.0, image.width_px - w);
  const double y0 = std::clamp(centre.y() - 0.5 * h, 0.0, image.height_px - h);
  const double step = w / view.width_px;  // frame pixels per crop pixel

  cv::Mat mat(rc.height_px, rc.width_px, CV_8UC3, cv::Scalar(255, 255, 255));
  bool above = false, below = false;
  const auto at = [&image](int u, int v) {
    u = std::clamp(u, 0, image.width_px - 1);
    v = std::clamp(v, 0, image.height_px - 1);
    return image.temperature_c[static_cast<std::size_t>(v) * image.width_px + u];
  };
  for (int j = 0; j < view.height_px; ++j) {
    cv::Vec3b* row = mat.ptr<cv::Vec3b>(view.y_px + j) + view.x_px;
    const double fy = y0 + (j + 0.5) * step - 0.5;  // pixel-centre coordinates
    const int v0 = static_cast<int>(std::floor(fy));
    const double ty = fy - v0;
    for (int i = 0; i < view.width_px; ++i) {
      const double fx = x0 + (i + 0.5) * step - 0.5;
      const int u0 = static_cast<int>(std::floor(fx));
      const double tx = fx - u0;
      const double t = (1 - ty) * ((1 - tx) * at(u0, v0) + tx * at(u0 + 1, v0)) +
                       ty * ((1 - tx) * at(u0, v0 + 1) + tx * at(u0 + 1, v0 + 1));
      if (!std::isfinite(t)) {  // a dead or saturated pixel nearby
        row[i] = cv::Vec3b(128, 128, 128);
        continue;
      }
      above |= t > entry.view_range.max_c;
      below |= t < entry.view_range.min_c;
      const std::array<uint8_t, 3> rgb = mapio::colour(config.colormap, mapio::range_fraction(entry.view_range, t));
      row[i] = cv::Vec3b(rgb[2], rgb[1], rgb[0]);
    }
  }
  // The legend of the renderings: the colour bar, a scale bar at the anomaly's distance, the world's axes as
  // this camera saw them (the camera of a ViewCamera looks as the thermal camera's optical frame does).
  render::ViewCamera camera;
  camera.projection = render::RenderConfig::Projection::kPerspective;
  camera.R_cam_world = frame.T_world_cam.rotation().transpose().cast<float>();
  camera.eye_m = frame.T_world_cam.translation().cast<float>();
  camera.target_m = a.centroid_m;
  camera.focal_px = static_cast<float>(focal_px / step);
  render::Legend legend;
  legend.title = rc.title;
  legend.colormap = config.colormap;
  legend.range = entry.view_range;
  legend.above_range = above;
  legend.below_range = below;
  render::draw_annotations(mat, layout, legend, camera);
  const PlotText text;
  std::vector<cv::Rect> taken;
  const cv::Point2f mark(static_cast<float>(view.x_px + (centre.x() - x0) / step),
                         static_cast<float>(view.y_px + (centre.y() - y0) / step));
  const double ring_m = 0.5 * std::max(a.length_m, 0.1) + 0.05;
  draw_mark(mat, text, mark, static_cast<float>(ring_m * focal_px / frame.view.range_m / step), "",
            19 * config.crop_width_px / 1600.0, taken);
  const std::filesystem::path png = dir / printf_string("%sanomaly-%03zu-frame.png", prefix.c_str(), entry.id);
  write_png(png, mat);

  FrameFacts facts;
  facts.stamp_ns = frame.stamp_ns;
  facts.frame_number = frame.frame_number;
  facts.message_index = frame.message_index;
  facts.frame_width_px = image.width_px;
  facts.frame_height_px = image.height_px;
  facts.centroid_px = frame.view.centroid_px;
  facts.crop_px = {x0, y0, w, h};
  facts.range_m = frame.view.range_m;
  facts.incidence_deg = frame.view.incidence_deg;
  facts.weight = frame.view.weight;
  entry.frame_facts = facts;
  entry.frame = ReportImage{
      png, "The camera's best frame of it",
      printf_string("Thermal camera frame %llu at %s local time, %.1f m from it and %.0f\u00b0 off its surface's "
                    "normal (the frame that sees it nearest and most head-on): %.0f \u00d7 %.0f of the frame's "
                    "%d \u00d7 %d pixels, in the colours of the model beside it.",
                    static_cast<unsigned long long>(frame.frame_number), clock.c_str(), frame.view.range_m,
                    frame.view.incidence_deg, w, h, image.width_px, image.height_px)};
}

}  // namespace thermolio::analyze::report
