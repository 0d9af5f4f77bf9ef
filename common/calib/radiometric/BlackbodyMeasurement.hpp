#pragma once
// The measuring half of the radiometric calibration: blackbody frames at several set points -> one settled
// mean DN per set point (paper §3.2a). Set points arrive one after another (a live capture, a folder, the
// simulator); each one's frames are reduced to per-frame ROI statistics at once, so only one set point's
// frames are held at a time.
//
// The ROI: a given rectangle, or the source located in the mean of the set point's last frames (the
// settled ones). A set point at room temperature shows no source; it takes the ROI of a set point that did
// (the camera and the source do not move during a calibration), waiting for one if it came first.
//
// dDN/dT for the drift test comes from the data: a first K/B fit of the last frames' means of every set
// point over the nominal band (a rough calibration is all a drift threshold needs).
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/calib/radiometric/LinearBandFit.hpp"
#include "common/calib/radiometric/SettleTest.hpp"
#include "common/calib/radiometric/SourceRoi.hpp"
#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

// The frames of one set point, in time order.
struct SetPointCapture {
  double reference_temperature_c = 0;
  bool validation = false;
  std::vector<double> times_s;
  std::vector<cv::Mat1w> frames;
};

struct BlackbodyMeasurementConfig {
  SourceRoiConfig roi = config::group(&roi, "roi");
  std::optional<cv::Rect> given_roi_px;  // use this ROI instead of locating the source (--roi)
  SettleTestConfig settle = config::group(&settle, "settle");
  // Frames (from the end) whose mean the source is located in.
  std::size_t locate_frames =
      config::key(&locate_frames, "locate_frames", std::size_t{5}, config::at_least<std::size_t>(1),
                  "The source is located in the mean of this many frames from the end of a set point");
  // Nominal band of the first K/B fit that gives dDN/dT for the drift test.
  double nominal_band_min_um = config::key(&nominal_band_min_um, "nominal_band_min_um", 8.0, config::positive,
                                           "Lower edge of the nominal band of the first K/B fit (dDN/dT for "
                                           "the drift test), micrometres");
  double nominal_band_max_um =
      config::key(&nominal_band_max_um, "nominal_band_max_um", 14.0, config::positive,
                  "Upper edge of the nominal band of the first K/B fit, micrometres; "
                  "above nominal_band_min_um");
  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key>.
  void validate(const std::string& where = "radiometric") const;
};

struct BlackbodyMeasurementResult {
  std::vector<SetPointMeasurement> set_points;  // in the order they were added
  SourceRoi roi;              // the ROI of the first set point that located the source (or the given one)
  bool all_settled = false;
  std::string verdict;        // the first set point that did not settle
  // The settled set points as samples for a fit.
  std::vector<CalibrationSample> samples() const;
};

class BlackbodyMeasurement {
 public:
  // Throws std::invalid_argument naming the field.
  explicit BlackbodyMeasurement(const BlackbodyMeasurementConfig& config);

  // Throws std::invalid_argument naming the set point when it has no frames, the times and frames differ in
  // number, a frame is empty or of another size than the first set point's, or the times are not increasing.
  void add(SetPointCapture capture);
  // Throws std::runtime_error when no set point showed the source (and no ROI was given), or fewer than 2
  // set points were added.
  BlackbodyMeasurementResult finish(const BlackbodySource& source);

  std::size_t set_point_count() const { return measured_.size() + deferred_.size(); }

 private:
  struct Measured {
    std::size_t order;
    double reference_c;
    bool validation;
    std::vector<FrameStatistics> frames;
  };
  void measure(std::size_t order, const SetPointCapture& capture, const SourceRoi& roi);

  BlackbodyMeasurementConfig config_;
  std::optional<SourceRoi> roi_;
  cv::Size image_size_;
  std::vector<Measured> measured_;
  std::vector<std::pair<std::size_t, SetPointCapture>> deferred_;
};

}  // namespace thermolio::calib
