#pragma once
// thermolio/calibration: the rig calibration in force (reliable, transient local: a subscriber that joins
// later gets the latest sample at once). Published at start and after every change. `version` carries the
// revision as "r<revision>" (format version and revision are also in rig_yaml, the whole rig file).
#include <string>

#include "common/dds/Participant.hpp"
#include "common/dds/Writer.hpp"
#include "common/rig/RigCalibration.hpp"

namespace thermolio::daemon {

// "r3": the Calibration message's version for a rig of revision 3.
std::string calibration_version(const rig::RigCalibration& rig);

class CalibrationPublisher {
 public:
  CalibrationPublisher(dds::Participant& participant, std::string device_id);

  // Throws dds::DdsError when the sample cannot be written.
  void publish(const rig::RigCalibration& rig, int64_t stamp_ns);
  uint32_t matched_readers() const { return writer_.matched_readers(); }

 private:
  std::string device_id_;
  dds::Writer<thermolio_msg_Calibration> writer_;
};

}  // namespace thermolio::daemon
