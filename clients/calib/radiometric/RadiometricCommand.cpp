// thermolio-calib radiometric: the radiometric calibration of paper §3.2a end to end - blackbody set points
// (simulated by thermolio-sim blackbody-bench into a folder, a folder of 16-bit frames with their reference
// temperatures, a recording's raw/thermal frames cut by the blackbody controller's schedule, or a live rig
// recording them through the daemon's calib-capture)
// -> settled mean DN per set point -> DN = K L(T) + B over the nominal band, validated on left-out set points
// -> optionally an effective-band model over the whole working range -> JSON, PNG plots and the rig file.
#include "clients/calib/radiometric/RadiometricCommand.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "clients/calib/command_config/CommandConfig.hpp"
#include "clients/calib/radiometric/ImageFolderInput.hpp"
#include "clients/calib/radiometric/LiveCapture.hpp"
#include "clients/calib/radiometric/RadiometricReport.hpp"
#include "clients/calib/radiometric/RecordingInput.hpp"
#include "clients/calib/radiometric/SetPointList.hpp"
#include "clients/calib/sim_input/SimProgram.hpp"
#include "common/calib/radiometric/BlackbodyMeasurement.hpp"
#include "common/calib/radiometric/CalibrationPlot.hpp"
#include "common/calib/radiometric/EffectiveBandFit.hpp"
#include "common/calib/radiometric/LinearBandFit.hpp"
#include "common/calib/radiometric/TruthComparison.hpp"
#include "common/radiometry/RadiometricModel.hpp"
#include "common/rig/RigCalibration.hpp"

namespace thermolio::calib_cli {
namespace {

struct RadiometricOptions {
  bool sim = false;
  std::uint64_t seed = 1;
  std::string set_points = "30:2:50";
  std::string validate = "32,38,48";
  bool wide_range = false;
  std::string wide_set_points = "-10:5:70";
  std::string wide_validate = "-5,25,55";
  std::string images_dir, references_csv;
  std::string recording_path;       // --recording F.mcap
  bool live = false;                // --live: calib-capture on the rig, then as --recording
  std::string recording_device;     // only this device's raw/thermal
  bool references_relative = false; // schedule windows from the recording's start even with UTC columns
  bool keep_partial_windows = false;
  double capture_duration_s = 0;    // --live: 0 = until the schedule's last window ends
  RigConnectionOptions rig_connection;
  double frame_interval_s = 5.0;
  double dwell_s = 600.0;
  double time_constant_s = 60.0;
  double netd_mk = 35.0;
  double fpn_sigma_dn = 0.0;
  double offset_drift_dn_per_min = 0.0;
  std::string roi;
  std::optional<double> roi_fraction;  // shorthand: radiometric.roi.roi_fraction_of_source
  double source_emissivity = 0.98;
  double ambient_c = 22.0;
  std::vector<double> band_um;                    // shorthand: radiometric.nominal_band_min_um, _max_um
  std::optional<double> settle_window_s;          // shorthand: radiometric.settle.window_s
  std::optional<double> max_drift_mk_per_s;       // shorthand: radiometric.settle.max_drift_mk_per_s
  std::optional<std::size_t> min_settled_frames;  // shorthand: radiometric.settle.min_settled_frames
  double max_error_c = 0.2;
  double wide_max_error_c = 0.15;
  bool json = false;
  std::string out_dir = "calib-out";
  std::string rig_path, write_rig_path, truth_path;
  std::string save_frames_dir;
  bool repeat_first = false;
  std::string work_dir = "calib-work";  // --sim: the simulator's series and truth in WORK/radiometric-sim
  std::string sim_program;
  CommandConfig config;          // --config, --set, --print-default-config, --print-config
  RadiometricSettings settings;  // what they and the shorthands make
};

// Input errors (exit 2) apart from a refused result (exit 3).
struct Refused : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// An output (plot, saved frames) that could not be written (exit 1).
struct OutputFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void write_plot(const std::string& path, const calib::CalibrationPlotInput& input,
                const calib::CalibrationPlotConfig& config) {
  try {
    calib::write_calibration_plot(path, input, config);
  } catch (const std::runtime_error& e) {
    throw OutputFailure(e.what());
  }
}

void progress(const char* format, auto... args) {
  std::fprintf(stderr, format, args...);
  std::fflush(stderr);
}

cv::Rect parse_roi(const std::string& text) {
  int x, y, w, h;
  char c1, c2, c3;
  std::istringstream in(text);
  if (!(in >> x >> c1 >> y >> c2 >> w >> c3 >> h) || c1 != ',' || c2 != ',' || c3 != ',' || !in.eof())
    throw std::invalid_argument("--roi '" + text + "': expected x,y,w,h in pixels");
  return {x, y, w, h};
}

calib::BlackbodyMeasurementConfig measurement_config(const RadiometricOptions& o) {
  calib::BlackbodyMeasurementConfig c = o.settings.measurement;
  if (!o.roi.empty()) c.given_roi_px = parse_roi(o.roi);
  c.validate();
  return c;
}

void report_set_point(const calib::SetPointMeasurement& m) {
  if (m.settled) {
    progress("  %7.2f C%s: %zu frames, settled %.0f s after the first (%zu kept), mean %.2f DN +- %.3f, noise %.1f mK\n",
             m.reference_temperature_c, m.validation ? " (validation)" : "", m.frames, m.settled_after_s,
             m.settled_frames, m.mean_dn, m.standard_error_dn, 1e3 * m.spatial_std_dn / m.dn_per_kelvin);
  } else {
    progress("  %7.2f C: %s\n", m.reference_temperature_c, m.verdict.c_str());
  }
}

// --sim: the set points in the order the bench steps through them. --repeat-first: the first set point once
// more at the end, as a validation point: a camera whose offset drifted during the series reads it off by the
// drift, which the interleaved validation points cannot show (a slow monotonic drift looks like a slightly
// different K).
std::vector<double> bench_sequence(const std::vector<double>& set_points, const RadiometricOptions& o) {
  std::vector<double> sequence = set_points;
  if (o.repeat_first) sequence.push_back(set_points.front());
  return sequence;
}

std::string series_argument(const std::string& name, const std::vector<double>& sequence) {
  std::string text = name + "=";
  for (std::size_t i = 0; i < sequence.size(); ++i) text += (i ? "," : "") + exact_number(sequence[i]);
  return text;
}

// Runs `thermolio-sim blackbody-bench` into `dir`: the nominal series (and the wide one when given) one after
// the other on the same bench, as frames + references.csv per series and the camera's truth in
// truth/rig.yaml.
void run_bench(const RadiometricOptions& o, const std::string& dir, const std::vector<double>& nominal,
               const std::vector<double>& wide) {
  std::vector<std::string> args{"blackbody-bench",
                                "--out",
                                dir,
                                "--seed",
                                std::to_string(o.seed),
                                "--netd-mk",
                                exact_number(o.netd_mk),
                                "--fpn-sigma-dn",
                                exact_number(o.fpn_sigma_dn),
                                "--offset-drift-dn-per-min",
                                exact_number(o.offset_drift_dn_per_min),
                                "--source-emissivity",
                                exact_number(o.source_emissivity),
                                "--ambient-c",
                                exact_number(o.ambient_c),
                                "--time-constant-s",
                                exact_number(o.time_constant_s),
                                "--dwell-s",
                                exact_number(o.dwell_s),
                                "--frame-interval-s",
                                exact_number(o.frame_interval_s),
                                "--series",
                                series_argument("nominal", bench_sequence(nominal, o))};
  if (!wide.empty()) {
    args.push_back("--series");
    args.push_back(series_argument("wide", bench_sequence(wide, o)));
  }
  run_sim_program(find_sim_program(o.sim_program), args);
}

// --save-frames DIR: the nominal series' frames and references.csv (the --images input) copied there.
void save_frames(const std::string& series_dir, const std::string& save_dir) {
  std::error_code ec;
  std::filesystem::create_directories(save_dir, ec);
  if (ec) throw OutputFailure("--save-frames " + save_dir + ": " + ec.message());
  std::filesystem::copy(
      series_dir, save_dir,
      std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing, ec);
  if (ec) throw OutputFailure("--save-frames " + save_dir + ": " + ec.message());
}

calib::BlackbodyMeasurementResult measure_images(const RadiometricOptions& o, const std::string& images_dir,
                                                 const std::string& references_csv,
                                                 const std::vector<double>& validation,
                                                 const calib::BlackbodySource& source) {
  const auto set_points = read_references(references_csv, o.frame_interval_s);
  calib::BlackbodyMeasurement measurement(measurement_config(o));
  std::vector<double> seen;
  for (const ImageSetPoint& s : set_points) {
    // A temperature listed again later (a repeat of an earlier set point) validates rather than fits.
    const bool repeat = contains_temperature(seen, s.reference_temperature_c);
    seen.push_back(s.reference_temperature_c);
    progress("thermolio-calib radiometric: set point %.2f C: reading %zu frames\n", s.reference_temperature_c,
             s.entries.size());
    measurement.add(
        load_set_point(images_dir, s, repeat || contains_temperature(validation, s.reference_temperature_c)));
  }
  return measurement.finish(source);
}

// --recording / --live: the recording's raw/thermal frames cut into set points by the schedule.
calib::BlackbodyMeasurementResult measure_recording(const RadiometricOptions& o, const std::string& path,
                                                    const std::vector<ScheduleWindow>& schedule,
                                                    const std::vector<double>& validation,
                                                    const calib::BlackbodySource& source, nlohmann::json& input) {
  calib::BlackbodyMeasurement measurement(measurement_config(o));
  RecordingInputConfig config;
  config.device_id = o.recording_device;
  config.bin_s = o.frame_interval_s;
  config.relative = o.references_relative;
  config.keep_partial_windows = o.keep_partial_windows;
  std::vector<double> seen;
  progress("thermolio-calib radiometric: reading %s (%zu set points in the schedule, frames averaged over %.2f s)\n",
           path.c_str(), schedule.size(), o.frame_interval_s);
  const RecordingInputSummary summary =
      read_recording_set_points(path, schedule, config, [&](calib::SetPointCapture c, const ScheduleWindow& w) {
        // A temperature listed again later (a repeat of an earlier set point) validates rather than fits.
        const bool repeat = contains_temperature(seen, w.temperature_c);
        seen.push_back(w.temperature_c);
        c.validation = repeat || contains_temperature(validation, w.temperature_c);
        progress("thermolio-calib radiometric: set point %.2f C (%.1f .. %.1f s): %zu mean frames\n", w.temperature_c,
                 w.start_s, w.end_s, c.frames.size());
        measurement.add(std::move(c));
      });
  nlohmann::json windows = nlohmann::json::array();
  for (std::size_t k = 0; k < summary.windows.size(); ++k) {
    const auto& w = summary.windows[k];
    windows.push_back({{"temperature_c", w.temperature_c}, {"start_s", schedule[k].start_s},
                       {"end_s", schedule[k].end_s}, {"frames", w.frames}, {"mean_frames", w.bins}});
    windows.back()["partial"] = w.partial;
    if (w.frames == 0) {
      progress("thermolio-calib radiometric: set point %.2f C (%.1f .. %.1f s): no frame in the recording, skipped\n",
               w.temperature_c, schedule[k].start_s, schedule[k].end_s);
    } else if (w.partial && !o.keep_partial_windows) {
      progress("thermolio-calib radiometric: set point %.2f C (%.1f .. %.1f s): the recording covers it only in part "
               "(%zu frames), skipped (--keep-partial-windows to use it)\n",
               w.temperature_c, schedule[k].start_s, schedule[k].end_s, w.frames);
    }
  }
  if (!summary.truncated.empty())
    progress("thermolio-calib radiometric: warning: %s ends early: %s\n", path.c_str(), summary.truncated.c_str());
  if (summary.malformed > 0)
    progress("thermolio-calib radiometric: warning: %zu malformed raw/thermal messages skipped\n", summary.malformed);
  input = {{"file", path},
           {"thermal_messages", summary.thermal_messages},
           {"frames_used", summary.frames_used},
           {"malformed", summary.malformed},
           {"first_stamp_ns", summary.first_stamp_ns},
           {"last_stamp_ns", summary.last_stamp_ns},
           {"schedule_origin_ns", summary.origin_ns},
           {"schedule_clock", summary.absolute ? "utc" : "relative"},
           {"bin_s", o.frame_interval_s},
           {"windows", windows}};
  if (!summary.truncated.empty()) input["truncated"] = summary.truncated;
  return measurement.finish(source);
}

// --live without --duration-s: from now until the schedule's last window ends (the daemon takes at most 600 s).
double live_capture_duration_s(const RadiometricOptions& o, const std::vector<ScheduleWindow>& schedule) {
  if (o.capture_duration_s > 0) return o.capture_duration_s;
  if (!schedule.back().end_utc_ns || o.references_relative)
    throw std::invalid_argument("--live: the schedule has no UTC columns: say how long to capture (--duration-s)");
  const auto now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                          std::chrono::system_clock::now().time_since_epoch()).count();
  const double left_s = double(*schedule.back().end_utc_ns - now_ns) * 1e-9;
  if (left_s <= 1.0) throw std::invalid_argument("--live: the schedule's last set point has ended already");
  if (left_s > 600.0) {
    progress("thermolio-calib radiometric: warning: the schedule runs %.0f s more; the daemon captures at most 600 s\n",
             left_s);
    return 600.0;
  }
  return left_s + 0.5;
}

void require_settled(const calib::BlackbodyMeasurementResult& r) {
  for (const auto& m : r.set_points) report_set_point(m);
  progress("  ROI: %d px = %.1f %% of the %d px source (%s)\n", r.roi.roi_pixels, 100.0 * r.roi.roi_fraction_of_source,
           r.roi.source_pixels, r.roi.located ? "located" : "given");
  if (!r.all_settled) throw Refused(r.verdict);
}

std::pair<double, double> range_of(const std::vector<calib::CalibrationSample>& samples) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& s : samples) lo = std::min(lo, s.temperature_c), hi = std::max(hi, s.temperature_c);
  return {lo, hi};
}

std::pair<double, double> fitted_range(const std::vector<calib::CalibrationSample>& samples) {
  std::vector<calib::CalibrationSample> fit;
  for (const auto& s : samples)
    if (!s.validation) fit.push_back(s);
  return range_of(fit);
}

int run_radiometric(const RadiometricOptions& o) {
  nlohmann::json report{{"procedure", "radiometric"}};
  std::optional<rig::RigCalibration> rig;
  std::function<double(double)> truth_dn;
  const std::string bench_dir = (std::filesystem::path(o.work_dir) / "radiometric-sim").string();
  std::vector<double> sim_set_points, wide_points, wide_validation;
  calib::BlackbodySource source{o.source_emissivity, o.ambient_c};
  std::vector<double> validation;
  std::vector<ScheduleWindow> schedule;
  std::string recording_path = o.recording_path;
  // Input: everything that can be wrong with the command line or the files.
  try {
    if (int(o.sim) + int(!o.images_dir.empty()) + int(!o.recording_path.empty()) + int(o.live) != 1)
      throw std::invalid_argument("give one of --sim, --images DIR, --recording F.mcap or --live (with --references CSV)");
    if (!o.images_dir.empty() && o.references_csv.empty())
      throw std::invalid_argument("--images needs --references CSV (file,temperature_c[,time_s])");
    if ((!o.recording_path.empty() || o.live) && o.references_csv.empty())
      throw std::invalid_argument(std::string(o.live ? "--live" : "--recording") +
                                  " needs --references SCHEDULE.csv (start_s,end_s,temperature_c[,start_utc_ns,end_utc_ns])");
    if (!o.recording_path.empty() || o.live) schedule = read_schedule(o.references_csv);
    source.validate();
    validation = parse_set_points(o.validate, "--validate");
    measurement_config(o);
    if (o.sim) {
      sim_set_points = parse_set_points(o.set_points, "--set-points");
      for (double v : validation)
        if (!contains_temperature(sim_set_points, v))
          throw std::invalid_argument("--validate " + std::to_string(v) + " is not one of --set-points");
      if (o.wide_range) {
        wide_points = parse_set_points(o.wide_set_points, "--wide-set-points");
        wide_validation = parse_set_points(o.wide_validate, "--wide-validate");
      }
      progress("thermolio-calib radiometric: simulated blackbody, %zu set points, %.0f s dwell, tau %.0f s\n",
               sim_set_points.size(), o.dwell_s, o.time_constant_s);
      run_bench(o, bench_dir, sim_set_points, wide_points);
    }
    // --sim: the simulator's rig, its camera's truth, unless a rig or a truth rig was given.
    const std::string sim_truth_rig = (std::filesystem::path(bench_dir) / "truth" / "rig.yaml").string();
    if (!o.rig_path.empty()) {
      rig = rig::RigCalibration::load_file(o.rig_path);
    } else if (o.sim) {
      rig = rig::RigCalibration::load_file(sim_truth_rig);
    } else if (!o.live) {
      throw std::invalid_argument("--rig RIG.yaml is required with --images and --recording (the rig the result is "
                                  "written into)");
    }
    const std::string truth_path = !o.truth_path.empty() ? o.truth_path
                                   : o.sim               ? sim_truth_rig
                                                         : std::string();
    if (!truth_path.empty()) {
      const auto truth = std::make_shared<radiometry::RadiometricModel>(
          rig::RigCalibration::load_file(truth_path).camera.radiometry);
      truth_dn = [truth](double t) { return truth->dn_from_temperature_c(t); };
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-calib radiometric: %s\n", e.what());
    return kExitBadInput;
  }
  if (o.live) {
    // The rig records the series (calib-capture); without --rig the rig in force there is the one to start from.
    try {
      const double duration_s = live_capture_duration_s(o, schedule);
      progress("thermolio-calib radiometric: asking the rig to record %.1f s of the blackbody series\n", duration_s);
      const LiveCaptureResult captured = capture_on_rig(o.rig_connection, duration_s);
      if (!rig) rig = rig::RigCalibration::from_yaml(captured.rig_yaml, captured.device_id + " calib-show");
      recording_path = captured.file;
      report["capture"] = captured.status;
      report["device_id"] = captured.device_id;
      if (!std::filesystem::exists(recording_path))
        throw std::invalid_argument("the rig recorded " + recording_path +
                                    ", which is not readable here (--live needs the daemon's output folder on this "
                                    "machine)");
    } catch (const RigUnreachable& e) {
      std::fprintf(stderr, "thermolio-calib radiometric: %s\n", e.what());
      return kExitBadInput;
    } catch (const LiveCaptureFailed& e) {
      std::fprintf(stderr, "thermolio-calib radiometric: %s\n", e.what());
      if (o.json) std::cout << nlohmann::json{{"procedure", "radiometric"}, {"refused", true}, {"verdict", e.what()}}.dump(2) << std::endl;
      return kExitRefused;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "thermolio-calib radiometric: %s\n", e.what());
      return kExitBadInput;
    }
  }

  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "thermolio-calib radiometric: --out %s: %s\n", o.out_dir.c_str(), ec.message().c_str());
    return kExitOutputError;
  }
  report["input"] = o.sim ? "sim" : o.live ? "live" : !o.recording_path.empty() ? "recording" : "images";
  report["source"] = {{"emissivity", source.emissivity}, {"ambient_temperature_c", source.ambient_temperature_c}};
  radiometry::RadiometricParameters template_parameters = rig->camera.radiometry;
  template_parameters.band_min_um = o.settings.measurement.nominal_band_min_um;
  template_parameters.band_max_um = o.settings.measurement.nominal_band_max_um;
  std::optional<radiometry::RadiometricParameters> chosen;
  std::string verdict = "ok";
  int code = kExitOk;
  try {
    // 1. The set points of the nominal fit (the paper's 30..50 C).
    calib::BlackbodyMeasurementResult measured;
    try {
      if (o.sim) {
        const std::filesystem::path nominal = std::filesystem::path(bench_dir) / "nominal";
        measured =
            measure_images(o, nominal.string(), (nominal / "references.csv").string(), validation, source);
        if (!o.save_frames_dir.empty()) save_frames(nominal.string(), o.save_frames_dir);
      } else if (!recording_path.empty()) {
        nlohmann::json input;
        measured = measure_recording(o, recording_path, schedule, validation, source, input);
        report["recording"] = input;
      } else {
        measured = measure_images(o, o.images_dir, o.references_csv, validation, source);
      }
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "thermolio-calib radiometric: %s\n", e.what());
      return kExitBadInput;
    }
    report["measurement"] = to_json(measured);
    require_settled(measured);
    const auto samples = measured.samples();
    calib::LinearBandFit linear;
    try {
      linear = calib::fit_linear_band(samples, source, template_parameters);
    } catch (const std::invalid_argument& e) {
      throw Refused(std::string("the K/B fit failed: ") + e.what());
    }
    if (linear.evaluation.validation_count == 0)
      progress("%s", "thermolio-calib radiometric: warning: no validation set point (none of --validate was measured)\n");
    const auto [fit_lo, fit_hi] = fitted_range(samples);
    report.update(parameters_json(linear.parameters));
    report.update(to_json(linear.evaluation));
    progress("thermolio-calib radiometric: band %.2f-%.2f um: K %.4f, B %.2f; max |dT| %.4f C validation, %.4f C fit\n",
             linear.parameters.band_min_um, linear.parameters.band_max_um, linear.parameters.gain_k,
             linear.parameters.offset_b, linear.evaluation.max_abs_error_validation_c, linear.evaluation.max_abs_error_fit_c);
    calib::CalibrationPlotInput band_plot{"Radiometric calibration over " + std::to_string(static_cast<int>(fit_lo)) +
                                              ".." + std::to_string(static_cast<int>(fit_hi)) + " C (nominal band)",
                                          linear.parameters, linear.evaluation, {}, "set points outside the fitted range", {}};
    if (truth_dn) {
      const auto c = calib::compare_with_truth(linear.parameters, truth_dn, fit_lo, fit_hi, 0.5, "model vs truth");
      report["truth"] = to_json(c);
      band_plot.curves.push_back(c.curve);
      progress("  against the truth over %.0f..%.0f C: max |dT| %.4f C at %.1f C\n", fit_lo, fit_hi, c.max_abs_error_c,
               c.temperature_of_max_c);
    }
    chosen = linear.parameters;
    if (linear.evaluation.max_abs_error_validation_c > o.max_error_c) {
      verdict = "validation max |dT| " + std::to_string(linear.evaluation.max_abs_error_validation_c) +
                " C exceeds --max-error-c " + std::to_string(o.max_error_c);
      code = kExitRefused;
    }

    // 2. The model over the working range.
    if (o.wide_range) {
      calib::BlackbodyMeasurementResult wide_measured;
      std::vector<calib::CalibrationSample> wide_samples;
      if (o.sim) {
        progress("thermolio-calib radiometric: wide range, %zu set points %.1f..%.1f C\n", wide_points.size(),
                 wide_points.front(), wide_points.back());
        const std::filesystem::path wide = std::filesystem::path(bench_dir) / "wide";
        wide_measured =
            measure_images(o, wide.string(), (wide / "references.csv").string(), wide_validation, source);
        report["wide_range_measurement"] = to_json(wide_measured);
        require_settled(wide_measured);
        wide_samples = wide_measured.samples();
      } else {
        wide_samples = samples;  // the folder's set points are the working range
      }
      calib::EffectiveBandFit wide;
      try {
        wide = calib::fit_effective_band(wide_samples, source, template_parameters, o.settings.band_fit);
      } catch (const std::invalid_argument& e) {
        throw Refused(std::string("the effective-band fit failed: ") + e.what());
      }
      const auto [lo, hi] = range_of(wide_samples);
      nlohmann::json w = parameters_json(wide.parameters);
      w.update(to_json(wide.evaluation));
      w["max_abs_error_c"] = wide.evaluation.max_abs_error_c;  // over every set point of the range
      w["max_abs_error_validation_c"] = wide.evaluation.max_abs_error_validation_c;
      w["range_c"] = {lo, hi};
      w["iterations"] = wide.iterations;
      w["converged"] = wide.converged;
      w["rms_error_fit_k"] = wide.rms_error_fit_k;
      progress("thermolio-calib radiometric: effective band %.4f-%.4f um: K %.4f, B %.2f; max |dT| %.4f C over %.0f..%.0f C "
               "(validation %.4f C), %d iterations\n",
               wide.parameters.band_min_um, wide.parameters.band_max_um, wide.parameters.gain_k, wide.parameters.offset_b,
               wide.evaluation.max_abs_error_c, lo, hi, wide.evaluation.max_abs_error_validation_c, wide.iterations);
      calib::CalibrationPlotInput wide_plot{"Effective-band model over " + std::to_string(static_cast<int>(lo)) + ".." +
                                                std::to_string(static_cast<int>(hi)) + " C",
                                            wide.parameters, wide.evaluation, {}, "", {}};
      // The nominal fit read outside its range: the problem the wide model solves.
      const calib::CalibrationEvaluation outside = calib::evaluate_calibration(linear.parameters, wide_samples, source);
      nlohmann::json band_outside{{"fitted_range_c", {fit_lo, fit_hi}}, {"range_c", {lo, hi}}};
      double worst_outside = 0;
      nlohmann::json points = nlohmann::json::array();
      for (const auto& s : outside.samples) {
        points.push_back({{"temperature_c", s.temperature_c}, {"error_c", s.error_c}});
        if (s.temperature_c < fit_lo - 1e-9 || s.temperature_c > fit_hi + 1e-9) {
          worst_outside = std::max(worst_outside, std::abs(s.error_c));
          band_plot.other_samples.push_back(s);
        }
      }
      band_outside["max_abs_error_outside_c"] = worst_outside;
      band_outside["points"] = points;
      progress("  the nominal fit outside %.0f..%.0f C: max |dT| %.4f C over the wide set points\n", fit_lo, fit_hi,
               worst_outside);
      if (truth_dn) {
        const auto wc = calib::compare_with_truth(wide.parameters, truth_dn, lo, hi, 0.5, "model vs truth");
        w["truth"] = to_json(wc, 4);
        wide_plot.curves.push_back(wc.curve);
        const auto bc = calib::compare_with_truth(linear.parameters, truth_dn, lo, hi, 0.5, "nominal-band fit vs truth");
        band_outside["truth"] = to_json(bc, 4);
        wide_plot.curves.push_back(bc.curve);
        band_plot.curves.push_back(bc.curve);
        progress("  against the truth over %.0f..%.0f C: effective band max |dT| %.4f C at %.1f C; nominal fit %.4f C at "
                 "%.1f C\n",
                 lo, hi, wc.max_abs_error_c, wc.temperature_of_max_c, bc.max_abs_error_c, bc.temperature_of_max_c);
      }
      report["wide_range"] = w;
      report["band_fit_outside_range"] = band_outside;
      const std::string wide_png = (std::filesystem::path(o.out_dir) / "radiometric-wide.png").string();
      write_plot(wide_png, wide_plot, o.settings.plot);
      report["wide_range"]["plot_png"] = wide_png;
      chosen = wide.parameters;
      if (!wide.converged || wide.evaluation.max_abs_error_c > o.wide_max_error_c) {
        const std::string why = !wide.converged ? wide.verdict
                                                : "wide-range max |dT| " + std::to_string(wide.evaluation.max_abs_error_c) +
                                                      " C exceeds --wide-max-error-c " + std::to_string(o.wide_max_error_c);
        verdict = code == kExitOk ? why : verdict + "; " + why;
        code = kExitRefused;
      }
    }
    const std::string band_png = (std::filesystem::path(o.out_dir) / "radiometric-band.png").string();
    write_plot(band_png, band_plot, o.settings.plot);
    report["plot_png"] = band_png;
  } catch (const Refused& e) {
    verdict = e.what();
    code = kExitRefused;
  } catch (const std::out_of_range& e) {
    verdict = std::string("a reading fell outside the model's range: ") + e.what();
    code = kExitRefused;
  } catch (const OutputFailure& e) {
    std::fprintf(stderr, "thermolio-calib radiometric: %s\n", e.what());
    return kExitOutputError;
  } catch (const std::runtime_error& e) {
    // BlackbodyMeasurement::finish: no set point shows the source, or too few set points.
    std::fprintf(stderr, "thermolio-calib radiometric: %s\n", e.what());
    return kExitBadInput;
  }
  report["verdict"] = verdict;
  report["refused"] = code == kExitRefused;
  if (code == kExitOk && chosen) {
    report["rig_radiometry"] = parameters_json(*chosen);
    if (!o.write_rig_path.empty()) {
      rig::RigCalibration out = *rig;
      const double emissivity = out.camera.radiometry.default_emissivity;
      out.camera.radiometry = *chosen;
      out.camera.radiometry.default_emissivity = emissivity;
      try {
        out.save_file(o.write_rig_path);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "thermolio-calib radiometric: %s\n", e.what());
        return kExitOutputError;
      }
      report["rig_written"] = o.write_rig_path;
      progress("thermolio-calib radiometric: wrote %s\n", o.write_rig_path.c_str());
    }
  } else if (code == kExitRefused) {
    progress("thermolio-calib radiometric: REFUSED: %s (the rig is not written)\n", verdict.c_str());
  }
  if (o.json) std::cout << report.dump(2) << std::endl;
  return code;
}

}  // namespace

void RadiometricSettings::validate(const std::string& where) const {
  const std::string prefix = where.empty() ? "" : where + ".";
  measurement.validate(where);
  band_fit.validate(prefix + "band_fit");
  plot.validate(prefix + "plot");
}

config::ConfigSchema radiometric_schema(RadiometricSettings* settings) {
  config::ConfigSchema schema;
  schema.add_group("radiometric", settings);
  return schema;
}

std::vector<Subcommand> add_radiometric_commands(CLI::App& parent) {
  auto options = std::make_shared<RadiometricOptions>();
  CLI::App* app = parent.add_subcommand(
      "radiometric",
      "Radiometric calibration (paper §3.2a): blackbody frames at set temperatures -> DN = K L(T) + B over the\n"
      "nominal band, validated on left-out set points; --wide-range adds an effective-band model that holds over\n"
      "the working range. Input: --sim (a simulated extended blackbody), --images DIR --references CSV, --recording\n"
      "F.mcap --references SCHEDULE.csv (raw/thermal frames cut into set points by the blackbody controller's schedule:\n"
      "start_s,end_s,temperature_c[,start_utc_ns,end_utc_ns], as thermolio-sim --blackbody-set-points writes into its\n"
      "truth folder), or --live --references SCHEDULE.csv: the rig's daemon records the series (calib-capture) and the\n"
      "MCAP it names is analysed HERE, so --live runs where the daemon's output folder is readable (its machine).\n"
      "Writes PNG plots into --out; --json prints the result; --write-rig the rig with the new radiometry.");
  auto& o = *options;
  app->add_flag(
      "--sim", o.sim,
      "simulate the blackbody bench (the camera's true response, NETD, settling transient): thermolio-sim "
      "blackbody-bench writes the series into --work-dir, then they are read as --images");
  app->add_option("--work-dir", o.work_dir,
                  "--sim: folder for the simulated series and truth (WORK/radiometric-sim)")
      ->capture_default_str();
  add_sim_program_option(*app, o.sim_program);
  app->add_option("--seed", o.seed, "seed of the simulated frames")->capture_default_str();
  app->add_option("--set-points", o.set_points, "--sim: set temperatures, from:step:to and/or a,b,c (C)")->capture_default_str();
  app->add_option("--validate", o.validate, "set points left out of the fit and used to validate it (C)")->capture_default_str();
  app->add_flag("--wide-range", o.wide_range,
                "also fit the effective-band model over the working range (--sim: a second series, --wide-set-points)");
  app->add_option("--wide-set-points", o.wide_set_points, "--sim --wide-range: set temperatures of the wide series (C)")
      ->capture_default_str();
  app->add_option("--wide-validate", o.wide_validate, "--sim --wide-range: its left-out set points (C)")->capture_default_str();
  app->add_option("--images", o.images_dir, "folder of 16-bit PNG/TIFF blackbody frames");
  app->add_option("--references", o.references_csv,
                  "--images: CSV file,temperature_c[,time_s] naming each frame's reference; --recording/--live: the "
                  "schedule CSV start_s,end_s,temperature_c[,start_utc_ns,end_utc_ns] (UTC columns: windows on the "
                  "frames' stamps; else seconds from the recording's first message)");
  app->add_option("--recording", o.recording_path, "MCAP recording with raw/thermal frames of the blackbody series")
      ->check(CLI::ExistingFile);
  app->add_option("--recording-device", o.recording_device, "--recording: only this device_id's raw/thermal frames");
  app->add_flag("--references-relative", o.references_relative,
                "--recording: place the schedule's windows by start_s/end_s from the recording's start, not by its UTC "
                "columns");
  app->add_flag("--keep-partial-windows", o.keep_partial_windows,
                "--recording/--live: also analyse set points the recording covers only in part (skipped by default: a "
                "capture started into a running series cuts its first set point)");
  app->add_flag("--live", o.live,
                "record the series on a live rig (the daemon's calib-capture, raw topics on) and analyse the MCAP it "
                "writes; the file is read from this machine's file system, so run it beside the daemon");
  app->add_option("--duration-s", o.capture_duration_s,
                  "--live: seconds to capture (default: until the schedule's last window ends; the daemon takes <= 600)")
      ->check(CLI::Range(0.1, 600.0));
  o.rig_connection.add_to(*app);
  app->add_option("--frame-interval-s", o.frame_interval_s,
                  "--sim: capture interval; --images without time_s: the frames' spacing; --recording/--live: frames are "
                  "averaged over bins this long")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app->add_option("--dwell-s", o.dwell_s, "--sim: time at each set point")->capture_default_str()->check(CLI::PositiveNumber);
  app->add_option("--time-constant-s", o.time_constant_s, "--sim: the source's first-order settling time constant")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app->add_option("--netd-mk", o.netd_mk, "--sim: the camera's NETD")->capture_default_str()->check(CLI::NonNegativeNumber);
  app->add_option("--fpn-sigma-dn", o.fpn_sigma_dn, "--sim: fixed-pattern noise")->capture_default_str()->check(CLI::NonNegativeNumber);
  app->add_option("--offset-drift-dn-per-min", o.offset_drift_dn_per_min, "--sim: offset drift of the camera")->capture_default_str();
  app->add_option("--roi", o.roi, "x,y,w,h: use this ROI instead of locating the source");
  app->add_option(
      "--roi-fraction", o.roi_fraction,
      "fraction of the located source the ROI covers, 0.8 .. 1 (sets radiometric.roi.roi_fraction_of_source, "
      "default 0.85)");
  app->add_option("--source-emissivity", o.source_emissivity, "the blackbody's emissivity")->capture_default_str();
  app->add_option("--ambient-c", o.ambient_c, "the room temperature the source reflects")->capture_default_str();
  app->add_option(
         "--band", o.band_um,
         "MIN,MAX: the nominal band of the K/B fit, um (sets radiometric.nominal_band_min_um and _max_um, "
         "default 8,14)")
      ->delimiter(',')
      ->expected(2);
  app->add_option("--settle-window-s", o.settle_window_s,
                  "window of the DN drift test, s (sets radiometric.settle.window_s, default 60)");
  app->add_option(
      "--max-drift-mk-s", o.max_drift_mk_per_s,
      "drift below which a frame counts as settled, mK/s (sets radiometric.settle.max_drift_mk_per_s, "
      "default 0.5)");
  app->add_option(
      "--min-settled-frames", o.min_settled_frames,
      "fewer settled frames refuse the set point (sets radiometric.settle.min_settled_frames, default 5)");
  app->add_option("--max-error-c", o.max_error_c, "refuse when a validation point reads off by more (paper: 0.2)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app->add_option("--wide-max-error-c", o.wide_max_error_c, "refuse when the wide model is off by more at a set point")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app->add_flag("--json", o.json, "print the result as one JSON object on stdout");
  app->add_option("--out", o.out_dir, "folder of the PNG plots")->capture_default_str();
  app->add_option("--rig", o.rig_path,
                  "rig to start from (default with --sim: the simulator's rig; with --live: the rig in force on the daemon)");
  app->add_option("--write-rig", o.write_rig_path, "write the rig with the estimated radiometry (not on a refusal)");
  app->add_flag("--repeat-first", o.repeat_first,
                "--sim: measure the first set point again at the end of the series, as a validation point (shows an "
                "offset drift over the series; with --images a temperature listed again later is such a repeat)");
  app->add_option("--save-frames", o.save_frames_dir,
                  "--sim: also write the nominal series' frames as 16-bit PNGs and DIR/references.csv (--images input)");
  app->add_option("--truth", o.truth_path, "score against this truth rig's radiometry (--sim: the simulated camera)");
  o.config.add_options(*app, "radiometric");
  return {
      {app, [options] {
         RadiometricOptions run = *options;
         config::ConfigSchema schema = radiometric_schema(&run.settings);
         const auto shorthands = [&run](config::ConfigSchema& s) {
           if (run.roi_fraction) {
             s.set("radiometric.roi.roi_fraction_of_source", config::format_value(*run.roi_fraction), true);
           }
           if (run.band_um.size() == 2) {
             s.set("radiometric.nominal_band_min_um", config::format_value(run.band_um[0]), true);
             s.set("radiometric.nominal_band_max_um", config::format_value(run.band_um[1]), true);
           }
           if (run.settle_window_s)
             s.set("radiometric.settle.window_s", config::format_value(*run.settle_window_s), true);
           if (run.max_drift_mk_per_s) {
             s.set("radiometric.settle.max_drift_mk_per_s", config::format_value(*run.max_drift_mk_per_s),
                   true);
           }
           if (run.min_settled_frames) {
             s.set("radiometric.settle.min_settled_frames", std::to_string(*run.min_settled_frames), true);
           }
         };
         if (const auto exit = run.config.apply(schema, shorthands, [&run] { run.settings.validate(); })) {
           return *exit;
         }
         return run_radiometric(run);
       }}};
}

}  // namespace thermolio::calib_cli
