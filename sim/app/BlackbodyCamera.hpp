#pragma once
// The thermal camera of thermolio-sim's blackbody mode: frames of sim/calib/blackbody's BlackbodyRig (the
// extended source in front of the room, rendered through the camera's true response, NETD, FPN, drift)
// at the run's frame instants, the source following the schedule of BlackbodySchedule.hpp.
//
// The rig is stepped one frame period at a time (its dwell = one frame interval): the first-order approach
// is memoryless, so stepping from wherever the source is towards the set point commanded at the start of
// the step gives exactly the continuous transient, sampled at the frames. A new set point therefore acts
// from the first frame instant at or after its start_s (exactly at start_s when that is on the frame grid,
// as with whole-second dwells; otherwise up to one period late, as a controller polled per frame). The
// rig's clock runs one period ahead of the run's (power-up one period before t = 0: its first frame comes
// one interval after it), so the source starts from the ambient at t = -period.
//
// Live runs ask for frames at the instants the camera wakes for: a later instant is reached by stepping
// (every period in between is rendered: a camera nobody streams from catches up on the next request), an
// instant not after the last frame gets the last frame again. Not thread-safe: one camera thread.
#include <cstdint>
#include <opencv2/core.hpp>
#include <span>

#include "sim/app/BlackbodySchedule.hpp"
#include "sim/calib/blackbody/BlackbodyRig.hpp"

namespace thermolio::sim {

class BlackbodyCamera {
 public:
  // Throws std::invalid_argument naming the option or BlackbodyRigConfig field.
  BlackbodyCamera(const BlackbodyOptions& options, const ThermalImagerConfig& imager, double frame_period_s);

  // The frame at run time t_s (>= 0) into pixels (width x height). Throws std::invalid_argument on a size
  // mismatch or a negative time.
  void render(double t_s, std::span<std::uint16_t> pixels);

  const BlackbodyOptions& options() const { return options_; }
  const BlackbodyRig& rig() const { return rig_; }
  // The source's true temperature at the last frame rendered.
  double source_temperature_c() const { return rig_.source_temperature_c(); }

 private:
  BlackbodyOptions options_;
  double period_s_;
  BlackbodyRig rig_;
  cv::Mat1w last_;
};

}  // namespace thermolio::sim
