#include "clients/analyze/epochs/EpochsAnalysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "clients/analyze/epochs/TransformFile.hpp"
#include "clients/analyze/segment/SurfaceSegmenter.hpp"
#include "clients/analyze/session/SessionInputs.hpp"

namespace thermolio::analyze::epochs {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The sessions as epochs, ordered by their local time of day at the start (then by the UTC start).
std::vector<Epoch> order_epochs(std::span<const session::SessionFolder> sessions) {
  std::vector<Epoch> out;
  for (const session::SessionFolder& s : sessions) {
    const session::SessionManifest& m = s.manifest;
    if (!m.has_data_span())
      throw EpochInputError(s.dir.string() +
                            ": session.json has no data span (start_ns, end_ns), so no time of day");
    Epoch e;
    e.session = &s;
    e.name = s.name();
    e.start_h = session::local_time_of_day_h(m.start_ns, m.utc_offset_h);
    e.end_h = session::local_time_of_day_h(m.end_ns, m.utc_offset_h);
    e.mid_ns = m.start_ns + (m.end_ns - m.start_ns) / 2;
    e.mid_h = session::local_time_of_day_h(e.mid_ns, m.utc_offset_h);
    out.push_back(e);
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t j = i + 1; j < out.size(); ++j)
      if (out[i].name == out[j].name)
        throw EpochInputError("two sessions are named " + out[i].name + " (" + out[i].session->dir.string() +
                              ", " + out[j].session->dir.string() +
                              "): --transform and --reference could not tell them apart");
  std::stable_sort(out.begin(), out.end(), [](const Epoch& a, const Epoch& b) {
    if (a.start_h != b.start_h) return a.start_h < b.start_h;
    return a.session->manifest.start_ns < b.session->manifest.start_ns;
  });
  return out;
}

std::string names_of(const std::vector<Epoch>& epoch_list) {
  std::string names;
  for (const Epoch& e : epoch_list) names += (names.empty() ? "" : ", ") + e.name;
  return names;
}

std::size_t find_epoch(const std::vector<Epoch>& epoch_list, const std::string& name,
                       const std::string& option) {
  for (std::size_t i = 0; i < epoch_list.size(); ++i)
    if (epoch_list[i].name == name) return i;
  throw EpochInputError(option + ": no session named '" + name + "' among the sessions given (" +
                        names_of(epoch_list) + ")");
}

// --transform NAME=FILE for each session not in the reference's frame.
void apply_transforms(std::vector<Epoch>& epoch_list, std::size_t reference,
                      const std::vector<std::string>& args) {
  for (Epoch& e : epoch_list) e.transform_source = "assumed";
  epoch_list[reference].transform_source = "reference";
  for (const std::string& arg : args) {
    const std::size_t eq = arg.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
      throw EpochInputError("--transform " + arg + ": want NAME=FILE.json (NAME a session's folder name)");
    const std::string name = arg.substr(0, eq), file = arg.substr(eq + 1);
    const std::size_t i = find_epoch(epoch_list, name, "--transform " + arg);
    if (i == reference)
      throw EpochInputError("--transform " + arg + ": " + name +
                            " is the reference: its frame is the one the others "
                            "are taken into");
    if (epoch_list[i].transform_source != "assumed")
      throw EpochInputError("--transform " + arg + ": a second transform for " + name);
    try {
      epoch_list[i].T_reference_epoch = read_transform_file(file);
    } catch (const TransformFileError& e) {
      throw EpochInputError("--transform " + name + ": " + e.what());
    }
    epoch_list[i].transform_source = file;
  }
}

// The grid: the reference's map first, then the others', one map in memory at a time; the segmented session's
// voxels carry their classes into the cells.
void fill_cells(const EpochsRequest& o, EpochsResult& r, const EpochsProgressFn& progress) {
  EpochGrid grid(r.epoch_list.size(), o.config.cell_size_m);
  std::vector<std::size_t> load_order{r.reference};
  for (std::size_t i = 0; i < r.epoch_list.size(); ++i)
    if (i != r.reference) load_order.push_back(i);
  for (const std::size_t i : load_order) {
    Epoch& e = r.epoch_list[i];
    const auto t_load = std::chrono::steady_clock::now();
    const std::vector<fusion::VoxelRecord> voxels = load_session_voxels(*e.session);
    r.load_s += seconds_since(t_load);
    if (voxels.empty()) throw EpochInputError(e.session->dir.string() + ": the map holds no voxels");
    e.voxels = voxels.size();
    const bool segment_this = i == r.segmented_epoch && !o.no_segment;
    if (progress)
      progress(e.name + " (" + clock_of(e.start_h) + "): " + std::to_string(voxels.size()) + " voxels" +
               (segment_this ? "; segmenting" : ""));
    std::vector<segment::SurfaceClass> classes;
    if (segment_this) {
      const auto t_segment = std::chrono::steady_clock::now();
      try {
        const segment::Segmentation s = segment::SurfaceSegmenter(o.segment).segment(voxels);
        classes.resize(voxels.size());
        for (std::size_t v = 0; v < voxels.size(); ++v) classes[v] = s.class_of_voxel(v);
        r.segmentation_notes = s.notes;
        r.segmented = true;
      } catch (const std::invalid_argument& err) {
        throw EpochInputError(std::string("--set segment.*: ") + err.what());
      }
      r.segment_s = seconds_since(t_segment);
    }
    grid.add(i, voxels, e.T_reference_epoch, classes);
  }
  r.cells = grid.cells(o.config.min_cell_fill);
  for (std::size_t c = 0; c < r.cells.size(); ++c)
    for (std::size_t e = 0; e < r.cells.epochs; ++e) r.epoch_list[e].cells += r.cells.seen(c, e) ? 1 : 0;
}

// Every pair and the curves. Throws EpochInputError when consecutive epochs share no cell.
void compare_epochs(const EpochsRequest& o, EpochsResult& r) {
  const auto min_class_cells = static_cast<std::size_t>(o.config.min_class_cells);
  const std::vector<Epoch>& list = r.epoch_list;
  for (std::size_t a = 0; a < list.size(); ++a)
    for (std::size_t b = a + 1; b < list.size(); ++b) {
      r.pairs.push_back(compare_pair(r.cells, a, b, min_class_cells));
      if (!is_consecutive(r.pairs.back()) || !r.pairs.back().cells.empty()) continue;
      std::string hint =
          "a session in another frame needs --transform NAME=FILE (thermolio-analyze align --json)";
      for (const std::size_t i : {a, b})
        if (i != r.reference && list[i].transform_source != "assumed")
          hint = "check " + list[i].name + "'s --transform " + list[i].transform_source;
      char cell[32];
      std::snprintf(cell, sizeof cell, "%.3f m", r.cells.cell_size_m);
      throw EpochInputError("sessions " + list[a].session->dir.string() + " (" + clock_of(list[a].start_h) +
                            ") and " + list[b].session->dir.string() + " (" + clock_of(list[b].start_h) +
                            ") share no cell of " + cell + ": they do not overlap in the reference frame (" +
                            list[r.reference].name + "'s); " + hint);
    }
  r.curves = class_curves(r.cells, min_class_cells);
  if (!r.curves.common_to_all)
    r.warnings.push_back("no cell is seen in every epoch: the curves are over each epoch's own cells");
}

}  // namespace

std::string clock_of(double time_of_day_h) {
  const long minutes = std::lround(time_of_day_h * 60.0);
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02ld:%02ld", (minutes / 60) % 24, minutes % 60);
  return buf;
}

EpochsResult analyse_epochs(std::span<const session::SessionFolder> sessions, const EpochsRequest& request,
                            const EpochsProgressFn& progress) {
  if (sessions.size() < 2)
    throw EpochInputError("the epochs analysis needs at least two sessions, got " +
                          std::to_string(sessions.size()));
  EpochsResult r;
  r.epoch_list = order_epochs(sessions);
  if (!request.reference.empty())
    r.reference = find_epoch(r.epoch_list, request.reference, "--reference " + request.reference);
  r.segmented_epoch = request.segment_from.empty() ? r.reference
                                                   : find_epoch(r.epoch_list, request.segment_from,
                                                                "--segment-from " + request.segment_from);
  apply_transforms(r.epoch_list, r.reference, request.transforms);
  fill_cells(request, r, progress);
  const auto t_compare = std::chrono::steady_clock::now();
  compare_epochs(request, r);
  r.compare_s = seconds_since(t_compare);
  return r;
}

}  // namespace thermolio::analyze::epochs
