#pragma once
// A server of the Foxglove WebSocket protocol (foxglove.websocket.v1,
// https://github.com/foxglove/ws-protocol/blob/main/docs/spec.md) over Boost.Beast: what the
// Foxglove app (and any client of the protocol) connects to for a live view. It advertises a fixed
// set of channels, sends each client the messages of the channels it subscribed to, and the
// current time (the "time" capability: uavcov's is simulated time). It runs on a thread of its
// own; publish() never blocks, and a client that reads too slowly loses messages instead of
// holding memory.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace uavcov::foxglove {

struct ChannelSpec {
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding;         // "json"
  std::string schema_name;      // "foxglove.SceneUpdate"
  std::string schema;           // the schema's text
  std::string schema_encoding;  // "jsonschema"
};

// Where a live view's messages go: the server, or a test's recorder.
class Publisher {
 public:
  virtual ~Publisher() = default;
  virtual void publish(std::uint32_t channel, std::uint64_t timestamp_ns, std::string payload) = 0;
  virtual void broadcast_time(std::uint64_t timestamp_ns) = 0;
};

class Server final : public Publisher {
 public:
  // Listens on `address`:`port` (port 0: any free port).
  // @throws std::runtime_error when it cannot (a bad address, a port in use).
  Server(const std::string& address, std::uint16_t port, std::string name,
         std::vector<ChannelSpec> channels);
  // Closes every connection at once (shutdown() first to let them have what was published).
  ~Server() override;
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  std::uint16_t port() const;
  // Thread-safe: the message goes to every client subscribed to `channel`, stamped
  // `timestamp_ns`.
  void publish(std::uint32_t channel, std::uint64_t timestamp_ns, std::string payload) override;
  // Thread-safe: the current time, to every client.
  void broadcast_time(std::uint64_t timestamp_ns) override;
  // Clients connected now.
  int clients() const;
  // Messages not sent to a slow client, so far.
  std::uint64_t dropped() const;
  // Sends what was published to every client (waiting at most `seconds`), then closes the
  // connections normally and stops listening.
  void shutdown(double seconds);

  struct State;  // what the server's thread owns (foxglove_server.cpp)

 private:
  std::shared_ptr<State> state_;
  std::uint16_t port_ = 0;
};

}  // namespace uavcov::foxglove
