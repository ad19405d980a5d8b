// The Foxglove WebSocket server as a client of the protocol sees it, over loopback TCP in this
// process: the subprotocol, serverInfo and advertise first, then the messages of the channels
// subscribed to (opcode, subscription id, timestamp, payload) and the time; a normal close at
// shutdown; a request without the subprotocol refused. That the field's own client reads it is
// tested with @foxglove/ws-protocol (tests/record).
#include "foxglove_server.hpp"

// Boost 1.74's Asio uses std::exchange without including <utility> (fails in C++20 with GCC 12).
#include <utility>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/socket.h>
#include <sys/time.h>

#include <thread>

namespace uavcov::foxglove {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
using json = nlohmann::json;

std::vector<ChannelSpec> channels() {
  return {{1, "a", "json", "A", "{}", "jsonschema"}, {7, "b", "json", "B", "{}", "jsonschema"}};
}

struct Client {
  explicit Client(std::uint16_t port) : ws(io) {
    tcp::resolver resolver(io);
    net::connect(ws.next_layer(), resolver.resolve("127.0.0.1", std::to_string(port)));
    ws.set_option(websocket::stream_base::decorator([](websocket::request_type& r) {
      r.set(http::field::sec_websocket_protocol, "foxglove.websocket.v1");
    }));
    websocket::response_type response;
    ws.handshake(response, "127.0.0.1", "/");
    protocol = std::string(response[http::field::sec_websocket_protocol]);
    // Every read is bounded: a server that says nothing fails the test instead of hanging it.
    timeval limit{5, 0};
    ::setsockopt(ws.next_layer().native_handle(), SOL_SOCKET, SO_RCVTIMEO, &limit, sizeof limit);
  }
  std::string read(bool* binary = nullptr) {
    beast::flat_buffer b;
    ws.read(b);
    if (binary) *binary = ws.got_binary();
    return beast::buffers_to_string(b.data());
  }
  json read_json() { return json::parse(read()); }
  void send(const json& j) {
    ws.text(true);
    ws.write(net::buffer(j.dump()));
  }
  net::io_context io;
  websocket::stream<tcp::socket> ws;
  std::string protocol;
};

std::uint64_t le(const std::string& s, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return v;
}

TEST(FoxgloveServer, SpeaksTheProtocol) {
  // GIVEN a server on a free port with two channels, and a client connected to it
  Server server("127.0.0.1", 0, "test", channels());
  ASSERT_GT(server.port(), 0);
  Client c(server.port());
  EXPECT_EQ(c.protocol, "foxglove.websocket.v1");

  // THEN it first says who it is and what it can do, then advertises its channels
  const json info = c.read_json();
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["name"], "test");
  EXPECT_EQ(info["capabilities"], json::array({"time"}));
  const json advertise = c.read_json();
  EXPECT_EQ(advertise["op"], "advertise");
  ASSERT_EQ(advertise["channels"].size(), 2u);
  EXPECT_EQ(advertise["channels"][1]["id"], 7);
  EXPECT_EQ(advertise["channels"][1]["topic"], "b");
  EXPECT_EQ(advertise["channels"][1]["schemaEncoding"], "jsonschema");

  // WHEN it subscribes to channel 7 as subscription 42, and something is published on both
  c.send({{"op", "subscribe"}, {"subscriptions", {{{"id", 42}, {"channelId", 7}}}}});
  // (The subscription is handled on the server's thread: publish until it shows.)
  bool binary = false;
  std::string frame;
  for (int attempt = 0; attempt < 200 && frame.empty(); ++attempt) {
    server.publish(1, 5, "not subscribed");
    server.publish(7, 0x0102030405060708ULL, R"({"x":1})");
    server.broadcast_time(99);
    // The time comes to every client; a data frame only once subscribed.
    const std::string got = c.read(&binary);
    ASSERT_TRUE(binary);
    if (got[0] == 1) frame = got;
    else ASSERT_EQ(got, std::string("\x02", 1) + std::string("\x63\0\0\0\0\0\0\0", 8));
  }
  // THEN the client gets it as message data: opcode 1, its subscription id, the timestamp, the
  // payload
  ASSERT_FALSE(frame.empty());
  EXPECT_EQ(le(frame, 1, 4), 42u);
  EXPECT_EQ(le(frame, 5, 8), 0x0102030405060708ULL);
  EXPECT_EQ(frame.substr(13), R"({"x":1})");
  EXPECT_EQ(server.clients(), 1);

  // WHEN it subscribes to a channel that does not exist: a warning status, nothing else
  c.send({{"op", "subscribe"}, {"subscriptions", {{{"id", 1}, {"channelId", 3}}}}});
  std::string status;
  for (int i = 0; i < 400 && status.empty(); ++i) {
    const std::string got = c.read(&binary);
    if (!binary) status = got;
  }
  EXPECT_EQ(json::parse(status)["op"], "status");
  EXPECT_EQ(json::parse(status)["level"], 1);

  // WHEN the server shuts down: what was published arrives, then a normal close
  server.publish(7, 1, "last");
  std::thread closing([&] { server.shutdown(5.0); });
  std::string last;
  beast::error_code ec;
  for (int i = 0; i < 1000 && !ec; ++i) {
    beast::flat_buffer b;
    c.ws.read(b, ec);
    if (!ec && c.ws.got_binary()) {
      const std::string got = beast::buffers_to_string(b.data());
      if (got[0] == 1) last = got.substr(13);
    }
  }
  closing.join();
  EXPECT_EQ(ec, websocket::error::closed);
  EXPECT_EQ(c.ws.reason().code, websocket::close_code::normal);
  EXPECT_EQ(last, "last");
}

TEST(FoxgloveServer, RefusesWhatIsNotTheProtocol) {
  Server server("127.0.0.1", 0, "test", channels());
  // A plain HTTP request (a browser): 400, saying what the port is for.
  net::io_context io;
  tcp::socket socket(io);
  tcp::resolver resolver(io);
  net::connect(socket, resolver.resolve("127.0.0.1", std::to_string(server.port())));
  http::request<http::empty_body> request(http::verb::get, "/", 11);
  request.set(http::field::host, "127.0.0.1");
  http::write(socket, request);
  beast::flat_buffer b;
  http::response<http::string_body> response;
  http::read(socket, b, response);
  EXPECT_EQ(response.result(), http::status::bad_request);
  EXPECT_NE(response.body().find("Foxglove"), std::string::npos);
  server.shutdown(1.0);
}

TEST(FoxgloveServer, CannotListenTwiceOnAPort) {
  Server first("127.0.0.1", 0, "test", channels());
  EXPECT_THROW(Server("127.0.0.1", first.port(), "test", channels()), std::runtime_error);
  EXPECT_THROW(Server("not an address", 0, "test", channels()), std::runtime_error);
}

}  // namespace
}  // namespace uavcov::foxglove
