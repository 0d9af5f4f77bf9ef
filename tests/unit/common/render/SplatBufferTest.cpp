// Splat coverage against its definition (pixels whose centre lies within the splat), the z-test, the
// border clipping, and hole filling (pinholes close; edges and real gaps stay).
#include <gtest/gtest.h>

#include <cmath>

#include "common/render/HoleFilling.hpp"
#include "common/render/SplatBuffer.hpp"

namespace thermolio::render {
namespace {

int covered(const SplatBuffer& b) {
  int n = 0;
  for (uint32_t id : b.indices()) n += id != SplatBuffer::kEmpty;
  return n;
}

TEST(SplatBufferTest, SmallSplatCoversThePixelItFallsIn) {
  SplatBuffer b(10, 10);
  b.splat(3.9f, 7.2f, 1.0f, 1.0f, 5);
  EXPECT_EQ(covered(b), 1);
  EXPECT_EQ(b.index(3, 7), 5u);
  b.splat(-0.5f, 3.0f, 1.0f, 1.0f, 6);  // outside: ignored
  b.splat(10.0f, 3.0f, 1.0f, 1.0f, 6);
  EXPECT_EQ(covered(b), 1);
}

TEST(SplatBufferTest, DiscCoversExactlyThePixelCentresWithinItsRadius) {
  for (float d : {3.0f, 5.5f, 11.0f, 24.0f}) {
    SplatBuffer b(64, 64);
    const float u = 31.3f, v = 30.8f;
    b.splat(u, v, 2.0f, d, 1);
    int expected = 0;
    for (int y = 0; y < 64; ++y) {
      for (int x = 0; x < 64; ++x) {
        const float dx = x + 0.5f - u, dy = y + 0.5f - v;
        const bool inside = dx * dx + dy * dy <= 0.25f * d * d;
        expected += inside;
        EXPECT_EQ(b.index(x, y) != SplatBuffer::kEmpty, inside) << "d " << d << " at " << x << "," << y;
      }
    }
    EXPECT_EQ(covered(b), expected);
    EXPECT_NEAR(expected, M_PI * 0.25 * d * d, 0.15 * M_PI * 0.25 * d * d);
  }
}

TEST(SplatBufferTest, NearerWinsInAnyOrderAndBordersClip) {
  SplatBuffer b(20, 20);
  b.splat(10, 10, 5.0f, 9.0f, 1);
  b.splat(10, 10, 2.0f, 5.0f, 2);
  b.splat(10, 10, 9.0f, 15.0f, 3);
  EXPECT_EQ(b.index(10, 10), 2u);
  EXPECT_FLOAT_EQ(b.depth_m(10, 10), 2.0f);
  EXPECT_EQ(b.index(10, 6), 1u);  // outside the nearest, inside the middle one
  EXPECT_EQ(b.index(10, 3), 3u);
  SplatBuffer edge(8, 8);
  edge.splat(0.2f, 7.9f, 1.0f, 30.0f, 4);  // mostly outside: the inside part only, no crash
  EXPECT_GT(covered(edge), 0);
  edge.splat(-100.0f, -100.0f, 1.0f, 30.0f, 5);
  for (uint32_t id : edge.indices()) EXPECT_NE(id, 5u);
}

TEST(HoleFillingTest, PinholesCloseEdgesAndGapsStay) {
  const int n = 40;
  SplatBuffer b(n, n);
  // A plane at 5 m on the left 30 columns, with a 1-pixel hole, a 2-pixel hole, a 6x6 gap, and a pixel
  // showing a surface far behind.
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < 30; ++x) {
      const bool hole =
          (x == 5 && y == 5) || (y == 12 && (x == 8 || x == 9)) || (x >= 15 && x < 21 && y >= 15 && y < 21);
      if (!hole) b.set(x, y, 5.0f, static_cast<uint32_t>(y * n + x));
    }
  }
  b.set(10, 30, 50.0f, 9999);
  std::vector<fusion::VoxelRecord> voxels(n * n + 10000);
  for (auto& v : voxels) v.voxel_size_m = 0.01f;
  ViewCamera cam;
  cam.projection = RenderConfig::Projection::kOrthographic;
  cam.pixels_per_m = 100;  // 1 cm a pixel
  fill_holes(b, voxels, cam);
  EXPECT_NE(b.index(5, 5), SplatBuffer::kEmpty);
  EXPECT_NE(b.index(8, 12), SplatBuffer::kEmpty);
  EXPECT_NE(b.index(9, 12), SplatBuffer::kEmpty);
  EXPECT_FLOAT_EQ(b.depth_m(10, 30), 5.0f);         // the far pixel now shows the near surface
  EXPECT_EQ(b.index(17, 17), SplatBuffer::kEmpty);  // the gap's inside stays open
  EXPECT_EQ(b.index(18, 18), SplatBuffer::kEmpty);
  for (int y = 0; y < n; ++y) EXPECT_EQ(b.index(30, y), SplatBuffer::kEmpty) << y;  // the edge does not grow
}

}  // namespace
}  // namespace thermolio::render
