// How many 640x512 frames a second one thread turns from per-pixel scene samples into noisy 16-bit DN,
// against the camera's 50 Hz. Three scenes: a blackbody wall (one radiance look-up per pixel), a building
// with emissivity 0.92 reflecting the surroundings (two look-ups), and the same with FPN and drift on.
// Temperatures vary per pixel so the look-ups do not hit one cache line.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "sim/thermal/ThermalImager.hpp"
#include "tests/bench/BenchSupport.hpp"

using namespace thermolio::sim;

namespace {

using thermolio::bench::load_average;
using thermolio::bench::thread_cpu_s;

struct Result {
  double frames_per_s;      // wall clock
  double frames_per_cpu_s;  // this thread's CPU time: what the code costs, even on a loaded machine
  double checksum;
};

Result run(ThermalImager& imager, const std::vector<SceneSample>& scene, double seconds) {
  std::vector<std::uint16_t> frame(imager.pixel_count());
  double checksum = 0;
  int frames = 0;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start_s = thread_cpu_s();
  double elapsed_s = 0;
  while (elapsed_s < seconds) {
    imager.render(scene, frames * 0.02, frame);
    checksum += frame[static_cast<std::size_t>(frames) * 7919 % frame.size()];
    ++frames;
    elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return {frames / elapsed_s, frames / (thread_cpu_s() - cpu_start_s), checksum};
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 3.0;
  constexpr double kCameraRateHz = 50.0;
  ThermalImagerConfig config;  // 640 x 512, NETD 35 mK, 16 bits
  const std::size_t pixels = static_cast<std::size_t>(config.width_px) * config.height_px;

  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> wall_c(-10.0, 60.0), surroundings_c(-40.0, 30.0);
  std::vector<SceneSample> blackbody(pixels), grey(pixels);
  for (std::size_t i = 0; i < pixels; ++i) {
    blackbody[i] = {wall_c(rng), 1.0, 0.0};
    grey[i] = {wall_c(rng), 0.92, surroundings_c(rng)};
  }

  ThermalImager plain(config);
  auto drifting = config;
  drifting.fpn_sigma_dn = 4.0;
  drifting.offset_drift_dn_per_min = 2.0;
  ThermalImager with_fpn(drifting);

  std::printf("bench_thermal_imager: %d x %d, NETD %.0f mK, %d bits, one thread, %.1f s per case\n",
              config.width_px, config.height_px, config.netd_mk, config.bits, seconds);
  std::printf("  %-48s %10s %10s %10s %12s\n", "scene", "frames/s", "frames/cpu-s", "ns/pixel", "x 50 Hz");
  const struct {
    const char* name;
    ThermalImager* imager;
    const std::vector<SceneSample>* scene;
  } cases[] = {{"blackbody (1 look-up), noise", &plain, &blackbody},
               {"grey eps 0.92 + reflection (2 look-ups), noise", &plain, &grey},
               {"grey + reflection, noise, FPN, drift", &with_fpn, &grey}};
  double checksum = 0;
  for (const auto& c : cases) {
    const Result r = run(*c.imager, *c.scene, seconds);
    checksum += r.checksum;
    std::printf("  %-48s %10.1f %12.1f %10.2f %12.2f\n", c.name, r.frames_per_s, r.frames_per_cpu_s,
                1e9 / (r.frames_per_cpu_s * pixels), r.frames_per_cpu_s / kCameraRateHz);
  }
  std::printf(
      "  ns/pixel and x 50 Hz from CPU time; frames/s is wall clock (lower when the machine is loaded:\n"
      "  load average %s)\n  (checksum %g)\n",
      load_average().c_str(), checksum);
  return 0;
}
