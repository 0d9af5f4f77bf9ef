#pragma once
// `--recording F.mcap --references schedule.csv`: blackbody frames from a recording's raw/thermal topic
// (thermolio-sim --record, thermolio-record --raw, or a daemon's calib-capture) cut into set points by the
// blackbody controller's schedule.
//
// The schedule CSV (what thermolio-sim's blackbody mode writes into its truth folder):
//   start_s,end_s,temperature_c[,start_utc_ns,end_utc_ns]
// one row per set point, windows in time order and not overlapping. With the UTC columns the windows are
// absolute (the frames' host stamps, as a recording made later from a running rig needs: a capture starts
// some time into the schedule); without them, or with `relative`, start_s/end_s count from the recording's
// first message. Frames outside every window are not used; a window with no frame is reported and skipped, and
// so is a window the recording covers only in part (it starts more than one bin after the window's start or
// ends more than one bin before its end: a capture started into a running series cuts its first set point,
// whose step the settle test cannot see), unless keep_partial_windows.
//
// Frames are averaged over bins of bin_s as they are read (a 50 Hz camera gives 250 frames in 5 s; the settle
// test needs the trend, not every frame), so a set point holds dwell / bin_s mean frames in memory; each
// bin's time is the mean stamp of its frames.
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/calib/radiometric/BlackbodyMeasurement.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib_cli {

struct ScheduleWindow {
  double start_s = 0, end_s = 0;  // relative to the schedule's t = 0
  double temperature_c = 0;
  std::optional<std::int64_t> start_utc_ns, end_utc_ns;
};

// Throws std::invalid_argument naming the CSV and the line: a missing or wrong header, a bad number, an empty
// or reversed window, overlapping or unordered windows, UTC columns on some rows only, no rows.
std::vector<ScheduleWindow> read_schedule(const std::string& csv_path);

// A frame whose size differs from the frames before it: the recording holds several cameras on one channel
// set. Fatal (unlike a malformed message, which is counted and skipped): averaging two cameras' frames would
// calibrate neither. A std::invalid_argument, so callers that catch those still report it.
class MixedFrameSizesError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct RecordingInputConfig {
  std::string device_id = config::key(&device_id, "device_id", std::string(),
                                      "Only the raw/thermal channels of this device (empty: any)");
  double bin_s = config::key(&bin_s, "bin_s", 5.0, {config::positive, 3600.0},
                             "The recording's frames are averaged over bins this long, seconds");
  bool relative =
      config::key(&relative, "relative", false,
                  "Take the schedule's start_s/end_s from the recording's start even when its UTC "
                  "columns are there");
  bool keep_partial_windows = config::key(&keep_partial_windows, "keep_partial_windows", false,
                                          "Analyse the schedule's windows the recording covers only in part");
  // The keys' own checks; throws config::KeyRefused (an std::invalid_argument) naming `where`.<key>.
  void validate(const std::string& where = "radiometric.recording") const;
};

struct RecordingWindowSummary {
  double temperature_c = 0;
  std::size_t frames = 0;  // raw frames inside the window
  std::size_t bins = 0;    // mean frames handed on
  bool partial = false;    // the recording covers it only in part (skipped unless keep_partial_windows)
};

struct RecordingInputSummary {
  std::size_t thermal_messages = 0;  // raw/thermal messages of the device in the file
  std::size_t frames_used = 0;       // inside a window
  std::size_t malformed = 0;         // skipped (bad CDR, size mismatch)
  std::int64_t first_stamp_ns = 0, last_stamp_ns = 0;  // of the raw/thermal frames
  std::int64_t origin_ns = 0;        // the host stamp of the schedule's t = 0
  bool absolute = false;             // windows placed by the UTC columns
  std::vector<RecordingWindowSummary> windows;  // per schedule row
  std::string truncated;             // the reader's error when the file ends early (else empty)
};

// Calls on_set_point once per window that holds frames, in schedule order, with the window's binned frames
// (times in seconds since the schedule's t = 0; validation left false: the caller decides). Throws
// std::invalid_argument naming the file for an unreadable MCAP, no raw/thermal channel (of the device) or no
// frame inside any window, and MixedFrameSizesError (naming the message) for frames of differing sizes.
RecordingInputSummary read_recording_set_points(
    const std::string& mcap_path, const std::vector<ScheduleWindow>& schedule, const RecordingInputConfig& config,
    const std::function<void(calib::SetPointCapture, const ScheduleWindow&)>& on_set_point);

}  // namespace thermolio::calib_cli
