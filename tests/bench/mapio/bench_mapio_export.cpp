// Export throughput: a synthetic map of N voxels (default 1 000 000) written to PLY, PCD, LAS and CSV (with
// the iron colormap) and read back with read_ply; prints seconds, voxels/s and bytes/voxel per format.
//   build/bin/bench_mapio_export [voxels] [out_dir=/tmp]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "common/mapio/CloudWriter.hpp"
#include "common/mapio/PlyReader.hpp"

using thermolio::fusion::VoxelRecord;
namespace mapio = thermolio::mapio;

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1'000'000;
  const std::string dir = argc > 2 ? argv[2] : "/tmp";
  std::vector<VoxelRecord> voxels(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& v = voxels[i];
    v.position_m = Eigen::Vector3f(0.02f * (i % 1000), 0.02f * ((i / 1000) % 1000), 0.02f * (i / 1'000'000));
    v.temperature_c = 15.0f + 10.0f * static_cast<float>((i * 2654435761u) % 1000) / 1000.0f;
    v.temperature_std_c = 0.1f;
    v.temperature_min_c = v.temperature_c - 0.2f;
    v.temperature_max_c = v.temperature_c + 0.2f;
    v.observations = 1 + static_cast<uint32_t>(i % 17);
    v.first_ns = 1'765'683'163'000'000'000 + static_cast<int64_t>(i) * 1000;
    v.last_ns = v.first_ns + 5'000'000'000;
    v.voxel_size_m = 0.02f;
  }
  const mapio::ExportOptions options{.colormap = mapio::Colormap::kIron};
  std::printf("%zu voxels, iron colormap\n%-6s %10s %14s %12s\n", n, "format", "seconds", "voxels/s",
              "bytes/voxel");
  for (const char* ext : {"ply", "pcd", "las", "csv"}) {
    const std::string path = dir + "/bench_mapio_export." + ext;
    const auto t0 = std::chrono::steady_clock::now();
    mapio::write_cloud(path, voxels, options);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double bytes = static_cast<double>(std::filesystem::file_size(path));
    std::printf("%-6s %10.3f %14.0f %12.1f\n", ext, s, n / s, bytes / std::max<std::size_t>(n, 1));
    if (std::string(ext) == "ply") {
      const auto r0 = std::chrono::steady_clock::now();
      const auto back = mapio::read_ply(path);
      const double rs = std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
      std::printf("%-6s %10.3f %14.0f %12s  (read_ply, %zu voxels)\n", "ply-rd", rs, back.size() / rs, "",
                  back.size());
    }
    std::filesystem::remove(path);
  }
}
