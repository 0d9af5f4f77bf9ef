// render_png end to end: a hot square in front of a cold plane, read back with OpenCV; pixels at known
// world positions must carry the colormap's colour, the colour bar its gradient, the scale bar the
// view's true scale (measured on the rendered plane), and bad input must fail with a clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>

#include "common/render/Renderer.hpp"
#include "tests/unit/common/render/TestClouds.hpp"
#include "tests/unit/support/ExpectThrow.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::render {
namespace {

namespace fs = std::filesystem;

class RendererTest : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return scratch_.file(name); }
  thermolio::test::ScratchDir scratch_{"thermolio-render-test"};
};

cv::Vec3b expected_bgr(mapio::Colormap map, const mapio::TemperatureRange& range, double t_c) {
  const auto rgb = mapio::colour(map, mapio::range_fraction(range, t_c));
  return {rgb[2], rgb[1], rgb[0]};
}

::testing::AssertionResult near_colour(const cv::Vec3b& got, const cv::Vec3b& want, int tolerance = 3) {
  for (int c = 0; c < 3; ++c) {
    if (std::abs(int(got[c]) - int(want[c])) > tolerance) {
      return ::testing::AssertionFailure()
             << "BGR (" << int(got[0]) << "," << int(got[1]) << "," << int(got[2]) << ") != expected ("
             << int(want[0]) << "," << int(want[1]) << "," << int(want[2]) << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

bool is_background(const cv::Vec3b& p) { return p[0] == 255 && p[1] == 255 && p[2] == 255; }

RenderConfig ortho_front() {
  RenderConfig c;
  c.width_px = 1200;
  c.height_px = 800;
  c.projection = RenderConfig::Projection::kOrthographic;
  c.azimuth_deg = -90;  // eye on -y, looking along +y: world x to the right, z up
  c.elevation_deg = 0;
  c.range = mapio::TemperatureRange{0, 50};
  c.title = "Hot square";
  return c;
}

TEST_F(RendererTest, OrthographicFrontViewShowsTheNearerSurfaceInItsColourAtItsPlace) {
  const auto voxels = test::hot_square_before_plane();
  const RenderConfig config = ortho_front();
  const RenderSummary s = render_png(voxels, config, path("front.png"));
  const cv::Mat img = cv::imread(path("front.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  ASSERT_EQ(img.cols, config.width_px);
  ASSERT_EQ(img.rows, config.height_px);
  EXPECT_EQ(s.voxels, voxels.size());
  EXPECT_EQ(s.voxels_in_view, voxels.size());
  EXPECT_FALSE(s.range_robust);

  // The view is centred on the plane; the scale bar gives pixels per metre.
  ASSERT_GT(s.scale_bar_m, 0);
  const double ppm = s.scale_bar_rect[2] / s.scale_bar_m;
  const double cx = s.fit_rect[0] + 0.5 * s.fit_rect[2], cy = s.fit_rect[1] + 0.5 * s.fit_rect[3];
  const auto at = [&](double x_m, double z_m) {
    return img.at<cv::Vec3b>(int(std::floor(cy - z_m * ppm)), int(std::floor(cx + x_m * ppm)));
  };
  // Independent scale: the plane's 4 m measured along an image row below the square.
  const int row = int(std::floor(cy + 0.6 * ppm));
  int left = -1, right = -1;
  for (int x = s.view_rect[0]; x < s.view_rect[0] + s.view_rect[2]; ++x) {
    if (!is_background(img.at<cv::Vec3b>(row, x))) {
      if (left < 0) left = x;
      right = x;
    }
  }
  ASSERT_GE(left, 0);
  EXPECT_NEAR((right - left + 1) / 4.0, ppm, 0.02 * ppm) << "scale bar disagrees with the rendered plane";
  EXPECT_NEAR(0.5 * (left + right + 1), cx, 3.0) << "plane not centred";

  const auto& range = *config.range;
  // Square (in front) at its place: hot, although the plane's voxels behind it come later in the input.
  EXPECT_TRUE(near_colour(at(1.0, 0.6), expected_bgr(config.colormap, range, 40)));
  EXPECT_TRUE(near_colour(at(0.7, 0.3), expected_bgr(config.colormap, range, 40)));
  // Plane elsewhere: cold, including the mirror position of the square (orientation: +x right, +z up).
  EXPECT_TRUE(near_colour(at(-1.0, 0.6), expected_bgr(config.colormap, range, 10)));
  EXPECT_TRUE(near_colour(at(1.0, -0.6), expected_bgr(config.colormap, range, 10)));
  EXPECT_TRUE(near_colour(at(0.0, 0.0), expected_bgr(config.colormap, range, 10)));
  // Outside the plane: background.
  EXPECT_TRUE(is_background(at(2.15, 0.0)));
  EXPECT_TRUE(is_background(at(0.0, 1.65)));
}

TEST_F(RendererTest, PerspectiveViewFromAGivenEyeProjectsThroughThePinhole) {
  const auto voxels = test::hot_square_before_plane();
  RenderConfig config;
  config.width_px = 1200;
  config.height_px = 800;
  config.eye_m = Eigen::Vector3d(0, -10, 0);
  config.target_m = Eigen::Vector3d(0, 0, 0);
  config.vertical_fov_deg = 30;
  config.range = mapio::TemperatureRange{0, 50};
  config.colormap = mapio::Colormap::kRainbow;
  const RenderSummary s = render_png(voxels, config, path("persp.png"));
  const cv::Mat img = cv::imread(path("persp.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_NEAR(s.target_distance_m, 10.0, 1e-9);
  const double f = 0.5 * s.fit_rect[3] / std::tan(15.0 * std::numbers::pi / 180.0);
  const double cx = s.fit_rect[0] + 0.5 * s.fit_rect[2], cy = s.fit_rect[1] + 0.5 * s.fit_rect[3];
  const auto at = [&](double x, double y, double z) {
    const double depth = y + 10.0;
    return img.at<cv::Vec3b>(int(std::floor(cy - f * z / depth)), int(std::floor(cx + f * x / depth)));
  };
  EXPECT_TRUE(near_colour(at(1.0, 0, 0.6), expected_bgr(config.colormap, *config.range, 40)));
  EXPECT_TRUE(near_colour(at(-1.0, 1, 0.6), expected_bgr(config.colormap, *config.range, 10)));
  EXPECT_TRUE(near_colour(at(1.0, 1, -0.6), expected_bgr(config.colormap, *config.range, 10)));
  EXPECT_TRUE(is_background(at(2.3, 1, 0)));
  // Perspective scale bar: true at the target's distance.
  EXPECT_NEAR(s.scale_bar_rect[2] / s.scale_bar_m, f / 10.0, 1.0 / s.scale_bar_m);
}

TEST_F(RendererTest, ColourBarShowsTheGradientAndScaleBarExists) {
  const auto voxels = test::hot_square_before_plane();
  const RenderConfig config = ortho_front();
  const RenderSummary s = render_png(voxels, config, path("legend.png"));
  const cv::Mat img = cv::imread(path("legend.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  const auto& bar = s.colour_bar_rect;
  ASSERT_GT(bar[3], 100);
  // Bar right of the view, inside the image.
  EXPECT_GE(bar[0], s.view_rect[0] + s.view_rect[2]);
  EXPECT_LE(bar[0] + bar[2], img.cols);
  const int x = bar[0] + bar[2] / 2;
  const auto bar_at = [&](double t01) {  // t01 = 1 at the top
    const int y = bar[1] + int(std::lround((1.0 - t01) * (bar[3] - 1)));
    return img.at<cv::Vec3b>(y, x);
  };
  for (double t : {0.02, 0.25, 0.5, 0.75, 0.98}) {
    const auto rgb = mapio::colour(config.colormap, t);
    EXPECT_TRUE(near_colour(bar_at(t), cv::Vec3b(rgb[2], rgb[1], rgb[0]), 4)) << "colour bar at " << t;
  }
  // The scale bar: black and white segments with a frame.
  const auto& sb = s.scale_bar_rect;
  ASSERT_GT(sb[2], 20);
  int dark = 0, light = 0;
  for (int xx = sb[0] + 2; xx < sb[0] + sb[2] - 2; ++xx) {
    const auto p = img.at<cv::Vec3b>(sb[1] + sb[3] / 2, xx);
    dark += p[0] < 60 && p[1] < 60 && p[2] < 60;
    light += p[0] > 200 && p[1] > 200 && p[2] > 200;
  }
  EXPECT_GT(dark, sb[2] / 3);
  EXPECT_GT(light, sb[2] / 3);
  // Text: the title and the tick labels leave dark pixels in the header and beside the bar.
  int title_ink = 0, label_ink = 0;
  for (int y = 0; y < s.view_rect[1]; ++y) {
    for (int xx = 0; xx < img.cols / 2; ++xx) title_ink += img.at<cv::Vec3b>(y, xx)[0] < 100;
  }
  for (int y = bar[1]; y < bar[1] + bar[3]; ++y) {
    for (int xx = bar[0] + bar[2] + 10; xx < img.cols; ++xx) label_ink += img.at<cv::Vec3b>(y, xx)[0] < 100;
  }
  EXPECT_GT(title_ink, 200);
  EXPECT_GT(label_ink, 60);
}

TEST_F(RendererTest, AutomaticPerspectiveViewFitsTheWholeCloud) {
  const auto voxels = test::hot_square_before_plane();
  for (const auto& [az, el] :
       std::vector<std::pair<double, double>>{{-60, 30}, {45, 10}, {0, 89}, {170, -20}}) {
    RenderConfig config;
    config.width_px = 800;
    config.height_px = 500;
    config.azimuth_deg = az;
    config.elevation_deg = el;
    config.show_info = false;
    RenderSummary s;
    const RenderedImage img = render_image(voxels, config, &s);
    ASSERT_EQ(img.bgr.size(), std::size_t(800 * 500 * 3));
    EXPECT_EQ(s.voxels_in_view, voxels.size()) << az << "/" << el;
    // Nothing touches the border of the part the camera is fitted to (all in view, with a margin) yet the
    // cloud fills a good part of it. (Below it, the scale bar and axes.)
    const auto& fr = s.fit_rect;
    int min_x = 1 << 30, max_x = -1, min_y = 1 << 30, max_y = -1;
    for (int y = s.view_rect[1]; y < fr[1] + fr[3]; ++y) {
      for (int x = s.view_rect[0]; x < s.view_rect[0] + s.view_rect[2]; ++x) {
        const uint8_t* p = &img.bgr[(std::size_t(y) * 800 + x) * 3];
        // This cloud's voxels are saturated or dark colours (the hot end, white, is inside the plane).
        if (!(p[0] > 150 && p[1] > 150 && p[2] > 150)) {
          min_x = std::min(min_x, x), max_x = std::max(max_x, x), min_y = std::min(min_y, y),
          max_y = std::max(max_y, y);
        }
      }
    }
    ASSERT_GE(max_x, 0) << az << "/" << el;
    EXPECT_GT(min_x, fr[0]) << az << "/" << el;
    EXPECT_LT(max_x, fr[0] + fr[2] - 1) << az << "/" << el;
    EXPECT_GT(min_y, fr[1]) << az << "/" << el;
    EXPECT_LT(max_y, fr[1] + fr[3] - 1) << az << "/" << el;
    const double fill = std::max(double(max_x - min_x) / fr[2], double(max_y - min_y) / fr[3]);
    EXPECT_GT(fill, 0.6) << az << "/" << el;
    EXPECT_GT(s.pixels_covered, 0u);
  }
}

TEST_F(RendererTest, RobustRangeByDefaultAndUniformCloudStillGetsABar) {
  std::vector<fusion::VoxelRecord> v;
  test::add_xz_rectangle(v, -1, 1, -1, 1, 0, 21.5f, 0.02f);
  RenderConfig config;
  config.width_px = 640;
  config.height_px = 400;
  RenderSummary s;
  render_image(v, config, &s);
  EXPECT_TRUE(s.range_robust);
  EXPECT_LT(s.range.min_c, 21.5);
  EXPECT_GT(s.range.max_c, 21.5);
  EXPECT_NEAR(s.range.max_c - s.range.min_c, 1.0, 1e-9);
}

TEST_F(RendererTest, EmptyOrUnusableInputFailsNamingThePath) {
  const std::string p = path("empty.png");
  try {
    render_png({}, RenderConfig{}, p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no voxels"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(p));
  std::vector<fusion::VoxelRecord> nan(10);
  for (auto& r : nan) r.position_m.setConstant(std::numeric_limits<float>::quiet_NaN());
  thermolio::test::expect_throw_naming([&] { render_png(nan, RenderConfig{}, p); }, "finite position");
  RenderConfig bad;
  bad.width_px = 10;
  thermolio::test::expect_throw_naming([&] { render_png(test::hot_square_before_plane(), bad, p); },
                                       "RenderConfig.width_px");
}

TEST_F(RendererTest, UnwritablePathFailsNamingIt) {
  const std::string p = path("no-such-folder/view.png");
  try {
    render_png(test::hot_square_before_plane(), ortho_front(), p);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}

TEST(RenderConfigTest, ValidateNamesTheField) {
  RenderConfig c;
  EXPECT_NO_THROW(c.validate());
  c.elevation_deg = 95;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = RenderConfig{};
  c.range = mapio::TemperatureRange{30, 20};
  thermolio::test::expect_throw_naming([&] { c.validate(); }, "RenderConfig.range");
  c = RenderConfig{};
  c.eye_m = Eigen::Vector3d(1, 2, 3);
  c.target_m = Eigen::Vector3d(1, 2, 3);
  EXPECT_THROW(c.validate(), std::invalid_argument);
  // The keys' own ranges (declared with the fields) and the rule on `up` that no key's range expresses.
  c = RenderConfig{};
  c.splat_scale = 0;
  thermolio::test::expect_throw_naming([&] { c.validate(); }, "RenderConfig.splat_scale");
  c = RenderConfig{};
  c.up = Eigen::Vector3d(0, std::numeric_limits<double>::quiet_NaN(), 1);
  thermolio::test::expect_throw_naming([&] { c.validate(); }, "RenderConfig.up");
  c.up = Eigen::Vector3d::Zero();
  thermolio::test::expect_throw_naming([&] { c.validate(); }, "RenderConfig.up");
}

}  // namespace
}  // namespace thermolio::render
