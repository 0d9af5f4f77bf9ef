#include "clients/calib/radiometric/RecordingInput.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "common/dds/Cdr.hpp"
#include "common/dds/TopicCatalogue.hpp"
#include "common/mcap/McapReader.hpp"
#include "common/recording/RawTopics.hpp"
#include "common/util/TextCells.hpp"

namespace thermolio::calib_cli {
namespace {

std::int64_t parse_ns(const std::string& text, const std::string& where) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size()) throw std::invalid_argument(where + ": '" + text + "' is not an integer ns stamp");
  return v;
}

// One set point's frames averaged into bins as they arrive.
class Binner {
 public:
  Binner(const ScheduleWindow& window, std::int64_t origin_ns, std::int64_t start_ns, double bin_s)
      : origin_ns_(origin_ns), start_ns_(start_ns), bin_ns_(std::llround(bin_s * 1e9)) {
    capture_.reference_temperature_c = window.temperature_c;
  }

  void add(std::int64_t stamp_ns, const cv::Mat1w& frame) {
    const std::int64_t bin = (stamp_ns - start_ns_) / bin_ns_;
    if (count_ > 0 && bin != bin_) flush();
    if (count_ == 0) {
      bin_ = bin;
      sum_.create(frame.rows, frame.cols);
      sum_.setTo(0.0);
      time_sum_s_ = 0;
    }
    cv::add(sum_, frame, sum_, cv::noArray(), CV_64F);
    time_sum_s_ += double(stamp_ns - origin_ns_) / 1e9;  // exact for whole ms (a window edge on a frame)
    ++count_;
    ++frames_;
  }

  calib::SetPointCapture finish() {
    if (count_ > 0) flush();
    return std::move(capture_);
  }
  std::size_t frames() const { return frames_; }
  std::size_t bins() const { return capture_.frames.size() + (count_ > 0 ? 1 : 0); }

 private:
  void flush() {
    // Rounded back to DN: the mean of the ROI's ~10^5 pixels keeps the sub-DN part (the noise dithers it).
    cv::Mat1w mean;
    sum_.convertTo(mean, CV_16U, 1.0 / double(count_));
    capture_.frames.push_back(mean);
    capture_.times_s.push_back(time_sum_s_ / double(count_));
    count_ = 0;
  }

  std::int64_t origin_ns_, start_ns_, bin_ns_;
  calib::SetPointCapture capture_;
  cv::Mat1d sum_;
  double time_sum_s_ = 0;
  std::int64_t bin_ = 0;
  std::size_t count_ = 0, frames_ = 0;
};

}  // namespace

std::vector<ScheduleWindow> read_schedule(const std::string& csv_path) {
  std::ifstream in(csv_path);
  if (!in) throw std::invalid_argument(csv_path + ": cannot open the schedule CSV");
  std::string line;
  if (!std::getline(in, line))
    throw std::invalid_argument(csv_path + ": empty (expected a header start_s,end_s,temperature_c[,start_utc_ns,end_utc_ns])");
  const auto header = util::split_csv_line(line);
  const bool short_form = header == std::vector<std::string>{"start_s", "end_s", "temperature_c"};
  const bool long_form =
      header == std::vector<std::string>{"start_s", "end_s", "temperature_c", "start_utc_ns", "end_utc_ns"};
  if (!short_form && !long_form) {
    throw std::invalid_argument(csv_path + ": line 1: the header must be start_s,end_s,temperature_c[,start_utc_ns,"
                                           "end_utc_ns] (a blackbody schedule), got '" + line + "'");
  }
  std::vector<ScheduleWindow> out;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (util::trim(line).empty()) continue;
    const std::string where = csv_path + ": line " + std::to_string(number);
    const auto cells = util::split_csv_line(line);
    if (cells.size() != header.size())
      throw std::invalid_argument(where + ": expected " + std::to_string(header.size()) + " columns");
    ScheduleWindow w;
    w.start_s = util::parse_finite_double(cells[0], where);
    w.end_s = util::parse_finite_double(cells[1], where);
    w.temperature_c = util::parse_finite_double(cells[2], where);
    if (w.temperature_c <= -273.15) throw std::invalid_argument(where + ": temperature below absolute zero");
    if (!(w.end_s > w.start_s)) throw std::invalid_argument(where + ": end_s must be after start_s");
    if (long_form) {
      w.start_utc_ns = parse_ns(cells[3], where);
      w.end_utc_ns = parse_ns(cells[4], where);
      if (!(*w.end_utc_ns > *w.start_utc_ns)) throw std::invalid_argument(where + ": end_utc_ns must be after start_utc_ns");
    }
    if (!out.empty() && w.start_s < out.back().end_s - 1e-9)
      throw std::invalid_argument(where + ": the window starts before the previous one ends (windows in time order)");
    if (!out.empty() && long_form && *w.start_utc_ns < *out.back().end_utc_ns)
      throw std::invalid_argument(where + ": start_utc_ns is before the previous window's end_utc_ns");
    out.push_back(w);
    if (out.size() > 10000) throw std::invalid_argument(csv_path + ": more than 10000 set points");
  }
  if (out.empty()) throw std::invalid_argument(csv_path + ": no set point listed");
  return out;
}

void RecordingInputConfig::validate(const std::string& where) const { config::validate_keys(*this, where); }

RecordingInputSummary read_recording_set_points(
    const std::string& path, const std::vector<ScheduleWindow>& schedule, const RecordingInputConfig& config,
    const std::function<void(calib::SetPointCapture, const ScheduleWindow&)>& on_set_point) {
  config.validate();
  if (schedule.empty()) throw std::invalid_argument("the schedule lists no set point");
  std::optional<mcap::McapReader> reader;
  try {
    reader.emplace(path);
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string(e.what()));
  }
  const std::string thermal_topic(dds::topic_spec(dds::TopicId::RawThermal).name);
  const std::set<std::uint16_t> thermal_channels =
      recording::topic_channels(*reader, dds::TopicId::RawThermal, config.device_id);
  const std::string of_device = config.device_id.empty() ? "" : " of device '" + config.device_id + "'";
  if (thermal_channels.empty())
    throw std::invalid_argument(path + ": no " + thermal_topic + " channel" + of_device + " (record the raw topics)");
  if (const auto devices = recording::several_devices(*reader, thermal_channels, config.device_id))
    throw std::invalid_argument(path + ": " + thermal_topic + " of " + *devices + " (choose one with --recording-device)");

  RecordingInputSummary summary;
  summary.absolute = schedule.front().start_utc_ns.has_value() && !config.relative;
  // The host stamp of the schedule's t = 0.
  summary.origin_ns = summary.absolute ? *schedule.front().start_utc_ns - std::llround(schedule.front().start_s * 1e9)
                                       : std::int64_t(reader->statistics().message_start_time_ns);
  const auto start_ns = [&](const ScheduleWindow& w) {
    return summary.absolute ? *w.start_utc_ns : summary.origin_ns + std::llround(w.start_s * 1e9);
  };
  const auto end_ns = [&](const ScheduleWindow& w) {
    return summary.absolute ? *w.end_utc_ns : summary.origin_ns + std::llround(w.end_s * 1e9);
  };
  // What the recording covers (every topic: a capture's first message is its start).
  const auto covered_from_ns = std::int64_t(reader->statistics().message_start_time_ns);
  const auto covered_to_ns = std::int64_t(reader->statistics().message_end_time_ns);
  const auto bin_ns = std::llround(config.bin_s * 1e9);
  for (const auto& w : schedule) {
    RecordingWindowSummary ws{w.temperature_c, 0, 0, false};
    ws.partial = covered_from_ns > start_ns(w) + bin_ns || covered_to_ns < end_ns(w) - bin_ns;
    summary.windows.push_back(ws);
  }

  std::size_t window = 0, index = 0;
  std::optional<Binner> binner;
  cv::Size size;
  const auto close_window = [&] {
    if (!binner) return;
    summary.windows[window].frames = binner->frames();
    summary.windows[window].bins = binner->bins();
    on_set_point(binner->finish(), schedule[window]);
    binner.reset();
  };
  auto cursor = reader->messages();
  while (const mcap::MessageView* m = cursor.next()) {
    ++index;
    if (!thermal_channels.count(m->channel_id)) continue;
    ++summary.thermal_messages;
    const std::string what = path + " message " + std::to_string(index);
    try {
      const recording::RawThermalView v = recording::decode_raw_thermal(recording::message_bytes(*m), what);
      const std::int64_t stamp = v.sample->stamp_ns;
      if (summary.thermal_messages == 1 || stamp < summary.first_stamp_ns) summary.first_stamp_ns = stamp;
      summary.last_stamp_ns = std::max(summary.last_stamp_ns, stamp);
      // The window this frame falls in (windows and frames both in time order).
      while (window < schedule.size() && stamp >= end_ns(schedule[window])) {
        close_window();
        ++window;
      }
      if (window >= schedule.size()) continue;
      if (stamp < start_ns(schedule[window])) continue;
      if (summary.windows[window].partial && !config.keep_partial_windows) {
        ++summary.windows[window].frames;
        continue;
      }
      const cv::Size this_size(int(v.width), int(v.height));
      if (size.empty()) size = this_size;
      if (this_size != size) {
        throw MixedFrameSizesError(what + ": a " + std::to_string(v.width) + "x" + std::to_string(v.height) +
                                   " frame among " + std::to_string(size.width) + "x" +
                                   std::to_string(size.height) +
                                   " frames (one camera per calibration: choose it with --recording-device)");
      }
      if (!binner) binner.emplace(schedule[window], summary.origin_ns, start_ns(schedule[window]), config.bin_s);
      // The decoded buffer viewed as an image (no copy): the binner accumulates it at once.
      const cv::Mat1w frame(size.height, size.width, const_cast<std::uint16_t*>(v.pixels.data()));
      binner->add(stamp, frame);
      ++summary.frames_used;
    } catch (const MixedFrameSizesError&) {
      throw;
    } catch (const std::invalid_argument&) {
      ++summary.malformed;  // a bad message: counted, the rest goes on
    }
  }
  close_window();
  summary.truncated = cursor.error();
  const bool any_partial = std::any_of(summary.windows.begin(), summary.windows.end(),
                                      [](const RecordingWindowSummary& w) { return w.partial && w.frames > 0; });
  if (summary.frames_used == 0 && any_partial && !config.keep_partial_windows) {
    throw std::invalid_argument(path + ": it covers the schedule's set points only in part (its first and last "
                                       "messages cut every window that holds frames)");
  }
  if (summary.frames_used == 0) {
    throw std::invalid_argument(path + ": none of its " + std::to_string(summary.thermal_messages) + " " + thermal_topic +
                                " frames" + of_device + " falls inside a window of the schedule (" +
                                (summary.absolute ? "UTC stamps" : "seconds from the recording's start") +
                                "; frames " + std::to_string(summary.first_stamp_ns) + " .. " +
                                std::to_string(summary.last_stamp_ns) + " ns, schedule " +
                                std::to_string(start_ns(schedule.front())) + " .. " +
                                std::to_string(end_ns(schedule.back())) + " ns)");
  }
  return summary;
}

}  // namespace thermolio::calib_cli
