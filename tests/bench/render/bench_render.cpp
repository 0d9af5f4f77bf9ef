// bench_render: time render_png on a synthetic inspection site (SyntheticMap.hpp, ~5 M voxels at 2 cm)
// for the views the demo and reports use; prints one line per view with the stages' times. Writes the PNGs
// into --out so they can be looked at.
//   bench_render [--spacing-m 0.02] [--out DIR] [--width-px 1600] [--height-px 1000] [--repeat 3]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "common/render/Renderer.hpp"
#include "tests/bench/render/SyntheticMap.hpp"

using namespace thermolio;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  float spacing_m = 0.02f;
  std::string out_dir = "bench-render";
  int width = 1600, height = 1000, repeat = 3;
  for (int i = 1; i < argc; ++i) {
    const auto value = [&](const char* name) -> const char* {
      if (std::strcmp(argv[i], name) != 0) return nullptr;
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", name);
        std::exit(2);
      }
      return argv[++i];
    };
    if (const char* v = value("--spacing-m")) {
      spacing_m = std::strtof(v, nullptr);
    } else if (const char* v2 = value("--out")) {
      out_dir = v2;
    } else if (const char* v3 = value("--width-px")) {
      width = std::atoi(v3);
    } else if (const char* v4 = value("--height-px")) {
      height = std::atoi(v4);
    } else if (const char* v5 = value("--repeat")) {
      repeat = std::max(1, std::atoi(v5));
    } else {
      std::fprintf(stderr,
                   "usage: bench_render [--spacing-m 0.02] [--out DIR] [--width-px 1600] "
                   "[--height-px 1000] [--repeat 3]\n");
      return 2;
    }
  }
  if (!(spacing_m >= 0.002f && spacing_m <= 1.0f)) {
    std::fprintf(stderr, "--spacing-m must be in [0.002, 1]\n");
    return 2;
  }
  std::filesystem::create_directories(out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<fusion::VoxelRecord> voxels = render::bench::site_map(spacing_m);
  const double gen_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("synthetic site: %zu voxels at %.3f m (generated in %.1f s), image %dx%d, median of %d runs\n",
              voxels.size(), spacing_m, gen_s, width, height, repeat);

  struct View {
    const char* name;
    render::RenderConfig config;
  };
  std::vector<View> views;
  render::RenderConfig base;
  base.width_px = width;
  base.height_px = height;
  {
    View v{"perspective", base};
    v.config.title = "Synthetic inspection site";
    views.push_back(v);
  }
  {
    View v{"ortho-front", base};
    v.config.projection = render::RenderConfig::Projection::kOrthographic;
    v.config.azimuth_deg = -90;
    v.config.elevation_deg = 0;
    v.config.title = "Facade, orthographic front view";
    views.push_back(v);
  }
  {
    View v{"ortho-top", base};
    v.config.projection = render::RenderConfig::Projection::kOrthographic;
    v.config.azimuth_deg = -90;
    v.config.elevation_deg = 90;
    v.config.title = "Plan view";
    views.push_back(v);
  }
  {
    View v{"close-up", base};
    v.config.eye_m = Eigen::Vector3d(4, 7, 4);
    v.config.target_m = Eigen::Vector3d(7, 15, 6);
    v.config.title = "Close-up of the facade (large splats)";
    views.push_back(v);
  }
  std::printf("%-12s %9s %9s %9s %9s %9s %9s %9s %9s %10s\n", "view", "total_ms", "fit_ms", "range_ms",
              "splat_ms", "shade_ms", "annot_ms", "png_ms", "in_view", "covered_%");
  for (const View& v : views) {
    const std::string path = out_dir + "/" + v.name + ".png";
    std::vector<double> total, fit, range, splat, shade, annot, png;
    render::RenderSummary s;
    for (int r = 0; r < repeat; ++r) {
      const auto a = std::chrono::steady_clock::now();
      s = render::render_png(voxels, v.config, path);
      total.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
      fit.push_back(s.fit_ms);
      range.push_back(s.range_ms);
      splat.push_back(s.splat_ms);
      shade.push_back(s.shade_ms);
      annot.push_back(s.annotate_ms);
      png.push_back(s.encode_ms);
    }
    const double view_px = static_cast<double>(s.view_rect[2]) * s.view_rect[3];
    std::printf("%-12s %9.0f %9.0f %9.0f %9.0f %9.0f %9.0f %9.0f %9zu %10.1f\n", v.name, median(total),
                median(fit), median(range), median(splat), median(shade), median(annot), median(png),
                s.voxels_in_view, 100.0 * static_cast<double>(s.pixels_covered) / view_px);
  }
  std::printf("PNGs in %s/\n", out_dir.c_str());
  return 0;
}
