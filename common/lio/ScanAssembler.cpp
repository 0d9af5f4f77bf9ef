#include "common/lio/ScanAssembler.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace thermolio::lio {
namespace {

// floor(a / b) for b > 0, also for negative a (integer division truncates towards zero).
int64_t floor_div(int64_t a, int64_t b) {
  const int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}

}  // namespace

void ScanAssemblerConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  using config::refuse;
  if (max_range_m <= min_range_m)
    refuse(where, "max_range_m", max_range_m, "must be larger than min_range_m");
  if (backward_jump_reset_s < scan_period_s) {
    refuse(where, "backward_jump_reset_s", backward_jump_reset_s, "must be at least scan_period_s");
  }
}

ScanAssembler::ScanAssembler(ScanAssemblerConfig config) : config_(config) {
  config_.validate("ScanAssemblerConfig");
  period_ns_ = static_cast<int64_t>(std::llround(config_.scan_period_s * 1e9));
  min_range_sq_ = config_.min_range_m * config_.min_range_m;
  max_range_sq_ = config_.max_range_m * config_.max_range_m;
}

ScanAssembler::OpenScan& ScanAssembler::open_scan(int64_t index) {
  auto it = std::lower_bound(open_.begin(), open_.end(), index,
                             [](const OpenScan& o, int64_t i) { return o.index < i; });
  if (it != open_.end() && it->index == index) return *it;
  OpenScan fresh;
  fresh.index = index;
  fresh.scan.start_ns = index * period_ns_;
  fresh.scan.end_ns = fresh.scan.start_ns + period_ns_;
  // A scan of the previous size is the best guess (Avia ~24k points): no regrowth while filling.
  if (!open_.empty()) fresh.scan.points.reserve(open_.back().scan.points.capacity());
  return *open_.insert(it, std::move(fresh));
}

void ScanAssembler::hand_out(OpenScan& open, std::vector<Scan>& done) {
  if (!open.sorted) {
    std::stable_sort(open.scan.points.begin(), open.scan.points.end(),
                     [](const LidarPoint& a, const LidarPoint& b) { return a.stamp_ns < b.stamp_ns; });
  }
  handed_out_end_ns_ = std::max(handed_out_end_ns_.value_or(open.scan.end_ns), open.scan.end_ns);
  ++stats_.scans;
  done.push_back(std::move(open.scan));
}

void ScanAssembler::add_packet(int64_t packet_stamp_ns, const livox::DataPacket& packet,
                               std::vector<Scan>& done) {
  if (packet.imu.has_value()) return;
  ++stats_.packets;

  const auto reset_ns = static_cast<int64_t>(std::llround(config_.backward_jump_reset_s * 1e9));
  if (handed_out_end_ns_ && packet_stamp_ns < *handed_out_end_ns_ - reset_ns) {
    // The host clock stepped back: hand out what is held (it is older in the stream) and start over.
    ++stats_.clock_resets;
    for (OpenScan& o : open_)
      if (!o.scan.points.empty()) hand_out(o, done);
    open_.clear();
    handed_out_end_ns_.reset();
  }

  // Every period that ended at or before this packet's first point is complete.
  std::size_t complete = 0;
  while (complete < open_.size() && open_[complete].scan.end_ns <= packet_stamp_ns) {
    if (!open_[complete].scan.points.empty())
      hand_out(open_[complete], done);
    else
      handed_out_end_ns_ =
          std::max(handed_out_end_ns_.value_or(open_[complete].scan.end_ns), open_[complete].scan.end_ns);
    ++complete;
  }
  open_.erase(open_.begin(), open_.begin() + static_cast<std::ptrdiff_t>(complete));

  OpenScan* current = nullptr;  // the scan the last point went to (points of a packet are in time order)
  for (const livox::LidarPoint& p : packet.points) {
    ++stats_.points_in;
    if (p.x_m == 0 && p.y_m == 0 && p.z_m == 0) {
      ++stats_.dropped_zero;
      continue;
    }
    if (config_.first_return_only && p.return_index != 0) {
      ++stats_.dropped_second_return;
      continue;
    }
    const double r_sq = double(p.x_m) * p.x_m + double(p.y_m) * p.y_m + double(p.z_m) * p.z_m;
    if (!(r_sq >= min_range_sq_ && r_sq <= max_range_sq_)) {
      ++stats_.dropped_range;
      continue;
    }
    const int64_t stamp = packet_stamp_ns + (p.timestamp_ns - packet.timestamp_ns);
    if (handed_out_end_ns_ && stamp < *handed_out_end_ns_) {
      ++stats_.dropped_late;
      continue;
    }
    if (current == nullptr || stamp < current->scan.start_ns || stamp >= current->scan.end_ns)
      current = &open_scan(floor_div(stamp, period_ns_));
    std::vector<LidarPoint>& points = current->scan.points;
    if (!points.empty() && stamp < points.back().stamp_ns) current->sorted = false;
    points.push_back(LidarPoint{Eigen::Vector3f(p.x_m, p.y_m, p.z_m), float(p.reflectivity), stamp});
    ++stats_.points_kept;
  }
}

std::optional<Scan> ScanAssembler::flush() {
  while (!open_.empty()) {
    OpenScan open = std::move(open_.front());
    open_.erase(open_.begin());
    if (open.scan.points.empty()) continue;
    std::vector<Scan> one;
    hand_out(open, one);
    return std::move(one.front());
  }
  return std::nullopt;
}

}  // namespace thermolio::lio
