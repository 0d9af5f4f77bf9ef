#include "common/livox/scan/LivoxLioPipeline.hpp"

#include <stdexcept>

#include "common/livox/scan/ImuConversion.hpp"

namespace thermolio::livox {

void LivoxLioPipelineConfig::validate(const std::string& where) const {
  lio::LioPipelineConfig::validate(where);
  if (!(imu_g_m_s2 > 0)) throw std::invalid_argument("lio stage: imu_g_m_s2 must be > 0");
}

namespace {
const LivoxLioPipelineConfig& validated(const LivoxLioPipelineConfig& c) {
  c.validate();
  return c;
}
}  // namespace

LivoxLioPipeline::LivoxLioPipeline(LivoxLioPipelineConfig config)
    : config_(validated(config)),
      lio_(config_),
      assembler_(std::make_unique<ScanAssembler>(config_.lio.scan)) {}

LivoxLioPipeline::~LivoxLioPipeline() = default;

void LivoxLioPipeline::add_packet(int64_t packet_stamp_ns, const DataPacket& packet) {
  ++lidar_packets_;
  done_scans_.clear();
  assembler_->add_packet(packet_stamp_ns, packet, done_scans_);
  if (done_scans_.empty()) return;
  for (lio::Scan& scan : done_scans_) lio_.add_scan(std::move(scan));
  std::vector<lio::LioPipelineScan> out = lio_.poll();
  follow_resets();
  done_.insert(done_.end(), std::make_move_iterator(out.begin()), std::make_move_iterator(out.end()));
}

void LivoxLioPipeline::add_imu(int64_t stamp_ns, const ImuSample& sample) {
  lio_.add_imu(imu_from_livox(stamp_ns, sample, config_.imu_g_m_s2));
  follow_resets();
}

std::vector<lio::LioPipelineScan> LivoxLioPipeline::poll() {
  std::vector<lio::LioPipelineScan> out = lio_.poll();
  follow_resets();
  if (done_.empty()) return out;
  done_.insert(done_.end(), std::make_move_iterator(out.begin()), std::make_move_iterator(out.end()));
  out.clear();
  out.swap(done_);
  return out;
}

std::vector<lio::LioPipelineScan> LivoxLioPipeline::finish() {
  while (std::optional<lio::Scan> scan = assembler_->flush()) lio_.add_scan(std::move(*scan));
  return poll();
}

void LivoxLioPipeline::reset(const std::string& why) {
  lio_.reset(why);
  follow_resets();
}

void LivoxLioPipeline::follow_resets() {
  if (lio_.counters().resets == assembler_resets_) return;
  assembler_resets_ = lio_.counters().resets;
  assembler_ = std::make_unique<ScanAssembler>(config_.lio.scan);
}

LivoxLioPipelineCounters LivoxLioPipeline::counters() const {
  LivoxLioPipelineCounters c;
  static_cast<lio::LioPipelineCounters&>(c) = lio_.counters();
  c.lidar_packets = lidar_packets_;
  return c;
}

}  // namespace thermolio::livox
