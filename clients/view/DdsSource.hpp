#pragma once
// The live source: readers of every topic a page shows (health, pose, cloud, map_tile, thermal_image,
// calibration, anomaly) in the participant's partitions, taken on one thread and fed into the Hub, and the
// hub's once-a-second tick. The map_tile and calibration topics are transient local, so a gateway started
// after the rig still gets the whole current model.
#include <atomic>
#include <thread>

#include "clients/view/Hub.hpp"
#include "common/dds/Participant.hpp"

namespace thermolio::view {

class DdsSource {
 public:
  // Creates the readers (throws dds::DdsError) and starts the thread. Both must outlive this object.
  DdsSource(dds::Participant& participant, Hub& hub);
  ~DdsSource();
  DdsSource(const DdsSource&) = delete;
  DdsSource& operator=(const DdsSource&) = delete;

  void stop();

 private:
  struct Readers;
  void loop();

  Hub& hub_;
  std::unique_ptr<Readers> readers_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace thermolio::view
