#pragma once
// One blackbody set point from its frames (paper §3.2a): the mean DN of the ROI per frame, a DN-drift test
// that rejects the frames taken before the source settled, and the mean over the settled frames.
//
// Drift test: the slope of the ROI's mean DN over a sliding window centred on each frame (least squares over
// the frames inside window_s), turned into a temperature rate through the camera's dDN/dT at the set point.
// A first-order source approaching its set point with time constant tau is still off by drift * tau, so a
// threshold of 0.5 mK/s with a 60 s source leaves <= 30 mK at the first frame kept (and much less on average
// over the frames after it). The settled frames are those from the first frame after which every window's
// |drift| stays below the threshold.
#include <cstddef>
#include <opencv2/core.hpp>
#include <span>
#include <string>
#include <vector>

#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

struct FrameStatistics {
  double time_s = 0;
  double mean_dn = 0;  // over the ROI
  double std_dn = 0;   // spatial standard deviation over the ROI (temporal noise + fixed pattern)
};

// Mean and standard deviation of `frame` over the nonzero pixels of roi_mask (cv::meanStdDev). Throws
// std::invalid_argument when the sizes differ or the mask is empty.
FrameStatistics roi_statistics(const cv::Mat1w& frame, const cv::Mat1b& roi_mask, double time_s);

struct SettleTestConfig {
  double window_s = config::key(&window_s, "window_s", 60.0, config::positive,
                                "Length of the sliding window the drift slope is fitted over, seconds");
  double max_drift_mk_per_s = config::key(&max_drift_mk_per_s, "max_drift_mk_per_s", 0.5, config::positive,
                                          "A frame counts as settled when the drift is below this, mK/s");
  std::size_t min_settled_frames =
      config::key(&min_settled_frames, "min_settled_frames", std::size_t{5}, config::at_least<std::size_t>(2),
                  "A set point with fewer settled frames is refused");
  // The keys' own checks; throws config::KeyRefused (an std::invalid_argument) naming `where`.<key>.
  void validate(const std::string& where = "radiometric.settle") const;
};

struct SetPointMeasurement {
  double reference_temperature_c = 0;
  bool validation = false;  // left out of the fit, used to validate it
  bool settled = false;     // enough settled frames
  std::string verdict;      // why not, when not settled
  double mean_dn = 0;       // over the settled frames' ROI means
  double standard_error_dn = 0;   // of mean_dn, from the frame-to-frame scatter
  double spatial_std_dn = 0;      // mean over settled frames of the ROI's spatial std
  double dn_per_kelvin = 0;       // used by the drift test
  std::size_t frames = 0;
  std::size_t settled_frames = 0;
  std::size_t first_settled_frame = 0;
  double first_settled_time_s = 0;
  double settled_after_s = 0;  // first_settled_time_s - the set point's first frame time
  double max_settled_drift_mk_per_s = 0;  // largest |drift| among the settled frames' windows
  std::vector<double> drift_mk_per_s;     // per frame (NaN where the window holds fewer than 3 frames)
};

// Throws std::invalid_argument when there are no frames, the times are not finite and increasing, or
// dn_per_kelvin is not positive and finite. Not settling is a result (settled = false), not an exception.
SetPointMeasurement analyse_set_point(double reference_temperature_c, std::span<const FrameStatistics> frames,
                                      double dn_per_kelvin, const SettleTestConfig& config);

}  // namespace thermolio::calib
