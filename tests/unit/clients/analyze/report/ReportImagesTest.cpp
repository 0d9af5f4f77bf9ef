// The report's images: the projection its marks use (render::image_point lands on the voxel drawn there),
// the front view's direction, the anomaly's normal turned to the observer, and a histogram PNG read back by
// its header.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <vector>

#include "clients/analyze/report/ReportViews.hpp"
#include "clients/analyze/report/TemperatureHistogram.hpp"
#include "common/render/Renderer.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::analyze::report {
namespace {

// A 2 m x 2 m wall in the plane x = 5 (its normal along x), centred at (5, 0, 1), 2 cm voxels, warmer upwards.
std::vector<fusion::VoxelRecord> wall() {
  std::vector<fusion::VoxelRecord> v;
  for (int i = 0; i < 100; ++i) {
    for (int j = 0; j < 100; ++j) {
      fusion::VoxelRecord r;
      r.position_m = Eigen::Vector3f(5.0f, -1.0f + 0.02f * i, 0.02f * j);
      r.temperature_c = 20.0f + 0.05f * j;
      r.observations = 3;
      r.voxel_size_m = 0.02f;
      v.push_back(r);
    }
  }
  return v;
}

TEST(ImagePoint, LandsOnTheVoxelDrawnThereAndMovesWithThePoint) {
  const auto voxels = wall();
  render::RenderConfig c;
  c.width_px = 400;
  c.height_px = 300;
  c.azimuth_deg = 180;  // looking at the wall's face from -x
  c.elevation_deg = 10;
  render::RenderSummary s;
  const render::RenderedImage img = render::render_image(voxels, c, &s);
  const auto centre = render::image_point(s, Eigen::Vector3f(5.0f, 0.0f, 1.0f));
  ASSERT_TRUE(centre);
  const int u = static_cast<int>(centre->x()), v = static_cast<int>(centre->y());
  ASSERT_TRUE(u >= s.view_rect[0] && v >= s.view_rect[1] && u < s.view_rect[0] + s.view_rect[2] &&
              v < s.view_rect[1] + s.view_rect[3]);
  const std::size_t at = (static_cast<std::size_t>(v) * static_cast<std::size_t>(img.width_px) + u) * 3;
  EXPECT_FALSE(img.bgr[at] == 255 && img.bgr[at + 1] == 255 && img.bgr[at + 2] == 255) << "background at the wall";
  // Seen from -x, +y is to the left and +z up in the image.
  const auto left = render::image_point(s, Eigen::Vector3f(5.0f, 0.8f, 1.0f));
  const auto up = render::image_point(s, Eigen::Vector3f(5.0f, 0.0f, 1.8f));
  ASSERT_TRUE(left && up);
  EXPECT_LT(left->x(), centre->x() - 20);
  EXPECT_LT(up->y(), centre->y() - 20);
  // Behind the eye: none.
  EXPECT_FALSE(render::image_point(s, (s.camera.eye_m - 10.0f * s.camera.R_cam_world.row(2).transpose()).eval()));
}

TEST(ReportViews, FrontFacesTheTrajectoryAndNormalsTurnToTheObserver) {
  const auto voxels = wall();
  const std::vector<Eigen::Vector3d> walk{{2, -1, 1}, {2, 1, 1}};  // in front of the wall, on its -x side
  EXPECT_NEAR(front_azimuth_deg(voxels, walk), 180.0, 1.0);
  EXPECT_DOUBLE_EQ(front_azimuth_deg(voxels, {}), -90.0);
  anomaly::Anomaly a;
  a.centroid_m = {5, 0, 1};
  a.normal = {1, 0, 0};
  EXPECT_TRUE(observer_side_normal(a, walk).isApprox(Eigen::Vector3d(-1, 0, 0)));
  a.normal = {-1, 0, 0};
  EXPECT_TRUE(observer_side_normal(a, walk).isApprox(Eigen::Vector3d(-1, 0, 0)));
}

TEST(ReportViews, AnomalyViewsAreWrittenOverItsBackgroundRange) {
  const test::ScratchDir dir("report-views");
  const auto voxels = wall();
  AnomalyEntry e;
  e.id = 4;
  e.anomaly.centroid_m = {5, 0.2, 1.0};
  e.anomaly.normal = {1, 0, 0};
  e.anomaly.length_m = 0.3;
  e.anomaly.background_c = 22.0;
  e.anomaly.peak_delta_temperature_c = -2.0;
  const std::vector<Eigen::Vector3d> walk{{2, 0, 1}};
  render_anomaly_views(voxels, e, observer_side_normal(e.anomaly, walk), walk, dir.path(), "", ReportViewConfig{});
  ASSERT_TRUE(e.crop && e.close_up);
  EXPECT_TRUE(std::filesystem::file_size(e.crop->png) > 1000);
  EXPECT_TRUE(std::filesystem::file_size(e.close_up->png) > 1000);
  EXPECT_DOUBLE_EQ(e.view_range.min_c, 22.0 - 3.0);  // background +- 1.5 x peak
  EXPECT_DOUBLE_EQ(e.view_range.max_c, 22.0 + 3.0);
}

// Width and height from a PNG's IHDR chunk (bytes 16..23, big-endian).
std::pair<uint32_t, uint32_t> png_size(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  const std::vector<unsigned char> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (b.size() < 24 || b[1] != 'P' || b[12] != 'I' || b[15] != 'R') return {0, 0};
  const auto be = [&b](std::size_t i) { return uint32_t(b[i]) << 24 | uint32_t(b[i + 1]) << 16 | uint32_t(b[i + 2]) << 8 | b[i + 3]; };
  return {be(16), be(20)};
}

TEST(TemperatureHistogram, WritesAPngOfTheConfiguredSizeAndRefusesBadRanges) {
  const test::ScratchDir dir("report-hist");
  std::vector<float> t;
  for (int i = 0; i < 1000; ++i) t.push_back(20.0f + 0.01f * static_cast<float>(i % 300));
  HistogramConfig c;
  c.width_px = 700;
  c.height_px = 300;
  write_temperature_histogram(dir.file("h.png"), t, {19.0, 24.0}, "test", c);
  EXPECT_EQ(png_size(dir / "h.png"), (std::pair<uint32_t, uint32_t>{700, 300}));
  EXPECT_THROW(write_temperature_histogram(dir.file("x.png"), t, {24.0, 19.0}, "bad", c), std::invalid_argument);
  EXPECT_THROW(write_temperature_histogram(dir.file("no/such/x.png"), t, {19.0, 24.0}, "x", c), std::runtime_error);
}

}  // namespace
}  // namespace thermolio::analyze::report
