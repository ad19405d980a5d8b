#pragma once
// Reads an MCAP file record by record, in file order (the order its writer wrote the messages):
// what `uavcov replay` needs, and what the tests use to look inside a recording. Uncompressed
// chunks only (as Writer makes them). Checks the magic at both ends, every record's bounds, the
// CRC of every chunk and of the data section when they are given.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace uavcov::mcap {

// A file that is not a readable MCAP file: the message names the file and the byte offset.
class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Schema {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::string data;
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
};

struct MessageView {
  std::uint16_t channel = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;      // ns
  std::uint64_t publish_time = 0;  // ns
  const std::uint8_t* data = nullptr;  // valid during the callback only
  std::size_t size = 0;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0, message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

class Reader {
 public:
  // @throws FormatError when the file cannot be opened or does not start with the magic.
  explicit Reader(const std::filesystem::path& file);

  // Reads the whole file, handing every message to `on_message` in file order; schemas,
  // channels and metadata are known once met (before their messages, in a well-formed file).
  // @throws FormatError for a malformed file (also a message on a channel not defined before it).
  void read(const std::function<void(const MessageView&)>& on_message);

  const std::string& profile() const { return profile_; }
  const std::string& library() const { return library_; }
  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }
  const std::map<std::string, std::map<std::string, std::string>>& metadata() const {
    return metadata_;
  }
  // From the summary section (after read()): absent when the file has none.
  const Statistics* statistics() const { return has_statistics_ ? &statistics_ : nullptr; }
  // Whether read() met the footer and the closing magic (a complete file).
  bool complete() const { return complete_; }

 private:
  [[noreturn]] void fail(std::uint64_t at, const std::string& what) const;
  void record(std::uint8_t op, const std::uint8_t* body, std::size_t size, std::uint64_t at,
              bool in_chunk, const std::function<void(const MessageView&)>& on_message);

  std::filesystem::path file_;
  std::ifstream in_;
  std::string profile_, library_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::map<std::string, std::map<std::string, std::string>> metadata_;
  Statistics statistics_;
  bool has_statistics_ = false;
  bool complete_ = false;
};

}  // namespace uavcov::mcap
