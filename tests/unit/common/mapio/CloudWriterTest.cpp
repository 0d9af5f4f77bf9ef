#include <gtest/gtest.h>

#include "common/mapio/CloudWriter.hpp"
#include "common/mapio/PlyReader.hpp"
#include "tests/unit/common/mapio/TestVoxels.hpp"

namespace thermolio::mapio {
namespace {

using test::make_voxels;
using test::TempDir;

TEST(CloudWriter, PicksTheFormatByExtension) {
  TempDir dir;
  const auto voxels = make_voxels(5);
  write_cloud(dir.file("a.ply"), voxels);
  write_cloud(dir.file("b.PCD"), voxels);
  write_cloud(dir.file("c.las"), voxels);
  write_cloud(dir.file("d.csv"), voxels);
  EXPECT_EQ(read_ply(dir.file("a.ply")).size(), 5u);
  EXPECT_EQ(test::read_text(dir.file("b.PCD")).find("# .PCD"), 0u);
  EXPECT_EQ(test::read_text(dir.file("c.las")).substr(0, 4), "LASF");
  EXPECT_EQ(test::read_text(dir.file("d.csv")).rfind("x_m,y_m,z_m,", 0), 0u);
  EXPECT_FALSE(std::filesystem::exists(dir.file("a.ply.tmp")));
  EXPECT_TRUE(is_cloud_extension_supported("x/map.Las"));
  EXPECT_FALSE(is_cloud_extension_supported("x.ply/map"));
}

TEST(CloudWriter, UnknownExtensionNamesThePath) {
  TempDir dir;
  for (const std::string name : {"map.xyz", "map", "dir.ply/map"}) {
    const std::string path = dir.file(name);
    try {
      write_cloud(path, make_voxels(2));
      ADD_FAILURE() << "no exception for " << path;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(".ply, .pcd, .las, .csv"), std::string::npos) << e.what();
    }
  }
}

TEST(CloudWriter, UnwritableDirectoryThrowsRuntimeErrorNamingThePath) {
  for (const std::string path : {"/nonexistent/x.ply", "/nonexistent/x.las", "/nonexistent/x.csv"}) {
    try {
      write_cloud(path, make_voxels(2));
      ADD_FAILURE() << "no exception for " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace thermolio::mapio
