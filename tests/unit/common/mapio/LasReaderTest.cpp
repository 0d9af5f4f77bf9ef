// Our LAS files read by an independent reader: the LAS parser of the `copc` npm package
// (tests/las-reader/read-las.mjs), run with node; needs `npm ci --prefix tests/las-reader`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/mapio/LasWriter.hpp"
#include "tests/unit/common/mapio/TestVoxels.hpp"
#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::mapio {
namespace {

using test::make_voxels;
using test::TempDir;

std::string las_reader_dir() { return thermolio::test::source_path("tests/las-reader"); }

nlohmann::json read_with_copc(const TempDir& dir, const std::string& las) {
  if (!std::filesystem::exists(las_reader_dir() + "/node_modules/copc")) {
    ADD_FAILURE()
        << "copc is not installed: run `npm ci --prefix tests/las-reader` (deploy/install-deps.sh does)";
    return {};
  }
  std::string out;
  const int status =
      test::run("node '" + las_reader_dir() + "/read-las.mjs' '" + las + "'", out, dir.file("copc.json"));
  if (status != 0) {
    ADD_FAILURE() << "read-las.mjs failed (" << status << "): " << out;
    return {};
  }
  return nlohmann::json::parse(out);
}

void check_file(bool rgb) {
  TempDir dir;
  const auto voxels = make_voxels();
  const std::string path = dir.file("map.las");
  ExportOptions options;
  if (rgb) options.colormap = Colormap::kIron;
  write_las(path, voxels, options);
  const nlohmann::json j = read_with_copc(dir, path);
  ASSERT_FALSE(j.is_null());

  const auto& h = j["header"];
  EXPECT_EQ(h["fileSignature"], "LASF");
  EXPECT_EQ(h["majorVersion"], 1);
  EXPECT_EQ(h["minorVersion"], 4);
  EXPECT_EQ(h["headerLength"], 375);
  EXPECT_EQ(h["globalEncoding"], 17);
  EXPECT_EQ(h["pointDataRecordFormat"], rgb ? 7 : 6);
  EXPECT_EQ(h["pointDataRecordLength"], (rgb ? 36 : 30) + 36);
  EXPECT_EQ(h["pointCount"], voxels.size());
  EXPECT_EQ(h["pointCountByReturn"][0], voxels.size());
  EXPECT_EQ(h["vlrCount"], 2);
  EXPECT_EQ(h["evlrCount"], 0);
  EXPECT_EQ(j["fileBytes"], h["pointDataOffset"].get<std::size_t>() +
                                voxels.size() * h["pointDataRecordLength"].get<std::size_t>());
  const double scale = h["scale"][0];
  EXPECT_EQ(scale, 0.0001);

  ASSERT_EQ(j["vlrs"].size(), 2u);
  EXPECT_EQ(j["vlrs"][0]["userId"], "LASF_Projection");
  EXPECT_EQ(j["vlrs"][0]["recordId"], 2112);
  EXPECT_EQ(j["vlrs"][1]["userId"], "LASF_Spec");
  EXPECT_EQ(j["vlrs"][1]["recordId"], 4);
  EXPECT_NE(j["wkt"].get<std::string>().find("LOCAL_CS["), std::string::npos);

  const std::vector<std::tuple<std::string, std::string, int>> expected_extra = {
      {"temperature_c", "float", 4},     {"temperature_std_c", "float", 4}, {"temperature_min_c", "float", 4},
      {"temperature_max_c", "float", 4}, {"observations", "unsigned", 4},   {"first_gps_time", "float", 8},
      {"session", "unsigned", 4},        {"voxel_size_m", "float", 4}};
  ASSERT_EQ(j["extraBytes"].size(), expected_extra.size());
  for (std::size_t k = 0; k < expected_extra.size(); ++k) {
    EXPECT_EQ(j["extraBytes"][k]["name"], std::get<0>(expected_extra[k]));
    EXPECT_EQ(j["extraBytes"][k]["type"], std::get<1>(expected_extra[k]));
    EXPECT_EQ(j["extraBytes"][k]["length"], std::get<2>(expected_extra[k]));
  }

  const auto& points = j["points"];
  ASSERT_EQ(points.size(), voxels.size());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  const auto range = robust_range(voxels);
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    const auto& p = points[i];
    const auto& v = voxels[i];
    const Eigen::Vector3d xyz(p["X"].get<double>(), p["Y"].get<double>(), p["Z"].get<double>());
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(xyz[a], v.position_m[a], scale / 2 + 1e-6) << "point " << i << " axis " << a;
    lo = lo.cwiseMin(xyz);
    hi = hi.cwiseMax(xyz);
    EXPECT_EQ(p["temperature_c"].get<float>(), v.temperature_c) << i;
    EXPECT_EQ(p["temperature_std_c"].get<float>(), v.temperature_std_c) << i;
    EXPECT_EQ(p["temperature_min_c"].get<float>(), v.temperature_min_c) << i;
    EXPECT_EQ(p["temperature_max_c"].get<float>(), v.temperature_max_c) << i;
    EXPECT_EQ(p["observations"].get<uint32_t>(), v.observations) << i;
    EXPECT_EQ(p["session"].get<uint32_t>(), v.session_index) << i;
    EXPECT_EQ(p["voxel_size_m"].get<float>(), v.voxel_size_m) << i;
    // GPS time: the last observation; the extra field: the first. Adjusted standard GPS time computed here
    // from the published offset (GPS = UTC + 18 s since 2017; the GPS epoch is Unix 315964800).
    auto expected_gps = [](int64_t ns) {
      if (ns < 1'483'228'800LL * 1'000'000'000)
        return adjusted_standard_gps_time_s(ns);  // checked in LasTest
      return ns * 1e-9 - 315'964'800 + 18 - 1e9;
    };
    EXPECT_NEAR(p["GpsTime"].get<double>(), expected_gps(v.last_ns), 1e-6) << i;
    EXPECT_NEAR(p["first_gps_time"].get<double>(), expected_gps(v.first_ns), 1e-6) << i;
    EXPECT_EQ(p["Intensity"], 0);
    EXPECT_EQ(p["ReturnNumber"], 1);
    EXPECT_EQ(p["NumberOfReturns"], 1);
    EXPECT_EQ(p["Classification"], 0);
    EXPECT_EQ(p["PointSourceId"], v.session_index <= 65535 ? v.session_index : 0) << i;
    if (rgb) {
      const auto c = colour(Colormap::kIron, range_fraction(range, v.temperature_c));
      EXPECT_EQ(p["Red"], c[0] * 257) << i;
      EXPECT_EQ(p["Green"], c[1] * 257) << i;
      EXPECT_EQ(p["Blue"], c[2] * 257) << i;
    } else {
      EXPECT_FALSE(p.contains("Red"));
    }
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(h["min"][a].get<double>(), lo[a], 1e-9);
    EXPECT_NEAR(h["max"][a].get<double>(), hi[a], 1e-9);
  }
}

TEST(LasIndependentReader, CopcReadsFormat6WithExtraBytes) { check_file(false); }
TEST(LasIndependentReader, CopcReadsFormat7WithColours) { check_file(true); }

TEST(LasIndependentReader, CopcReadsAnEmptyMap) {
  TempDir dir;
  const std::string path = dir.file("empty.las");
  write_las(path, {});
  const nlohmann::json j = read_with_copc(dir, path);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["header"]["pointCount"], 0);
  EXPECT_EQ(j["points"].size(), 0u);
  EXPECT_EQ(j["extraBytes"].size(), 8u);
}

}  // namespace
}  // namespace thermolio::mapio
