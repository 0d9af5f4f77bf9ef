#include "clients/analyze/epochs/EpochsOutputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <span>
#include <stdexcept>

#include "common/mapio/CloudWriter.hpp"
#include "common/render/Renderer.hpp"

namespace thermolio::analyze::epochs {

namespace {

nlohmann::json summary_json(const ValueSummary& v) {
  return {{"cells", v.count}, {"mean_c", v.mean},  {"median_c", v.median},
          {"rms_c", v.rms},   {"std_c", v.stddev}, {"min_c", v.min},
          {"max_c", v.max},   {"p5_c", v.p5},      {"p95_c", v.p95}};
}

nlohmann::json matrix_json(const Eigen::Isometry3d& T) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  return rows;
}

// A cell as a voxel record for the cloud writers and the renderer: its position, `value_c` as the
// temperature.
fusion::VoxelRecord cell_record(const EpochCells& cells, std::size_t cell, float value_c,
                                uint32_t observations) {
  fusion::VoxelRecord r;
  r.position_m = cells.position_m[cell];
  r.temperature_c = r.temperature_min_c = r.temperature_max_c = value_c;
  r.observations = observations;
  r.weight_sum = static_cast<float>(observations);
  r.voxel_size_m = static_cast<float>(cells.cell_size_m);
  return r;
}

std::string pair_stem(const std::vector<Epoch>& epoch_list, const PairComparison& p) {
  return "delta_" + epoch_list[p.earlier].name + "_" + epoch_list[p.later].name;
}

// The symmetric colour range of a dT map: the larger of |1st| and |99th percentile|, to 0.1 degC up, at least
// 0.5 degC, so that no change is white and the sign reads from the hue.
mapio::TemperatureRange symmetric_range(std::span<const fusion::VoxelRecord> records) {
  const mapio::TemperatureRange r = mapio::robust_range(records, 1, 99);
  const double half = std::max(0.5, std::ceil(10 * std::max(std::abs(r.min_c), std::abs(r.max_c))) / 10);
  return {-half, half};
}

void write_cells_csv(const std::string& path, const EpochCells& cells, const std::vector<Epoch>& epoch_list) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << "x_m,y_m,z_m,class";
  for (const Epoch& e : epoch_list) out << "," << e.name << "_c";
  out << "\n";
  std::string line;
  char buf[64];
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const Eigen::Vector3f& p = cells.position_m[c];
    std::snprintf(buf, sizeof buf, "%.4f,%.4f,%.4f,", p.x(), p.y(), p.z());
    line = buf;
    line += cells.surface_class[c] ? std::string(segment::surface_class_name(*cells.surface_class[c])) : "-";
    for (std::size_t e = 0; e < cells.epochs; ++e) {
      if (cells.seen(c, e)) {
        std::snprintf(buf, sizeof buf, ",%.3f", cells.temperature(c, e));
        line += buf;
      } else {
        line += ",nan";
      }
    }
    line += '\n';
    out.write(line.data(), static_cast<std::streamsize>(line.size()));
  }
  out.flush();
  if (!out) throw std::runtime_error(path + ": write failed");
}

nlohmann::json pair_json(const EpochsResult& r, const PairComparison& p) {
  const Epoch &a = r.epoch_list[p.earlier], &b = r.epoch_list[p.later];
  nlohmann::json j{{"earlier", a.name},
                   {"later", b.name},
                   {"consecutive", is_consecutive(p)},
                   {"hours_apart", b.mid_h - a.mid_h},
                   {"cells", p.cells.size()},
                   {"delta_c", summary_json(p.all.delta_c)},
                   {"earlier_mean_c", p.all.earlier_mean_c},
                   {"later_mean_c", p.all.later_mean_c},
                   {"classes", nlohmann::json::object()}};
  for (const ClassDelta& c : p.classes)
    j["classes"][std::string(class_label(c.surface_class))] = {{"delta_c", summary_json(c.delta_c)},
                                                               {"earlier_mean_c", c.earlier_mean_c},
                                                               {"later_mean_c", c.later_mean_c}};
  return j;
}

}  // namespace

nlohmann::json epochs_json(const EpochsRequest& request, const EpochsResult& r) {
  nlohmann::json sessions = nlohmann::json::array();
  for (const Epoch& e : r.epoch_list) {
    const session::SessionManifest& m = e.session->manifest;
    sessions.push_back({{"name", e.name},
                        {"folder", e.session->dir.string()},
                        {"session_id", m.session_id},
                        {"device_id", m.device_id},
                        {"start_ns", m.start_ns},
                        {"end_ns", m.end_ns},
                        {"mid_ns", e.mid_ns},
                        {"time_of_day_start_h", e.start_h},
                        {"time_of_day_mid_h", e.mid_h},
                        {"time_of_day_end_h", e.end_h},
                        {"voxels", e.voxels},
                        {"cells", e.cells},
                        {"transform", matrix_json(e.T_reference_epoch)},
                        {"transform_source", e.transform_source}});
  }
  nlohmann::json pairs = nlohmann::json::array();
  for (const PairComparison& p : r.pairs) pairs.push_back(pair_json(r, p));
  nlohmann::json curves = nlohmann::json::object();
  for (const ClassCurve& c : r.curves.curves) {
    nlohmann::json per_epoch = nlohmann::json::array();
    for (std::size_t e = 0; e < r.epoch_list.size(); ++e) {
      const ValueSummary& v = c.temperature_c[e];
      per_epoch.push_back({{"session", r.epoch_list[e].name},
                           {"time_of_day_h", r.epoch_list[e].mid_h},
                           {"cells", v.count},
                           {"mean_c", v.mean},
                           {"min_c", v.min},
                           {"max_c", v.max},
                           {"p5_c", v.p5},
                           {"p95_c", v.p95},
                           {"std_c", v.stddev}});
    }
    curves[std::string(class_label(c.surface_class))] = per_epoch;
  }
  return {{"reference", r.epoch_list[r.reference].name},
          {"cell_size_m", r.cells.cell_size_m},
          {"min_cell_fill", request.config.min_cell_fill},
          {"min_class_cells", request.config.min_class_cells},
          {"segmented", r.segmented},
          {"segmented_session",
           r.segmented ? nlohmann::json(r.epoch_list[r.segmented_epoch].name) : nlohmann::json()},
          {"segmentation_notes", r.segmentation_notes},
          {"sessions", sessions},
          {"cells", r.cells.size()},
          {"cells_in_every_epoch", r.curves.cells},
          {"pairs", pairs},
          {"curves", {{"common_to_all", r.curves.common_to_all}, {"classes", curves}}},
          {"outputs", nlohmann::json::object()},
          {"warnings", r.warnings}};
}

EpochsOutputs write_epochs_outputs(const EpochsResult& r, const EpochsOutputConfig& config,
                                   const std::filesystem::path& out_dir, nlohmann::json& report) {
  const EpochCells& cells = r.cells;
  EpochsOutputs written;
  const auto attempt = [&written](const auto& write) {
    try {
      write();
    } catch (const std::exception& err) {
      written.errors.push_back(err.what());
    }
  };
  nlohmann::json& outputs = report["outputs"];
  for (std::size_t e = 0; e < r.epoch_list.size(); ++e) {
    std::vector<fusion::VoxelRecord> records;
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (cells.seen(c, e))
        records.push_back(cell_record(cells, c, cells.temperature(c, e), cells.voxels[c * cells.epochs + e]));
    const std::string file = "epoch_" + r.epoch_list[e].name + ".ply";
    attempt([&] {
      mapio::write_cloud((out_dir / file).string(), records);
      outputs["epoch_clouds"][r.epoch_list[e].name] = file;
    });
  }
  for (std::size_t k = 0; k < r.pairs.size(); ++k) {
    const PairComparison& p = r.pairs[k];
    if (!is_consecutive(p)) continue;
    nlohmann::json& j = report["pairs"][k];
    std::vector<fusion::VoxelRecord> records;
    records.reserve(p.cells.size());
    for (std::size_t i = 0; i < p.cells.size(); ++i)
      records.push_back(cell_record(cells, p.cells[i], p.delta_c[i], 1));
    const std::string stem = pair_stem(r.epoch_list, p);
    attempt([&] {
      mapio::write_cloud((out_dir / (stem + ".ply")).string(), records);
      j["delta_cloud"] = stem + ".ply";
    });
    const Epoch &a = r.epoch_list[p.earlier], &b = r.epoch_list[p.later];
    render::RenderConfig view = config.render;
    view.range = symmetric_range(records);
    view.title = (config.render.title.empty() ? "" : config.render.title + " \u2013 ") + "\u0394T " + b.name +
                 " \u2212 " + a.name + " (" + clock_of(b.start_h) + " \u2212 " + clock_of(a.start_h) + ")";
    attempt([&] {
      render::render_png(records, view, (out_dir / (stem + ".png")).string());
      j["delta_png"] = stem + ".png";
      j["delta_png_range_c"] = {view.range->min_c, view.range->max_c};
      written.delta_maps.push_back({k, out_dir / (stem + ".png"), *view.range});
    });
  }
  attempt([&] {
    write_cells_csv((out_dir / "cells.csv").string(), cells, r.epoch_list);
    outputs["cells"] = "cells.csv";
  });
  std::vector<std::string> names;
  std::vector<double> times;
  for (const Epoch& e : r.epoch_list) {
    names.push_back(e.name);
    times.push_back(e.mid_h);
  }
  attempt([&] {
    write_curves_plot((out_dir / "curves.png").string(), {&r.curves, names, times, cells.cell_size_m},
                      config.curves);
    outputs["curves_png"] = "curves.png";
    written.curves_png = out_dir / "curves.png";
  });
  return written;
}

}  // namespace thermolio::analyze::epochs
