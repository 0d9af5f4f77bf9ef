#include "clients/view/HttpServer.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <netinet/tcp.h>

#include <boost/asio/detail/socket_option.hpp>
#include <boost/asio/dispatch.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>
#include <vector>

#include "clients/view/UrlText.hpp"
#include "common/util/Version.hpp"

namespace thermolio::view {
namespace {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;
using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

const std::string& server_name() {
  static const std::string name = "thermolio-view/" + std::string(util::software_version());
  return name;
}

Response to_beast(HttpResponse r, unsigned version, bool keep_alive, bool head) {
  Response res{static_cast<http::status>(r.status), version};
  res.set(http::field::server, server_name());
  res.set(http::field::content_type, r.content_type);
  for (const auto& [name, value] : r.headers) res.set(name, value);
  res.keep_alive(keep_alive);
  const std::size_t size = r.body.size();
  if (!head) res.body() = std::move(r.body);
  res.content_length(size);
  return res;
}

}  // namespace

struct HttpServer::Impl {
  HttpServerConfig config;
  ApiRouter& router;
  Hub& hub;
  PageHooks hooks;
  net::io_context ioc;
  tcp::acceptor acceptor{ioc};
  std::atomic<bool> stopping{false};

  // Every open socket's close action, so stop() ends them all (run() then returns).
  std::mutex sessions_mutex;
  std::uint64_t next_session = 1;
  std::map<std::uint64_t, std::function<void()>> closers;

  Impl(HttpServerConfig c, ApiRouter& r, Hub& h, PageHooks k)
      : config(std::move(c)), router(r), hub(h), hooks(std::move(k)) {}

  std::uint64_t register_session(std::function<void()> close) {
    std::lock_guard lock(sessions_mutex);
    closers.emplace(next_session, std::move(close));
    return next_session++;
  }
  void unregister_session(std::uint64_t id) {
    std::lock_guard lock(sessions_mutex);
    closers.erase(id);
  }
  void accept();
};

namespace {

// ---- a page's WebSocket
// ---------------------------------------------------------------------------------------
class PageSession : public std::enable_shared_from_this<PageSession> {
 public:
  PageSession(tcp::socket&& socket, HttpServer::Impl& server)
      : ws_(std::move(socket)), server_(server), pace_timer_(ws_.get_executor()) {}

  void run(Request request) {
    const std::string rig =
        query_parameter(std::string_view(request.target().data(), request.target().size()), "rig")
            .value_or("");
    ws_.read_message_max(server_.config.max_page_message_bytes);
    ws_.auto_fragment(false);  // one frame per message: a tile is one write, not hundreds of 4 KiB ones
    websocket::stream_base::timeout timeout{};
    timeout.handshake_timeout = std::chrono::seconds(10);
    timeout.idle_timeout =
        std::chrono::milliseconds(static_cast<long>(server_.config.page_idle_timeout_s * 1000));
    timeout.keep_alive_pings = true;
    ws_.set_option(timeout);
    ws_.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& res) { res.set(http::field::server, server_name()); }));
    beast::get_lowest_layer(ws_).expires_never();
    ws_.async_accept(request, beast::bind_front_handler(&PageSession::on_accept, shared_from_this(), rig));
  }

 private:
  void on_accept(const std::string& rig, beast::error_code ec) {
    if (ec) return;  // not a WebSocket after all; the socket closes
    std::weak_ptr<PageSession> weak = shared_from_this();
    auto executor = ws_.get_executor();
    session_id_ = server_.register_session([weak, executor] {
      net::post(executor, [weak] {
        if (auto self = weak.lock()) self->close();
      });
    });
    const nlohmann::json hello = server_.hooks.hello(rig);
    queue_ = server_.hub.connect(rig, hello, [weak, executor] {
      auto self = weak.lock();
      if (!self || self->kick_posted_.exchange(true)) return;
      net::post(executor, [weak] {
        if (auto s = weak.lock()) {
          s->kick_posted_ = false;
          s->kick();
        }
      });
    });
    // A recording's page gets its timeline at once, also while paused (when none is broadcast).
    if (const auto t = hello.find("timeline"); t != hello.end() && t->is_object()) {
      queue_->push_control(text_frame(*t), "timeline");
    }
    read();
    kick();
  }

  void kick() {
    if (writing_ || closed_) return;
    FramePtr frame = queue_->pop();
    if (!frame) {
      // Only paced tiles wait: come back when the page's tile budget lets the next one go.
      if (const auto wait = queue_->paced_wait(); wait && !pacing_) {
        pacing_ = true;
        pace_timer_.expires_after(std::max<ClientQueue::Clock::duration>(*wait, std::chrono::milliseconds(5)));
        pace_timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
          self->pacing_ = false;
          if (!ec) self->kick();
        });
      }
      return;
    }
    writing_ = true;
    ws_.binary(frame->binary);
    const net::const_buffer buffer(frame->bytes.data(), frame->bytes.size());
    ws_.async_write(buffer, [self = shared_from_this(), frame](beast::error_code ec, std::size_t) {
      self->writing_ = false;
      if (ec) return self->finish();
      self->kick();
    });
  }

  void read() {
    ws_.async_read(buffer_, beast::bind_front_handler(&PageSession::on_read, shared_from_this()));
  }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec) {
      // Oversize frames end here too: Beast has already closed the socket with 1009 (message too big).
      if (ec == websocket::error::message_too_big)
        spdlog::info("view: a page sent a message over {} bytes; closed it",
                     server_.config.max_page_message_bytes);
      return finish();
    }
    if (!ws_.got_text()) {
      reply_error("binary messages are not accepted from pages");
    } else {
      const std::string text = beast::buffers_to_string(buffer_.data());
      handle(parse_page_message(text));
    }
    buffer_.consume(buffer_.size());
    read();
  }

  void handle(const PageMessage& message) {
    if (const auto* ping = std::get_if<PingMessage>(&message)) {
      queue_->push_control(text_frame({{"type", "pong"}, {"t", ping->t}, {"gateway_ns", realtime_ns()}}));
      return kick();
    }
    if (const auto* refused = std::get_if<RefusedMessage>(&message)) return reply_error(refused->reason);
    const std::string error = server_.hooks.control ? server_.hooks.control(message) : "not supported";
    if (!error.empty()) reply_error(error);
  }

  void reply_error(const std::string& message) {
    queue_->push_control(text_frame({{"type", "error"}, {"message", message}}));
    kick();
  }

  void close() {
    if (closed_) return;
    pace_timer_.cancel();
    ws_.async_close(websocket::close_code::going_away, [self = shared_from_this()](beast::error_code) {});
    finish();
  }

  void finish() {
    if (closed_) return;
    closed_ = true;
    if (queue_) server_.hub.disconnect(queue_);
    server_.unregister_session(session_id_);
  }

  websocket::stream<beast::tcp_stream> ws_;
  HttpServer::Impl& server_;
  beast::flat_buffer buffer_;
  std::shared_ptr<ClientQueue> queue_;
  std::atomic<bool> kick_posted_{false};
  net::steady_timer pace_timer_;
  bool pacing_ = false;
  bool writing_ = false;
  bool closed_ = false;
  std::uint64_t session_id_ = 0;
};

// ---- an HTTP connection
// ---------------------------------------------------------------------------------------
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, HttpServer::Impl& server) : stream_(std::move(socket)), server_(server) {}

  void run() {
    std::weak_ptr<HttpSession> weak = shared_from_this();
    auto executor = stream_.get_executor();
    session_id_ = server_.register_session([weak, executor] {
      net::post(executor, [weak] {
        if (auto self = weak.lock()) self->close();
      });
    });
    net::dispatch(executor, beast::bind_front_handler(&HttpSession::read, shared_from_this()));
  }

  ~HttpSession() { server_.unregister_session(session_id_); }

 private:
  void read() {
    parser_.emplace();
    parser_->body_limit(server_.config.max_request_body_bytes);
    parser_->header_limit(16 * 1024);
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buffer_, *parser_,
                     beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
  }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec == http::error::end_of_stream || ec == beast::error::timeout ||
        ec == net::error::operation_aborted)
      return close();
    if (ec) {
      const bool too_big = ec == http::error::body_limit || ec == http::error::header_limit ||
                           ec == http::error::buffer_overflow;
      HttpResponse r = error_response(too_big ? 413 : 400, "malformed request: " + ec.message());
      return write(to_beast(std::move(r), 11, false, false));
    }
    Request request = parser_->release();
    if (websocket::is_upgrade(request)) {
      if (target_path(std::string_view(request.target().data(), request.target().size())) != "/ws")
        return write(to_beast(error_response(404, "WebSockets are at /ws"), request.version(), false, false));
      stream_.expires_never();
      std::make_shared<PageSession>(stream_.release_socket(), server_)->run(std::move(request));
      return;
    }
    HttpRequest api;
    api.method = std::string(request.method_string());
    api.target = std::string(request.target());
    api.authorization = std::string(request[http::field::authorization]);
    api.body = std::move(request.body());
    const unsigned version = request.version();
    const bool keep_alive = request.keep_alive();
    const bool head = request.method() == http::verb::head;
    auto executor = stream_.get_executor();
    server_.router.handle(
        api, [self = shared_from_this(), executor, version, keep_alive, head](HttpResponse r) {
          net::post(executor, [self, r = std::move(r), version, keep_alive, head]() mutable {
            self->write(to_beast(std::move(r), version, keep_alive, head));
          });
        });
  }

  void write(Response response) {
    auto res = std::make_shared<Response>(std::move(response));
    stream_.expires_after(std::chrono::seconds(60));
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code ec, std::size_t) {
      if (ec || !res->keep_alive()) return self->close();
      self->read();
    });
  }

  void close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    stream_.socket().close(ignored);
  }

  beast::tcp_stream stream_;
  HttpServer::Impl& server_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::uint64_t session_id_ = 0;
};

}  // namespace

void HttpServer::Impl::accept() {
  acceptor.async_accept(net::make_strand(ioc), [this](beast::error_code ec, tcp::socket socket) {
    if (stopping) return;
    if (!ec) {
      beast::error_code ignored;
      // Unsent bytes in the kernel are capped, not the buffer: a slow link's backlog then waits in the page's
      // queue, where scans are dropped oldest-first, while a fast link keeps its whole congestion window.
      const net::detail::socket_option::integer<IPPROTO_TCP, TCP_NOTSENT_LOWAT> not_sent_low_water(
          config.page_unsent_limit_bytes);
      socket.set_option(not_sent_low_water, ignored);
      socket.set_option(tcp::no_delay(true), ignored);
      std::make_shared<HttpSession>(std::move(socket), *this)->run();
    } else if (ec != net::error::operation_aborted) {
      spdlog::warn("view: accept: {}", ec.message());
    }
    accept();
  });
}

HttpServer::HttpServer(HttpServerConfig config, ApiRouter& router, Hub& hub, PageHooks hooks)
    : impl_(std::make_unique<Impl>(std::move(config), router, hub, std::move(hooks))) {
  beast::error_code ec;
  const auto address = net::ip::make_address(impl_->config.bind_address, ec);
  if (ec) throw std::runtime_error("--bind " + impl_->config.bind_address + ": not an IP address");
  const tcp::endpoint endpoint{address, impl_->config.port};
  auto& acceptor = impl_->acceptor;
  acceptor.open(endpoint.protocol(), ec);
  if (!ec) acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) acceptor.bind(endpoint, ec);
  if (!ec) acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec)
    throw std::runtime_error("cannot listen on " + impl_->config.bind_address + ":" +
                             std::to_string(impl_->config.port) + ": " + ec.message());
}

HttpServer::~HttpServer() { stop(); }

std::uint16_t HttpServer::port() const { return impl_->acceptor.local_endpoint().port(); }

void HttpServer::run() {
  impl_->accept();
  std::vector<std::thread> extra;
  for (int i = 1; i < impl_->config.threads; ++i) extra.emplace_back([this] { impl_->ioc.run(); });
  impl_->ioc.run();
  for (auto& t : extra) t.join();
}

void HttpServer::stop() {
  if (impl_->stopping.exchange(true)) return;
  net::post(impl_->ioc, [impl = impl_.get()] {
    beast::error_code ignored;
    impl->acceptor.close(ignored);
    std::vector<std::function<void()>> closers;
    {
      std::lock_guard lock(impl->sessions_mutex);
      for (auto& [id, close] : impl->closers) closers.push_back(close);
    }
    for (auto& close : closers) close();
    // Sockets still closing get a moment; then the loop ends whatever is left.
    auto timer = std::make_shared<net::steady_timer>(impl->ioc, std::chrono::milliseconds(500));
    timer->async_wait([impl, timer](beast::error_code) { impl->ioc.stop(); });
  });
}

}  // namespace thermolio::view
