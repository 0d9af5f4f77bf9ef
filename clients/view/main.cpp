// thermolio-view: the live 3D thermal viewer. Subscribes to every rig of a DDS domain (or plays a recording)
// and serves a web app to any browser on the network: tablets and laptops need nothing installed.
#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <pthread.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "clients/view/ApiRouter.hpp"
#include "clients/view/CommandGateway.hpp"
#include "clients/view/CommandRequest.hpp"
#include "clients/view/DdsSource.hpp"
#include "clients/view/HttpServer.hpp"
#include "clients/view/Hub.hpp"
#include "clients/view/RecordingSource.hpp"
#include "clients/view/StaticFiles.hpp"
#include "common/dds/Participant.hpp"
#include "common/util/Version.hpp"

namespace {

using namespace thermolio::view;

// The web app beside the program: <prefix>/bin/thermolio-view serves <prefix>/share/thermolio/web.
std::filesystem::path default_web_root() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "share/thermolio/web";
  return exe.parent_path().parent_path() / "share" / "thermolio" / "web";
}

// Where a tablet on the same network can reach us: every IPv4 address of an interface that is up.
std::vector<std::string> reachable_urls(const std::string& bind, std::uint16_t port) {
  std::vector<std::string> urls;
  const std::string suffix = ":" + std::to_string(port) + "/";
  if (bind != "0.0.0.0") return {"http://" + bind + suffix};
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return {"http://127.0.0.1" + suffix};
  for (const ifaddrs* a = list; a; a = a->ifa_next) {
    if (!a->ifa_addr || a->ifa_addr->sa_family != AF_INET) continue;
    char text[INET_ADDRSTRLEN] = {};
    const auto* in = reinterpret_cast<const sockaddr_in*>(a->ifa_addr);
    if (inet_ntop(AF_INET, &in->sin_addr, text, sizeof(text)))
      urls.push_back("http://" + std::string(text) + suffix);
  }
  freeifaddrs(list);
  return urls;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "thermolio-view: the live 3D thermal viewer. Subscribes to the rigs of a DDS domain (or plays a "
      "recording)\n"
      "and serves a web app: open the printed URL in a browser on the same network (tablet or laptop).\n"
      "The DDS domain and profile come from CYCLONEDDS_URI unless --domain / --dds-profile say otherwise."};
  app.set_version_flag("--version", std::string(thermolio::util::software_version()));
  HttpServerConfig server;
  std::optional<std::uint32_t> domain;
  std::string profile, site = "*", token_file, recording, web_root = default_web_root().string();
  RecordingSourceConfig playback;
  bool paused = false, verbose = false;
  app.add_option("--bind", server.bind_address, "Address to listen on (0.0.0.0: every interface)")
      ->capture_default_str();
  app.add_option("--port", server.port, "TCP port of the web app and its API (0: any free port)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  app.add_option("--domain", domain, "DDS domain id (default: from CYCLONEDDS_URI)");
  app.add_option("--dds-profile", profile, "Cyclone DDS XML profile (default: CYCLONEDDS_URI)")
      ->check(CLI::ExistingFile);
  app.add_option("--site", site, "DDS partition(s) of the rigs to show; '*' for every site")
      ->capture_default_str();
  app.add_option("--operator-token-file", token_file,
                 "File whose first line is the operator token; pages that send it may command the rigs "
                 "(start, stop, save, lio-reset). Without it the viewer is read-only")
      ->check(CLI::ExistingFile);
  app.add_option("--recording", recording,
                 "Serve this MCAP recording instead of the live rigs, with a timeline")
      ->check(CLI::ExistingFile);
  app.add_option("--rate", playback.rate, "Recording: playback speed")
      ->check(CLI::Range(kMinPlayRate, kMaxPlayRate))
      ->capture_default_str();
  app.add_flag("--paused", paused, "Recording: start paused at the beginning");
  HubConfig hub_config;
  app.add_option("--preview-max-hz", hub_config.page_preview_max_hz,
                 "Thermal previews per page and rig at most this often (0: as the rig sends them)")
      ->check(CLI::Range(0.0, 60.0))
      ->capture_default_str();
  app.add_option("--page-tile-kbit-s", hub_config.page_live_tile_kbit_s,
                 "Live map-tile updates per page at most this fast, kbit/s (0: as the rig sends them; a late "
                 "join's whole model is not paced)")
      ->check(CLI::Range(0.0, 1.0e6))
      ->capture_default_str();
  app.add_option("--web-root", web_root, "Folder of the built web app")->capture_default_str();
  app.add_flag("-v,--verbose", verbose, "Log every connection");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (!recording.empty() && !token_file.empty()) {
    std::fprintf(
        stderr,
        "thermolio-view: --operator-token-file has no use with --recording (a file takes no commands)\n");
    return 2;
  }
  if (verbose) spdlog::set_level(spdlog::level::debug);
  playback.playing = !paused;

  // SIGINT/SIGTERM are taken by a thread of our own (sigwait), so every other thread runs undisturbed.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  try {
    std::string token;
    if (!token_file.empty()) token = read_token_file(token_file);
    hub_config.live = recording.empty();
    Hub hub(hub_config);
    StaticFiles files(web_root);
    std::unique_ptr<thermolio::dds::Participant> participant;
    std::unique_ptr<RecordingSource> player;
    std::unique_ptr<CommandGateway> commands;
    std::unique_ptr<DdsSource> live;
    if (!recording.empty()) {
      player = std::make_unique<RecordingSource>(recording, hub, playback);
    } else {
      thermolio::dds::ParticipantConfig pc;
      pc.domain_id = domain;
      pc.profile_path = profile;
      pc.partitions = {site};
      participant = std::make_unique<thermolio::dds::Participant>(pc);
      commands = std::make_unique<CommandGateway>(*participant, hub, token);
      live = std::make_unique<DdsSource>(*participant, hub);
    }
    const bool read_only = !commands || commands->read_only();
    const std::string mode = player ? "recording" : "live";
    ApiRouter router(hub, files, commands.get(), [&] {
      return nlohmann::json{{"mode", mode},
                            {"read_only", read_only},
                            {"software_version", thermolio::util::software_version()},
                            {"site", site},
                            {"recording", player ? player->info() : nlohmann::json(nullptr)}};
    });
    PageHooks hooks;
    hooks.hello = [&](const std::string& rig) {
      return nlohmann::json{{"type", "hello"},
                            {"protocol", 1},
                            {"mode", mode},
                            {"read_only", read_only},
                            {"software_version", thermolio::util::software_version()},
                            {"rig", rig.empty() ? nlohmann::json(nullptr) : nlohmann::json(rig)},
                            {"timeline", player ? player->timeline() : nlohmann::json(nullptr)}};
    };
    hooks.control = [&](const PageMessage& message) -> std::string {
      if (!player) return "seek, play and pause are for recordings; this viewer is live";
      if (const auto* seek = std::get_if<SeekMessage>(&message)) player->seek(seek->position_ns);
      if (const auto* play = std::get_if<PlayMessage>(&message)) player->play(play->rate);
      if (std::holds_alternative<PauseMessage>(message)) player->pause();
      return {};
    };
    HttpServer http(server, router, hub, hooks);
    std::thread signal_thread([&] {
      int signal = 0;
      sigwait(&signals, &signal);
      spdlog::info("view: signal {}, stopping", signal);
      http.stop();
    });
    std::printf("thermolio-view %s: %s%s, web app from %s\n",
                std::string(thermolio::util::software_version()).c_str(),
                player ? ("recording " + recording).c_str() : ("live, site " + site).c_str(),
                read_only ? " (read-only)" : " (commands with the operator token)", files.root().c_str());
    for (const std::string& url : reachable_urls(server.bind_address, http.port()))
      std::printf("  open %s\n", url.c_str());
    std::fflush(stdout);
    http.run();
    // run() returns after stop(): from the signal thread, or an error. Wake the signal thread if it still
    // waits.
    pthread_kill(signal_thread.native_handle(), SIGTERM);
    signal_thread.join();
    if (live) live->stop();
    if (player) player->stop();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermolio-view: %s\n", e.what());
    return 1;
  }
}
