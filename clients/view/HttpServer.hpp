#pragma once
// The network side of the gateway (Boost.Beast over Asio): HTTP/1.1 for the API and the files, and the pages'
// WebSockets at /ws. Every socket runs on its own strand of one io_context; a page's socket writes one frame
// at a time from its Hub queue (the queue, not the socket, decides what a slow link loses) and reads the
// page's small control messages. A small kernel send buffer per page keeps a slow link's backlog in the
// queue, where scans can be dropped, instead of in the kernel, where they would only be late. Beast stays
// inside HttpServer.cpp: nothing else of the gateway includes it (compile time).
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "clients/view/ApiRouter.hpp"
#include "clients/view/Hub.hpp"
#include "clients/view/PageMessage.hpp"

namespace thermolio::view {

struct HttpServerConfig {
  std::string bind_address = "0.0.0.0";  // every interface: the tablet is on the Wi-Fi
  std::uint16_t port = 8080;             // 0: any free port (see HttpServer::port())
  std::size_t max_request_body_bytes = 64 * 1024;
  std::size_t max_page_message_bytes = 64 * 1024;
  int page_unsent_limit_bytes = 64 * 1024;  // TCP_NOTSENT_LOWAT of a page's socket: ~25 ms at 20 Mbit/s
  double page_idle_timeout_s = 30.0;  // a page that answers no ping for this long is gone (Wi-Fi lost)
  int threads = 1;
};

// What the server asks the rest of the gateway.
struct PageHooks {
  // The `hello` message for a page showing `rig` ("" = every rig).
  std::function<nlohmann::json(const std::string& rig)> hello;
  // A seek/play/pause from a page; returns an error text ("" when done), e.g. for a live gateway.
  std::function<std::string(const PageMessage& message)> control;
};

class HttpServer {
 public:
  // Binds at once (throws std::runtime_error naming the address when it cannot).
  HttpServer(HttpServerConfig config, ApiRouter& router, Hub& hub, PageHooks hooks);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  std::uint16_t port() const;
  // Serves on config.threads threads until stop(); returns then.
  void run();
  // Thread-safe and signal-safe to call from another thread: closes the listener and every socket.
  void stop();

  struct Impl;  // the sockets' shared state (HttpServer.cpp)

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace thermolio::view
