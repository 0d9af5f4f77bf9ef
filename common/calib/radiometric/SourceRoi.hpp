#pragma once
// Where the blackbody is in the image, and the region of interest whose mean DN is the set point's reading
// (paper §3.2a: "a central ROI covering at least 80 % of the blackbody's emissive surface").
//
// The extended source fills most of the view in front of a room-temperature background, so it is the large
// uniform region around the image centre whose DN differs from the image border's. The ROI is its central
// part: the source pixels farthest from the source's edge (by distance transform), as many as
// roi_fraction_of_source of them, so edge pixels (optical blur, the source's frame) are left out whatever the
// source's shape.
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

struct SourceRoiConfig {
  // Fraction of the source's pixels the ROI keeps (the paper: >= 0.8).
  double roi_fraction_of_source =
      config::key(&roi_fraction_of_source, "roi_fraction_of_source", 0.85, {0.8, 1.0},
                  "Fraction of the located source's pixels the ROI keeps (paper §3.2a: at least 0.8)");
  // Least |median DN of the centre - median DN of the border| that counts as a visible source.
  double min_contrast_dn =
      config::key(&min_contrast_dn, "min_contrast_dn", 20.0, config::positive,
                  "Least difference between the median DN of the centre and of the border (either sign) that "
                  "counts as a visible source, DN");
  // Least fraction of the image the source must cover (an extended source fills most of the view).
  double min_source_fraction_of_image = config::key(
      &min_source_fraction_of_image, "min_source_fraction_of_image", 0.05,
      config::interval(0, false, 1, false), "Least fraction of the image the located source must cover");
  // Width of the image border whose median DN is the background, px.
  int border_px = config::key(&border_px, "border_px", 8, config::at_least(1),
                              "Width of the image border whose median DN is the background, pixels");
  // Side of the central square whose median DN is the source's, as a fraction of the image's smaller side.
  double centre_fraction =
      config::key(&centre_fraction, "centre_fraction", 0.1, {config::positive, 0.5},
                  "Side of the central square whose median DN is the source's, as a fraction of the image's "
                  "smaller side");
  // The keys' own checks; throws config::KeyRefused (an std::invalid_argument) naming `where`.<key>.
  void validate(const std::string& where = "radiometric.roi") const;
};

struct SourceRoi {
  cv::Rect source_bounds_px;  // bounding box of the located source (the given rectangle for a given ROI)
  cv::Mat1b source_mask;      // 255 on the source's pixels
  cv::Mat1b roi_mask;         // 255 on the ROI's pixels
  int source_pixels = 0;
  int roi_pixels = 0;
  double roi_fraction_of_source = 0;  // roi_pixels inside the source / source_pixels
  double contrast_dn = 0;             // source median - background median (0 for a given ROI)
  bool located = false;               // false: a rectangle given by the user
};

// The source in one frame (better: the mean of a few settled frames). nullopt when the source does not
// stand out from the background (set point at room temperature) or is too small; `why` then says which.
// Throws std::invalid_argument for an empty frame or a frame smaller than the border.
std::optional<SourceRoi> locate_source(const cv::Mat1w& frame, const SourceRoiConfig& config,
                                       std::string* why = nullptr);

// A user-given ROI rectangle (taken as the source itself: covers 100 % of what it names). Throws
// std::invalid_argument when the rectangle is empty or not inside an image of image_size.
SourceRoi given_roi(const cv::Rect& roi_px, const cv::Size& image_size);

}  // namespace thermolio::calib
