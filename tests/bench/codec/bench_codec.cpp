// bench_codec: size, speed and achieved error of the Draco thermal-cloud codec on synthetic but plausible
// inputs (SyntheticScenes.hpp). Prints tables; never fails on time. Single thread, median of several runs.
//
//   build-*/bin/bench_codec            # all cases
//   build-*/bin/bench_codec --quick    # fewer runs
// Times depend on the machine and its load; compare rows of one run, not runs of different days.
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "common/codec/ThermalCloudCodec.hpp"
#include "tests/bench/codec/SyntheticScenes.hpp"
#include "tests/unit/common/codec/CloudMatching.hpp"

namespace {

using namespace thermolio::codec;
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double elapsed_ms(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

struct CaseResult {
  EncodeReport report;
  double encode_ms = 0.0;  // median
  double decode_ms = 0.0;
  double encode_min_ms = 0.0;  // the least disturbed run, on a machine shared with others
  double decode_min_ms = 0.0;
  testing::AttributeErrors measured;
  std::size_t unmatched = 0;
  std::size_t ambiguous = 0;
};

CaseResult run_case(const ThermalCloud& cloud, const EncodeOptions& options, int runs) {
  CaseResult result;
  std::vector<double> encode_times, decode_times;
  EncodedCloud encoded;
  ThermalCloud decoded;
  for (int i = 0; i < runs; ++i) {
    auto t0 = Clock::now();
    encoded = encode(cloud, options);
    encode_times.push_back(elapsed_ms(t0));
    t0 = Clock::now();
    decoded = decode(encoded.bytes);
    decode_times.push_back(elapsed_ms(t0));
  }
  result.report = encoded.report;
  result.encode_ms = median(encode_times);
  result.decode_ms = median(decode_times);
  result.encode_min_ms = *std::min_element(encode_times.begin(), encode_times.end());
  result.decode_min_ms = *std::min_element(decode_times.begin(), decode_times.end());
  if (options.keep_order) {
    result.measured = testing::errors_by_index(cloud, decoded);
  } else {
    // Match within the guaranteed bound: the true source of each decoded point is always a candidate.
    const EncodeReport& r = encoded.report;
    const testing::MatchResult m =
        testing::match_points(cloud, decoded,
                              {r.position_m.max_error_bound, r.temperature_c.max_error_bound,
                               r.intensity.max_error_bound, r.time_s.max_error_bound});
    result.measured = m.max_error;
    result.unmatched = m.unmatched;
    result.ambiguous = m.ambiguous;
  }
  return result;
}

std::string bits_of(const EncodeReport& r) {
  // snprintf rather than string concatenation: GCC 12 at -O3 misreports the latter (-Wrestrict, PR 105329).
  char text[32];
  if (r.time_s.present) {
    std::snprintf(text, sizeof text, "%d/%d/%d/%d", r.position_m.quantisation_bits,
                  r.temperature_c.quantisation_bits, r.intensity.quantisation_bits,
                  r.time_s.quantisation_bits);
  } else {
    std::snprintf(text, sizeof text, "%d/%d/%d/-", r.position_m.quantisation_bits,
                  r.temperature_c.quantisation_bits, r.intensity.quantisation_bits);
  }
  return text;
}

void print_header() {
  std::printf("%-20s %-10s %7s %11s %13s %13s %6s %6s %7s %7s %5s %6s %s\n", "input", "method", "points",
              "bits p/T/I/t", "enc ms med/min", "dec ms med/min", "B/pt", "ratio", "pos mm", "T degC", "I",
              "t us", "precision met / err<=bound / unmatched / ambiguous");
}

void print_row(const char* input, const EncodeOptions& options, const CaseResult& c) {
  const EncodeReport& r = c.report;
  const bool within = c.measured.position_m <= r.position_m.max_error_bound &&
                      c.measured.temperature_c <= r.temperature_c.max_error_bound &&
                      c.measured.intensity <= r.intensity.max_error_bound &&
                      c.measured.time_s <= r.time_s.max_error_bound;
  char time_text[32] = "-";
  if (r.time_s.present) std::snprintf(time_text, sizeof time_text, "%.3f", c.measured.time_s * 1e6);
  char enc[32], dec[32];
  std::snprintf(enc, sizeof enc, "%.1f/%.1f", c.encode_ms, c.encode_min_ms);
  std::snprintf(dec, sizeof dec, "%.1f/%.1f", c.decode_ms, c.decode_min_ms);
  std::printf("%-20s %-10s %7u %11s %13s %13s %6.2f %6.2f %7.3f %7.4f %5.2f %6s %s / %s / %zu / %zu\n", input,
              options.keep_order ? "sequential" : "kd-tree", r.point_count, bits_of(r).c_str(), enc, dec,
              r.bytes_per_point(), r.compression_ratio(), c.measured.position_m * 1e3,
              c.measured.temperature_c, c.measured.intensity, time_text,
              r.all_precisions_met() ? "yes" : "NO", within ? "yes" : "NO", c.unmatched, c.ambiguous);
}

void print_bounds(const char* input, const EncodeReport& r) {
  std::printf("  %-20s guaranteed bounds: pos %.3f mm, T %.4f degC, I %.3f", input,
              r.position_m.max_error_bound * 1e3, r.temperature_c.max_error_bound,
              r.intensity.max_error_bound);
  if (r.time_s.present) std::printf(", t %.3f us", r.time_s.max_error_bound * 1e6);
  std::printf("  (extent pos %.2f m, T %.2f degC, I %.0f", r.position_m.extent, r.temperature_c.extent,
              r.intensity.extent);
  if (r.time_s.present) std::printf(", t %.3f s", r.time_s.extent);
  std::printf(")\n");
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const int scan_runs = quick ? 3 : 9;
  const int tile_runs = quick ? 1 : 5;

  const ThermalCloud scan = bench::livox_scan(100'000, false);
  const ThermalCloud scan_timed = bench::livox_scan(100'000, true);
  const ThermalCloud tile = bench::map_tile(500'000);

  std::printf("Draco thermal-cloud codec, defaults: 2 mm / 0.02 degC / intensity 1 / 1 us, speed %d\n",
              EncodeOptions{}.speed);
  std::printf(
      "raw = float32 columns (xyz + T + I = 20 B/pt, + time = 24 B/pt); errors measured by decoding\n");
  std::printf(
      "(kd-tree points matched back to the input within the bound), max |decoded - input| per value\n\n");

  // By default glibc hands the megabytes Draco frees back to the kernel after every call, and the next call
  // pays first-touch page faults for them again (very expensive on some VMs). Shown once as "cold"; the
  // rest runs with a heap that keeps its pages, as a daemon encoding every scan would.
  std::printf("cold heap (glibc defaults, page faults on every call):\n");
  print_header();
  for (const bool keep_order : {false, true}) {
    EncodeOptions o;
    o.keep_order = keep_order;
    print_row("scan 100k", o, run_case(scan, o, scan_runs));
  }
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  std::printf("\nwarm heap (M_TRIM_THRESHOLD / M_MMAP_THRESHOLD raised):\n");
  print_header();
  std::vector<std::pair<const char*, EncodeReport>> bounds;
  for (const bool keep_order : {false, true}) {
    EncodeOptions o;
    o.keep_order = keep_order;
    for (const auto& [name, cloud, runs] :
         {std::tuple{"scan 100k", &scan, scan_runs}, std::tuple{"scan 100k + time", &scan_timed, scan_runs},
          std::tuple{"map tile 500k (4 m)", &tile, tile_runs}}) {
      const CaseResult c = run_case(*cloud, o, runs);
      print_row(name, o, c);
      if (!keep_order) bounds.emplace_back(name, c.report);
    }
  }
  std::printf("\n");
  for (const auto& [name, report] : bounds) print_bounds(name, report);

  std::printf("\nDraco speed (kd-tree, scan 100k + time):\n");
  print_header();
  for (const int speed : {0, 2, 4, 5, 6, 8, 10}) {
    EncodeOptions o;
    o.speed = speed;
    char name[32];
    std::snprintf(name, sizeof name, "speed %d", speed);
    print_row(name, o, run_case(scan_timed, o, scan_runs));
  }
  std::printf("\nDraco speed (sequential, scan 100k + time):\n");
  print_header();
  for (const int speed : {0, 5, 10}) {
    EncodeOptions o;
    o.speed = speed;
    o.keep_order = true;
    char name[32];
    std::snprintf(name, sizeof name, "speed %d", speed);
    print_row(name, o, run_case(scan_timed, o, scan_runs));
  }
  return 0;
}
