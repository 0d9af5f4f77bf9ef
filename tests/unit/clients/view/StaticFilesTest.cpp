#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "clients/view/StaticFiles.hpp"

namespace thermolio::view {
namespace {

namespace fs = std::filesystem;

class StaticFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = fs::temp_directory_path() / ("thermolio-static-" + std::to_string(getpid()));
    fs::remove_all(base_);
    fs::create_directories(base_ / "web" / "js");
    std::ofstream(base_ / "web" / "index.html") << "<html>app</html>";
    std::ofstream(base_ / "web" / "js" / "main.js") << "export {};";
    std::ofstream(base_ / "secret.txt") << "outside";
    fs::create_symlink(base_ / "secret.txt", base_ / "web" / "link.txt");
  }
  void TearDown() override { fs::remove_all(base_); }
  fs::path base_;
};

TEST_F(StaticFilesTest, ServesTheAppWithItsContentType) {
  StaticFiles files(base_ / "web");
  HttpResponse r = files.serve("/");
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.body, "<html>app</html>");
  EXPECT_EQ(r.content_type, "text/html; charset=utf-8");
  r = files.serve("/js/main.js");
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.content_type, "text/javascript; charset=utf-8");
  EXPECT_EQ(files.serve("/js/").status, 404);  // no index.html there
  EXPECT_EQ(files.serve("/missing.js").status, 404);
}

TEST_F(StaticFilesTest, RefusesEveryWayOutOfTheFolder) {
  StaticFiles files(base_ / "web");
  for (const char* path : {"/../secret.txt", "/js/../../secret.txt", "/%2e%2e/secret.txt",
                           "/%2E%2E%2Fsecret.txt", "/..%5csecret.txt", "/js\\..\\..\\secret.txt",
                           "/index.html%00.js", "relative.html", "/./index.html", "//etc/passwd"}) {
    const HttpResponse r = files.serve(path);
    EXPECT_EQ(r.status, 400) << path;
    EXPECT_EQ(r.body.find("outside"), std::string::npos) << path;
  }
  // A link inside the folder that points out of it is not followed.
  EXPECT_EQ(files.serve("/link.txt").status, 404);
}

TEST_F(StaticFilesTest, AFolderWithoutTheAppIsRefusedAtStart) {
  EXPECT_THROW(StaticFiles(base_ / "web" / "js"), std::runtime_error);
  EXPECT_THROW(StaticFiles(base_ / "nowhere"), std::runtime_error);
}

}  // namespace
}  // namespace thermolio::view
