#pragma once
// The LIO fed by a Livox sensor: its point packets cut into scans (ScanAssembler) and its IMU samples in SI
// units (imu_from_livox), into lio::LioPipeline, which does the rest (re-initialisation, world frames; see
// common/lio/LioPipeline.hpp). Single-threaded, no clock read, no lock: daemon/lio/LioStage is the thread
// around it. It lives here, on the driver side, so that common/lio knows no Livox type.
//
// A re-initialisation (reset(), an IMU gap, repeated divergence) also starts the scan assembly over: the
// points assembled so far belong to the old stream, and a new assembler starts clean at the next packet.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/lio/LioPipeline.hpp"
#include "common/livox/DataPacket.hpp"
#include "common/livox/scan/LivoxLioPipelineConfig.hpp"
#include "common/livox/scan/ScanAssembler.hpp"

namespace thermolio::livox {

struct LivoxLioPipelineCounters : lio::LioPipelineCounters {
  uint64_t lidar_packets = 0;  // add_packet calls
};

class LivoxLioPipeline {
 public:
  // Validates the config (std::invalid_argument naming the field).
  explicit LivoxLioPipeline(LivoxLioPipelineConfig config);
  ~LivoxLioPipeline();
  LivoxLioPipeline(const LivoxLioPipeline&) = delete;
  LivoxLioPipeline& operator=(const LivoxLioPipeline&) = delete;

  // packet_stamp_ns: the host time of the packet's first point (ScanAssembler.hpp).
  void add_packet(int64_t packet_stamp_ns, const DataPacket& packet);
  void add_imu(int64_t stamp_ns, const ImuSample& sample);
  // Every result produced since the last call, in scan order (lio::LioPipeline::poll).
  std::vector<lio::LioPipelineScan> poll();
  // The end of the stream: the assembler's partial scans go to the estimator too; returns what poll() would.
  std::vector<lio::LioPipelineScan> finish();
  void reset(const std::string& why);

  LivoxLioPipelineCounters counters() const;
  const lio::LioPipeline& lio() const { return lio_; }
  const LivoxLioPipelineConfig& config() const { return config_; }

 private:
  // After every call into lio_: a re-initialisation there starts the assembly over.
  void follow_resets();

  LivoxLioPipelineConfig config_;
  lio::LioPipeline lio_;
  std::unique_ptr<ScanAssembler> assembler_;
  uint64_t assembler_resets_ = 0;  // lio_'s resets the assembler has followed
  uint64_t lidar_packets_ = 0;
  std::vector<lio::Scan> done_scans_;  // scratch
  std::vector<lio::LioPipelineScan> done_;
};

}  // namespace thermolio::livox
