#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <future>

#include "clients/view/ApiRouter.hpp"
#include "common/mapio/PlyReader.hpp"
#include "tests/unit/clients/view/ViewSamples.hpp"

namespace thermolio::view {
namespace {

namespace fs = std::filesystem;
using test::TileSample;
using test::wall_voxels;

class ApiRouterTest : public ::testing::Test {
 protected:
  ApiRouterTest() {
    web_ = fs::temp_directory_path() / ("thermolio-api-" + std::to_string(getpid()));
    fs::create_directories(web_);
    std::ofstream(web_ / "index.html") << "<html></html>";
    files_.emplace(web_);
    router_.emplace(hub_, *files_, nullptr, [] { return nlohmann::json{{"mode", "recording"}}; });
  }
  ~ApiRouterTest() override {
    router_.reset();
    fs::remove_all(web_);
  }
  HttpResponse call(const std::string& method, const std::string& target, const std::string& body = {}) {
    std::promise<HttpResponse> answer;
    router_->handle({method, target, "", body}, [&](HttpResponse r) { answer.set_value(std::move(r)); });
    auto f = answer.get_future();
    EXPECT_EQ(f.wait_for(std::chrono::seconds(30)), std::future_status::ready) << target;
    return f.get();
  }
  fs::path web_;
  Hub hub_;
  std::optional<StaticFiles> files_;
  std::optional<ApiRouter> router_;
};

TEST_F(ApiRouterTest, AnswersTheApiAndTheFiles) {
  EXPECT_EQ(call("GET", "/").body, "<html></html>");
  EXPECT_EQ(nlohmann::json::parse(call("GET", "/api/session").body)["mode"], "recording");
  EXPECT_EQ(nlohmann::json::parse(call("GET", "/api/rigs").body), nlohmann::json::array());
  EXPECT_TRUE(nlohmann::json::parse(call("GET", "/api/clients").body).is_array());
}

TEST_F(ApiRouterTest, RefusesUnknownVerbsMethodsAndPathsAsJsonErrors) {
  const std::vector<std::tuple<std::string, std::string, int>> cases{
      {"GET", "/api/nothing", 404},
      {"GET", "/api/rigs/rig-a/erase", 404},
      {"GET", "/api/rigs//command", 404},
      {"DELETE", "/api/rigs", 405},
      {"POST", "/index.html", 405},
      {"GET", "/api/rigs/rig-a/command", 405},
      {"POST", "/api/rigs/rig-a/command", 403},  // a recording: no commands at all
      {"GET", "/api/rigs/nobody/model.ply", 404},
      {"GET", "/..%2f..%2fetc/passwd", 400},
  };
  for (const auto& [method, target, status] : cases) {
    const HttpResponse r = call(method, target, R"({"verb":"start"})");
    EXPECT_EQ(r.status, status) << method << " " << target;
    const nlohmann::json j = nlohmann::json::parse(r.body, nullptr, false);
    ASSERT_TRUE(j.is_object()) << target;
    EXPECT_TRUE(j.contains("error")) << target;
  }
}

TEST_F(ApiRouterTest, TheModelDownloadIsTheRigsTilesAsPly) {
  const auto a = wall_voxels(0.0f, 40, 10.0f), b = wall_voxels(8.0f, 25, 30.0f);
  TileSample ta(0, 0, 0, 1, a), tb(2, 0, 0, 1, b);
  hub_.on_tile(ta.msg, {});
  hub_.on_tile(tb.msg, {});
  const HttpResponse r = call("GET", "/api/rigs/rig-a/model.ply");
  ASSERT_EQ(r.status, 200) << r.body;
  const mapio::PlyCloud ply = mapio::parse_ply(
      std::span(reinterpret_cast<const std::uint8_t*>(r.body.data()), r.body.size()), "model.ply");
  const std::vector<fusion::VoxelRecord>& voxels = ply.voxels;
  ASSERT_EQ(voxels.size(), a.size() + b.size());
  // The codec reorders voxels: compare the temperature sums (0.01 degC quantisation each).
  double expected = 0, got = 0;
  for (const auto* set : {&a, &b})
    for (const auto& v : *set) expected += v.temperature_c;
  for (const auto& v : voxels) got += v.temperature_c;
  EXPECT_NEAR(got, expected, 0.01 * double(voxels.size()));
}

}  // namespace
}  // namespace thermolio::view
