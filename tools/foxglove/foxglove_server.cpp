#include "foxglove_server.hpp"

// Boost 1.74's Asio uses std::exchange without including <utility> (fails in C++20 with GCC 12).
#include <utility>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <deque>
#include <future>
#include <map>
#include <random>
#include <stdexcept>
#include <thread>

namespace uavcov::foxglove {

namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using json = nlohmann::json;

constexpr const char* kSubprotocol = "foxglove.websocket.v1";
// Frames a client may have waiting before its data messages are dropped: a few seconds of the
// live view at its rate, so that a stalled browser costs the monitor bounded memory.
constexpr std::size_t kMaxQueued = 256;

enum class Opcode : std::uint8_t { message_data = 1, time = 2 };

void put_le(std::string& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

struct Frame {
  std::shared_ptr<const std::string> bytes;
  bool binary = true;
};

class Session;

}  // namespace

struct Server::State {
  net::io_context io;
  tcp::acceptor acceptor{io};
  std::string server_info;  // the JSON sent to each client first
  std::string advertise;
  std::map<std::uint32_t, ChannelSpec> channels;
  std::vector<std::weak_ptr<Session>> sessions;  // the io thread's
  std::atomic<int> clients{0};
  std::atomic<std::uint64_t> dropped{0};
  std::thread thread;
  std::promise<void> finished;
};

namespace {

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, std::shared_ptr<Server::State> state)
      : ws_(std::move(socket)), state_(std::move(state)) {}
  ~Session() {
    if (counted_) --state_->clients;
  }

  void start() {
    http::async_read(ws_.next_layer(), buffer_, request_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) {
                       self->on_request(ec);
                     });
  }

  // A message of `channel` for each of this client's subscriptions to it.
  void deliver(std::uint32_t channel, std::uint64_t timestamp_ns,
               const std::shared_ptr<const std::string>& payload) {
    for (const auto& [subscription, subscribed] : subscriptions_) {
      if (subscribed != channel) continue;
      auto frame = std::make_shared<std::string>();
      frame->reserve(13 + payload->size());
      frame->push_back(static_cast<char>(Opcode::message_data));
      put_le(*frame, subscription, 4);
      put_le(*frame, timestamp_ns, 8);
      frame->append(*payload);
      enqueue({std::move(frame), true}, true);
    }
  }
  void deliver_time(const std::shared_ptr<const std::string>& frame) {
    if (accepted_) enqueue({frame, true}, true);
  }
  // Once what is queued is sent.
  void close() {
    closing_ = true;
    if (!writing_) send_close();
  }

 private:
  void on_request(beast::error_code ec) {
    if (ec) return;
    if (!websocket::is_upgrade(request_) ||
        request_[http::field::sec_websocket_protocol].find(kSubprotocol) ==
            beast::string_view::npos) {
      refuse();
      return;
    }
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& response) {
      response.set(http::field::sec_websocket_protocol, kSubprotocol);
      response.set(http::field::server, "uavcov-monitor");
    }));
    ws_.async_accept(request_, [self = shared_from_this()](beast::error_code e) {
      self->on_accept(e);
    });
  }

  // Not a client of the protocol (a browser visiting the port): say what this port is.
  void refuse() {
    auto response = std::make_shared<http::response<http::string_body>>(http::status::bad_request,
                                                                        request_.version());
    response->set(http::field::content_type, "text/plain");
    response->body() = std::string("uavcov-monitor serves the Foxglove WebSocket protocol (") +
                       kSubprotocol + ") here: open it in Foxglove (Open connection).\n";
    response->prepare_payload();
    http::async_write(ws_.next_layer(), *response,
                      [self = shared_from_this(), response](beast::error_code, std::size_t) {
                        beast::error_code ignored;
                        self->ws_.next_layer().shutdown(tcp::socket::shutdown_both, ignored);
                      });
  }

  void on_accept(beast::error_code ec) {
    if (ec) return;
    accepted_ = true;
    counted_ = true;
    ++state_->clients;
    enqueue({std::make_shared<const std::string>(state_->server_info), false}, false);
    enqueue({std::make_shared<const std::string>(state_->advertise), false}, false);
    read();
  }

  void read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return;  // closed, or broken: the session ends with its last handler
      if (self->ws_.got_text()) self->handle(beast::buffers_to_string(self->in_.data()));
      self->in_.consume(self->in_.size());
      self->read();
    });
  }

  void status(int level, const std::string& message) {
    const json j = {{"op", "status"}, {"level", level}, {"message", message}};
    enqueue({std::make_shared<const std::string>(j.dump()), false}, false);
  }

  void handle(const std::string& text) {
    const json j = json::parse(text, nullptr, false);
    if (!j.is_object() || !j.contains("op") || !j["op"].is_string()) {
      status(2, "not a message of " + std::string(kSubprotocol));
      return;
    }
    const std::string op = j["op"];
    if (op == "subscribe" && j.contains("subscriptions") && j["subscriptions"].is_array()) {
      for (const json& s : j["subscriptions"]) {
        if (!s.is_object() || !s.contains("id") || !s.contains("channelId") ||
            !s["id"].is_number_unsigned() || !s["channelId"].is_number_unsigned()) {
          status(2, "a subscription needs an id and a channelId");
          continue;
        }
        const auto channel = s["channelId"].get<std::uint32_t>();
        if (state_->channels.count(channel) == 0) {
          status(1, "no channel " + std::to_string(channel));
          continue;
        }
        subscriptions_[s["id"].get<std::uint32_t>()] = channel;
      }
    } else if (op == "unsubscribe" && j.contains("subscriptionIds") &&
               j["subscriptionIds"].is_array()) {
      for (const json& id : j["subscriptionIds"]) {
        if (id.is_number_unsigned()) subscriptions_.erase(id.get<std::uint32_t>());
      }
    } else {
      status(1, "uavcov-monitor does not support '" + op + "'");
    }
  }

  void enqueue(Frame frame, bool droppable) {
    if (closing_) return;
    if (droppable && queue_.size() >= kMaxQueued) {
      ++state_->dropped;
      return;
    }
    queue_.push_back(std::move(frame));
    if (!writing_) write_next();
  }

  void write_next() {
    if (queue_.empty()) {
      writing_ = false;
      if (closing_) send_close();
      return;
    }
    writing_ = true;
    ws_.binary(queue_.front().binary);
    ws_.async_write(net::buffer(*queue_.front().bytes),
                    [self = shared_from_this()](beast::error_code ec, std::size_t) {
                      self->queue_.pop_front();
                      if (ec) {
                        self->writing_ = false;
                        self->queue_.clear();
                        return;
                      }
                      self->write_next();
                    });
  }

  void send_close() {
    if (close_sent_ || !accepted_) {
      if (!accepted_) {
        beast::error_code ignored;
        ws_.next_layer().close(ignored);
      }
      return;
    }
    close_sent_ = true;
    ws_.async_close(websocket::close_code::normal,
                    [self = shared_from_this()](beast::error_code) {});
  }

  websocket::stream<tcp::socket> ws_;
  std::shared_ptr<Server::State> state_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
  beast::flat_buffer in_;
  std::deque<Frame> queue_;
  std::map<std::uint32_t, std::uint32_t> subscriptions_;  // subscription id -> channel
  bool accepted_ = false;
  bool counted_ = false;
  bool writing_ = false;
  bool closing_ = false;
  bool close_sent_ = false;
};

void accept_next(const std::shared_ptr<Server::State>& state) {
  state->acceptor.async_accept([state](beast::error_code ec, tcp::socket socket) {
    if (ec) return;  // the acceptor was closed
    auto session = std::make_shared<Session>(std::move(socket), state);
    std::erase_if(state->sessions, [](const auto& w) { return w.expired(); });
    state->sessions.push_back(session);
    session->start();
    accept_next(state);
  });
}

template <typename F>
void for_each_session(Server::State& state, F&& f) {
  for (const auto& weak : state.sessions) {
    if (const auto s = weak.lock()) f(*s);
  }
}

}  // namespace

Server::Server(const std::string& address, std::uint16_t port, std::string name,
               std::vector<ChannelSpec> channels)
    : state_(std::make_shared<State>()) {
  std::random_device random;
  json info = {{"op", "serverInfo"},
               {"name", std::move(name)},
               {"capabilities", {"time"}},
               {"supportedEncodings", json::array()},
               {"metadata", json::object()},
               {"sessionId", std::to_string(random())}};
  json advertised = json::array();
  for (ChannelSpec& c : channels) {
    advertised.push_back({{"id", c.id},
                          {"topic", c.topic},
                          {"encoding", c.encoding},
                          {"schemaName", c.schema_name},
                          {"schema", c.schema},
                          {"schemaEncoding", c.schema_encoding}});
    const std::uint32_t id = c.id;
    state_->channels.emplace(id, std::move(c));
  }
  state_->server_info = info.dump();
  state_->advertise = json{{"op", "advertise"}, {"channels", advertised}}.dump();

  beast::error_code ec;
  const net::ip::address ip = net::ip::make_address(address, ec);
  if (ec) throw std::runtime_error("--foxglove-address: '" + address + "' is not an IP address");
  const tcp::endpoint endpoint(ip, port);
  auto& acceptor = state_->acceptor;
  acceptor.open(endpoint.protocol(), ec);
  if (!ec) acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) acceptor.bind(endpoint, ec);
  if (!ec) acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) {
    throw std::runtime_error("cannot listen on " + address + ":" + std::to_string(port) + ": " +
                             ec.message());
  }
  port_ = acceptor.local_endpoint().port();
  accept_next(state_);
  state_->thread = std::thread([state = state_] {
    state->io.run();
    state->finished.set_value();
  });
}

Server::~Server() {
  state_->io.stop();
  if (state_->thread.joinable()) state_->thread.join();
}

std::uint16_t Server::port() const { return port_; }

int Server::clients() const { return state_->clients.load(); }

std::uint64_t Server::dropped() const { return state_->dropped.load(); }

void Server::publish(std::uint32_t channel, std::uint64_t timestamp_ns, std::string payload) {
  auto shared = std::make_shared<const std::string>(std::move(payload));
  net::post(state_->io, [state = state_, channel, timestamp_ns, shared] {
    for_each_session(*state, [&](Session& s) { s.deliver(channel, timestamp_ns, shared); });
  });
}

void Server::broadcast_time(std::uint64_t timestamp_ns) {
  auto frame = std::make_shared<std::string>();
  frame->push_back(static_cast<char>(Opcode::time));
  put_le(*frame, timestamp_ns, 8);
  std::shared_ptr<const std::string> shared = std::move(frame);
  net::post(state_->io, [state = state_, shared] {
    for_each_session(*state, [&](Session& s) { s.deliver_time(shared); });
  });
}

void Server::shutdown(double seconds) {
  if (!state_->thread.joinable()) return;
  net::post(state_->io, [state = state_] {
    beast::error_code ignored;
    state->acceptor.close(ignored);
    for_each_session(*state, [](Session& s) { s.close(); });
  });
  // The thread ends when every connection has closed; a client that does not answer the close
  // is cut off.
  const auto done = state_->finished.get_future();
  if (done.wait_for(std::chrono::duration<double>(seconds)) != std::future_status::ready) {
    state_->io.stop();
  }
  state_->thread.join();
}

}  // namespace uavcov::foxglove
