// bench_dds_latency: round-trip latency through our DDS layer, next to Cyclone's own ddsperf.
//
// Ours: this process (ping) writes a Blob on thermolio/bench/ping; a second process, this program
// started again with --role pong, takes it and writes it back on thermolio/bench/pong. Ping measures on
// its steady clock from just before the write to just after the take of the reply. Both sides are
// common/dds's own Writer<Blob> and Reader<Blob> (waiting with Reader::wait, taking with Reader::take or,
// with --take reuse, Reader::take_reusing) on the topics of BlobEndpoints.hpp. Baseline: `ddsperf pong`
// and `ddsperf ping size N` in two processes with the same profile and domain. Both: reliable, keep
// last 1, waitset-triggered.
//
// Sizes are serialized sample bytes (CDR body, without the 4-byte encapsulation header), which is also
// what ddsperf's "size" counts, so both move the same bytes per round trip.
#include <dds/ddsc/dds_statistics.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "common/dds/Participant.hpp"
#include "common/dds/Reader.hpp"
#include "common/dds/Writer.hpp"
#include "tests/bench/dds/BlobEndpoints.hpp"
#include "tests/bench/dds/Ddsperf.hpp"
#include "tests/bench/dds/LatencyStats.hpp"
#include "tests/bench/dds/Process.hpp"

namespace thermolio::bench {
namespace {

using Clock = std::chrono::steady_clock;

constexpr uint64_t kStopSeq = UINT64_MAX;
// XCDR1 body of a Blob without payload: id 4, padding to 8, seq 8, t_ns 8, sequence length 4.
constexpr uint32_t kBlobFixedBytes = 28;
constexpr double kTargetRatio = 1.3;

struct Options {
  std::string role = "ping";
  uint32_t domain_id = 220;  // above the ranges the DDS tests draw from (1..200)
  // The source tree's loopback profile when THERMOLIO_SOURCE_DIR says where the tree is (run.sh passes
  // --dds-profile itself); else empty: CYCLONEDDS_URI as it is.
  std::string profile = [] {
    const char* dir = std::getenv("THERMOLIO_SOURCE_DIR");
    return dir && *dir ? std::string(dir) + "/deploy/cyclonedds/loopback.xml" : std::string();
  }();
  std::vector<uint32_t> sample_bytes{1024, 204800};
  std::vector<uint32_t> round_trips{20000, 3000};  // measured, per size, after the warm-up
  uint32_t warmup_round_trips = 200;
  uint32_t repeats = 3;           // alternating ours and ddsperf, so that load from elsewhere hits both alike
  double resend_timeout_s = 0.5;  // a reply lost before the pong side matched us: write again
  double match_timeout_s = 10;
  std::string ddsperf = "ddsperf";
  double ddsperf_seconds = 5;
  std::string ddsperf_trigger = "waitset";
  bool skip_ddsperf = false;
  std::string take = "fresh";  // "fresh": Reader<T>::take; "reuse": Reader<T>::take_reusing
  std::string dump_path;       // CSV of every measured round trip: repeat, sample_bytes, index, round_trip_ns
  bool batch = false;          // dds_write_set_batch(true) + dds_write_flush after each write, as ddsperf
};

dds::ParticipantConfig participant_config(const Options& o) {
  dds::ParticipantConfig pc;
  pc.domain_id = o.domain_id;
  pc.profile_path = o.profile;
  return pc;
}

using BlobWriter = dds::Writer<Blob>;
using BlobReader = dds::Reader<Blob>;

// Takes what the reader has and calls on_sample(const Blob&) for each valid sample, with Reader::take
// (fresh samples, each freed after use) or, for --take reuse, Reader::take_reusing (kept samples).
template <class OnSample>
void take_each(BlobReader& reader, bool reuse, OnSample&& on_sample) {
  if (reuse) {
    for (const auto& r : reader.take_reusing()) {
      if (r.meta.valid_data) on_sample(*r.sample);
    }
    return;
  }
  for (const auto& r : reader.take()) {
    if (r.meta.valid_data) on_sample(*r.sample);
  }
}

// For --batch (dds_write_set_batch(true), as ddsperf does): send each sample at once, as ddsperf does
// with dds_write_flush after every write. Not what Writer::write does by itself.
void write_blob(BlobWriter& writer, const Blob& sample, bool flush) {
  writer.write(sample);
  if (flush) dds_write_flush(writer.handle());  // returns nothing in Cyclone 0.10
}

// Cyclone's reliability counters of a writer: where round trips went into retransmission or flow control.
struct WriterCounters {
  uint64_t rexmit_bytes = 0;
  uint32_t throttle_count = 0;
  uint64_t throttle_ns = 0;
};

WriterCounters writer_counters(const BlobWriter& writer) {
  WriterCounters c;
  dds_statistics* stats = dds_create_statistics(writer.handle());
  if (stats == nullptr) return c;
  if (const dds_stat_keyvalue* kv = dds_lookup_statistic(stats, "rexmit_bytes")) c.rexmit_bytes = kv->u.u64;
  if (const dds_stat_keyvalue* kv = dds_lookup_statistic(stats, "throttle_count"))
    c.throttle_count = kv->u.u32;
  if (const dds_stat_keyvalue* kv = dds_lookup_statistic(stats, "time_throttle")) c.throttle_ns = kv->u.u64;
  dds_delete_statistics(stats);
  return c;
}

// ---- pong ----------------------------------------------------------------------------------------

int run_pong(const Options& o) {
  // Never outlive the ping process, whatever happens to it.
  (void)prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() == 1) return 1;
  dds::Participant participant(participant_config(o));
  BlobReader reader(participant, ping_topic());
  BlobWriter writer(participant, pong_topic());
  auto last_ping = Clock::now();
  for (;;) {
    if (!reader.wait(std::chrono::seconds(1))) {
      if (Clock::now() - last_ping > std::chrono::seconds(60)) {
        std::fprintf(stderr, "bench_dds_latency pong: no ping for 60 s, exiting\n");
        return 1;
      }
      continue;
    }
    bool stop = false;
    take_each(reader, o.take == "reuse", [&](const Blob& sample) {
      if (sample.seq == kStopSeq) {
        stop = true;
      } else if (!stop) {
        write_blob(writer, sample, o.batch);
      }
    });
    if (stop) {
      const WriterCounters c = writer_counters(writer);
      if (c.rexmit_bytes != 0 || c.throttle_count != 0) {
        std::fprintf(stderr, "  (pong writer: %llu bytes retransmitted, throttled %u times for %.1f ms)\n",
                     static_cast<unsigned long long>(c.rexmit_bytes), c.throttle_count, c.throttle_ns / 1e6);
      }
      return 0;
    }
    last_ping = Clock::now();
  }
}

// ---- ping ----------------------------------------------------------------------------------------

struct OursRun {
  std::vector<int64_t> round_trips_ns;  // measured phase only
  uint64_t resends_measured = 0;        // round trips of the measured phase that needed a second write
  WriterCounters ping_writer;           // over the whole run, warm-up included
};

void wait_for_match(const BlobWriter& writer, const BlobReader& reader, ChildProcess& pong,
                    double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (writer.matched_readers() == 0 || reader.matched_writers() == 0) {
    if (pong.wait_exit(std::chrono::milliseconds(0)))
      throw std::runtime_error("the pong process exited before matching");
    if (Clock::now() > deadline) {
      throw std::runtime_error("ping and pong did not match within " + std::to_string(timeout_s) + " s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

OursRun run_ours(const Options& o, const std::string& self, uint32_t sample_bytes, uint32_t round_trips) {
  ChildProcess pong({self, "--role", "pong", "--domain", std::to_string(o.domain_id), "--dds-profile",
                     o.profile, "--take", o.take, o.batch ? "--batch" : "--no-batch"},
                    {});
  dds::Participant participant(participant_config(o));
  BlobWriter writer(participant, ping_topic());
  BlobReader reader(participant, pong_topic());
  wait_for_match(writer, reader, pong, o.match_timeout_s);

  std::vector<uint8_t> payload(sample_bytes - kBlobFixedBytes);
  for (size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<uint8_t>(i * 131u);
  Blob sample{};
  sample.payload = dds::borrow_sequence<dds_sequence_octet>(std::span<const uint8_t>(payload));

  const auto resend_after =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(o.resend_timeout_s));
  const uint64_t total = uint64_t{o.warmup_round_trips} + round_trips;
  OursRun result;
  result.round_trips_ns.reserve(round_trips);
  for (uint64_t seq = 1; seq <= total; ++seq) {
    const bool measuring = seq > o.warmup_round_trips;
    sample.seq = seq;
    auto t0 = Clock::now();
    sample.t_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t0.time_since_epoch()).count();
    write_blob(writer, sample, o.batch);
    for (bool answered = false; !answered;) {
      if (!reader.wait(resend_after)) {
        if (pong.wait_exit(std::chrono::milliseconds(0))) throw std::runtime_error("the pong process exited");
        if (measuring) ++result.resends_measured;
        t0 = Clock::now();
        write_blob(writer, sample, o.batch);
        continue;
      }
      take_each(reader, o.take == "reuse", [&](const Blob& reply) {
        if (reply.seq != seq) return;  // a late reply to an earlier write
        if (reply.payload._length != payload.size()) {
          throw std::runtime_error("pong echoed " + std::to_string(reply.payload._length) +
                                   " payload bytes, " + std::to_string(payload.size()) + " were sent");
        }
        answered = true;
      });
    }
    if (measuring) {
      result.round_trips_ns.push_back(
          std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t0).count());
    }
  }

  result.ping_writer = writer_counters(writer);
  Blob stop{};
  stop.seq = kStopSeq;
  write_blob(writer, stop, o.batch);
  if (!pong.wait_exit(std::chrono::seconds(5))) (void)pong.stop();
  return result;
}

std::string ddsperf_uri(const Options& o) {
  if (o.profile.empty()) {
    const char* uri = std::getenv("CYCLONEDDS_URI");
    return uri ? uri : "";
  }
  return "file://" + std::filesystem::absolute(o.profile).string() + ",<Domain Id=\"" +
         std::to_string(o.domain_id) + "\"/>";
}

// Everything measured for one size, pooled over the repeats.
struct SizeResults {
  uint32_t sample_bytes = 0;
  std::vector<int64_t> ours_ns;
  uint64_t ours_resends = 0;
  std::vector<DdsperfInterval> ddsperf;
};

void print_figures(const char* who, uint32_t sample_bytes, size_t count, double p50, double p90, double p99,
                   double max, const std::string& note = {}) {
  std::printf("%-8s %7u B: %6zu round trips  p50 %7.1f  p90 %7.1f  p99 %7.1f  max %8.1f µs%s\n", who,
              sample_bytes, count, p50, p90, p99, max, note.c_str());
  std::fflush(stdout);
}

void print_table(const std::vector<SizeResults>& sizes) {
  std::printf(
      "\nround trip, µs     |  ours p50     p99 | ddsperf p50     p99 | p50 ours/ddsperf (target <= %.2f)\n",
      kTargetRatio);
  for (const SizeResults& size : sizes) {
    const Percentiles ours = percentiles(size.ours_ns);
    std::printf("%10u B        | %9.1f %7.1f |", size.sample_bytes, ours.p50_us, ours.p99_us);
    if (!size.ddsperf.empty()) {
      const DdsperfResult d = combine(size.ddsperf);
      const double ratio = ours.p50_us / d.p50_us;
      std::printf(" %11.1f %7.1f | %.2f %s\n", d.p50_us, d.p99_us, ratio,
                  ratio <= kTargetRatio ? "(met)" : "(not met)");
    } else {
      std::printf(" %11s %7s |\n", "-", "-");
    }
  }
}

int run_ping(const Options& o) {
  if (o.sample_bytes.size() != o.round_trips.size()) {
    throw std::invalid_argument("--sample-bytes has " + std::to_string(o.sample_bytes.size()) +
                                " sizes but --round-trips " + std::to_string(o.round_trips.size()) +
                                " counts");
  }
  for (const uint32_t size : o.sample_bytes) {
    if (size < kBlobFixedBytes) {
      throw std::invalid_argument("--sample-bytes " + std::to_string(size) + ": a Blob has at least " +
                                  std::to_string(kBlobFixedBytes) + " bytes");
    }
  }
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::printf(
      "bench_dds_latency: round trips between two processes, reliable keep-last-1, waitset-triggered, "
      "take %s\n",
      o.take.c_str());
  std::printf("profile %s, domain %u; ddsperf: %s (%s, its halved figures doubled back to round trips)\n",
              o.profile.empty() ? "(CYCLONEDDS_URI)" : o.profile.c_str(), o.domain_id,
              o.skip_ddsperf ? "skipped" : o.ddsperf.c_str(), o.ddsperf_trigger.c_str());
  std::printf(
      "%u repeats of: per size, ours (%u warm-up round trips) then ddsperf (%.0f s, first second "
      "dropped)\n\n",
      o.repeats, o.warmup_round_trips, o.ddsperf_seconds);

  std::fflush(stdout);  // before the children write to the shared stderr
  std::FILE* dump = nullptr;
  if (!o.dump_path.empty()) {
    dump = std::fopen(o.dump_path.c_str(), "w");
    if (dump == nullptr)
      throw std::runtime_error("--dump-round-trips " + o.dump_path + ": cannot be written");
    std::fprintf(dump, "repeat,sample_bytes,index,round_trip_ns\n");
  }
  std::vector<SizeResults> sizes(o.sample_bytes.size());
  for (uint32_t repeat = 1; repeat <= o.repeats; ++repeat) {
    for (size_t i = 0; i < sizes.size(); ++i) {
      SizeResults& size = sizes[i];
      size.sample_bytes = o.sample_bytes[i];
      const OursRun ours = run_ours(o, self, size.sample_bytes, o.round_trips[i]);
      const Percentiles p = percentiles(ours.round_trips_ns);
      std::string note;
      if (ours.resends_measured) note += " (" + std::to_string(ours.resends_measured) + " written twice)";
      if (ours.ping_writer.rexmit_bytes || ours.ping_writer.throttle_count) {
        note += " (ping writer: " + std::to_string(ours.ping_writer.rexmit_bytes) +
                " bytes retransmitted, throttled " + std::to_string(ours.ping_writer.throttle_count) +
                " times)";
      }
      print_figures("ours", size.sample_bytes, p.count, p.p50_us, p.p90_us, p.p99_us, p.max_us, note);
      if (dump != nullptr) {
        for (size_t k = 0; k < ours.round_trips_ns.size(); ++k) {
          std::fprintf(dump, "%u,%u,%zu,%lld\n", repeat, size.sample_bytes, k,
                       static_cast<long long>(ours.round_trips_ns[k]));
        }
      }
      size.ours_ns.insert(size.ours_ns.end(), ours.round_trips_ns.begin(), ours.round_trips_ns.end());
      size.ours_resends += ours.resends_measured;
      if (o.skip_ddsperf) continue;
      DdsperfRun run;
      run.program = o.ddsperf;
      run.cyclonedds_uri = ddsperf_uri(o);
      run.domain_id = o.domain_id;
      run.sample_bytes = size.sample_bytes;
      run.seconds = o.ddsperf_seconds;
      run.trigger = o.ddsperf_trigger;
      const std::vector<DdsperfInterval> lines = run_ddsperf(run);
      const DdsperfResult d = combine(lines);
      print_figures("ddsperf", size.sample_bytes, d.count, d.p50_us, d.p90_us, d.p99_us, d.max_us);
      size.ddsperf.insert(size.ddsperf.end(), lines.begin(), lines.end());
    }
  }
  if (o.repeats > 1) {
    std::printf("\npooled over %u repeats:\n", o.repeats);
    for (const SizeResults& size : sizes) {
      const Percentiles p = percentiles(size.ours_ns);
      print_figures("ours", size.sample_bytes, p.count, p.p50_us, p.p90_us, p.p99_us, p.max_us);
      if (size.ddsperf.empty()) continue;
      const DdsperfResult d = combine(size.ddsperf);
      print_figures("ddsperf", size.sample_bytes, d.count, d.p50_us, d.p90_us, d.p99_us, d.max_us);
    }
  }
  if (dump != nullptr) std::fclose(dump);
  print_table(sizes);
  return 0;
}

}  // namespace
}  // namespace thermolio::bench

int main(int argc, char** argv) {
  using thermolio::bench::Options;
  Options o;
  CLI::App app{
      "bench_dds_latency: round-trip latency of our DDS layer (ping and pong in two processes) next to "
      "Cyclone's ddsperf with the same profile, domain and sizes. Prints figures; never fails on time."};
  app.add_option("--role", o.role, "ping (measure) or pong (echo; started by ping)")
      ->check(CLI::IsMember({"ping", "pong"}))
      ->capture_default_str();
  app.add_option("--domain", o.domain_id, "DDS domain id, private to the benchmark")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app.add_option("--dds-profile", o.profile, "Cyclone DDS XML profile; empty: CYCLONEDDS_URI as it is")
      ->capture_default_str();
  app.add_option("--sample-bytes", o.sample_bytes, "Serialized sample sizes")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--round-trips", o.round_trips, "Measured round trips per size (after the warm-up)")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--warmup", o.warmup_round_trips, "Round trips per size before measuring")
      ->capture_default_str();
  app.add_option("--repeats", o.repeats, "Rounds of (ours, ddsperf) per size; results are pooled")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_option("--resend-timeout-s", o.resend_timeout_s, "Write again when no reply came within this")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--ddsperf", o.ddsperf, "ddsperf program")->capture_default_str();
  app.add_option("--ddsperf-seconds", o.ddsperf_seconds,
                 "Duration of each ddsperf ping (the first second is warm-up)")
      ->check(CLI::Range(3.0, 600.0))
      ->capture_default_str();
  app.add_option("--ddsperf-trigger", o.ddsperf_trigger,
                 "ddsperf's triggering: waitset (as ours) or listener")
      ->check(CLI::IsMember({"waitset", "listener"}))
      ->capture_default_str();
  app.add_option("--take", o.take,
                 "fresh: Reader::take (new samples, freed after use); reuse: Reader::take_reusing (kept)")
      ->check(CLI::IsMember({"fresh", "reuse"}))
      ->capture_default_str();
  app.add_flag("--batch,!--no-batch", o.batch,
               "Batch writes and flush after each (what ddsperf does); default: Writer::write alone");
  app.add_option("--dump-round-trips", o.dump_path, "Write every measured round trip of ours to this CSV");
  app.add_flag("--no-ddsperf", o.skip_ddsperf, "Measure ours only");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (o.batch) dds_write_set_batch(true);  // process-wide, before any entity exists
  try {
    return o.role == "pong" ? thermolio::bench::run_pong(o) : thermolio::bench::run_ping(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_dds_latency %s: %s\n", o.role.c_str(), e.what());
    return 1;
  }
}
