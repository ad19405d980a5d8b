#pragma once
// A small MCAP writer (https://mcap.dev/spec): no MCAP library is packaged for Debian. It writes
// what the format's readers use to index a file: messages in uncompressed chunks, each followed
// by its message indexes; then the summary section (schemas, channels, statistics, chunk and
// metadata indexes) with its summary offsets, and the footer, with the CRC-32 of every chunk, of
// the data section and of the summary. Schemas and channels are also written into the chunk where
// they are added, so that a streaming reader meets them before their messages.
// Not thread-safe: one caller at a time.
#include "crc32.hpp"
#include "mcap_format.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace uavcov::mcap {

struct WriterOptions {
  std::string profile;                 // empty: no well-known profile
  std::string library = "uavcov";      // the Header's library field
  std::size_t chunk_size = 1u << 20;   // bytes of records after which a chunk is closed
};

class Writer {
 public:
  // @throws std::runtime_error when the file cannot be created.
  explicit Writer(const std::filesystem::path& file, WriterOptions options = {});
  // Closes the file if close() was not called (errors are then lost: call close()).
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Ids count from 1 (schema 0 means none) and from 0 (channels).
  std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::string_view data);
  std::uint16_t add_channel(std::uint16_t schema_id, std::string_view topic,
                            std::string_view message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  // Times in nanoseconds. Each channel's messages are numbered 0, 1, ... in the order written.
  // @throws std::runtime_error when the file cannot be written.
  void write(std::uint16_t channel, std::uint64_t log_time, std::uint64_t publish_time,
             const void* data, std::size_t size);
  void add_metadata(std::string_view name, const std::map<std::string, std::string>& values);
  // Writes the last chunk, the summary and the footer. @throws std::runtime_error.
  void close();

  std::uint64_t message_count() const { return message_count_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  struct ChunkIndex {
    std::uint64_t start_time = 0, end_time = 0, offset = 0, length = 0;
    std::map<std::uint16_t, std::uint64_t> message_index_offsets;
    std::uint64_t message_index_length = 0, size = 0;
  };
  struct MetadataIndex {
    std::uint64_t offset = 0, length = 0;
    std::string name;
  };

  void emit(const Bytes& bytes);  // into the data section, CRC kept
  void emit_raw(const void* p, std::size_t n);
  void flush_chunk();
  void check_open() const;

  std::filesystem::path file_;
  WriterOptions options_;
  std::FILE* out_ = nullptr;
  std::uint64_t position_ = 0;
  Crc32 data_crc_;
  bool closed_ = false;

  Bytes schemas_;   // the summary's copies
  Bytes channels_;
  std::uint16_t next_schema_ = 1;
  std::uint16_t next_channel_ = 0;
  std::vector<std::uint32_t> sequence_;  // next sequence number, by channel

  Bytes chunk_;  // the open chunk's records
  bool chunk_has_messages_ = false;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;

  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;
  std::uint64_t message_count_ = 0;
  std::uint64_t start_time_ = 0, end_time_ = 0;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
};

}  // namespace uavcov::mcap
