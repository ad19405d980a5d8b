#include "mcap_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace uavcov::mcap {

namespace {

void schema_record(Bytes& b, std::uint16_t id, std::string_view name, std::string_view encoding,
                   std::string_view data) {
  const std::size_t at = b.begin_record(Op::schema);
  b.u16(id);
  b.string(name);
  b.string(encoding);
  b.string(data);  // uint32 length, then the bytes
  b.end_record(at);
}

void channel_record(Bytes& b, std::uint16_t id, std::uint16_t schema, std::string_view topic,
                    std::string_view encoding, const std::map<std::string, std::string>& metadata) {
  const std::size_t at = b.begin_record(Op::channel);
  b.u16(id);
  b.u16(schema);
  b.string(topic);
  b.string(encoding);
  const std::size_t map_at = b.size();
  b.u32(0);
  for (const auto& [k, v] : metadata) {
    b.string(k);
    b.string(v);
  }
  b.patch_u32(map_at, static_cast<std::uint32_t>(b.size() - map_at - 4));
  b.end_record(at);
}

}  // namespace

Writer::Writer(const std::filesystem::path& file, WriterOptions options)
    : file_(file), options_(std::move(options)) {
  out_ = std::fopen(file.c_str(), "wb");
  if (out_ == nullptr) {
    throw std::runtime_error("cannot create " + file.string() + ": " + std::strerror(errno));
  }
  try {
    emit_raw(kMagic, sizeof kMagic);
    Bytes header;
    const std::size_t at = header.begin_record(Op::header);
    header.string(options_.profile);
    header.string(options_.library);
    header.end_record(at);
    emit(header);
  } catch (...) {
    std::fclose(out_);
    throw;
  }
}

Writer::~Writer() {
  if (closed_ || out_ == nullptr) return;
  try {
    close();
  } catch (const std::exception&) {
    // Nobody to tell from a destructor; close() reports errors to those who call it.
  }
  if (out_ != nullptr) std::fclose(out_);
}

void Writer::check_open() const {
  if (closed_) throw std::logic_error("MCAP writer used after close()");
}

void Writer::emit_raw(const void* p, std::size_t n) {
  if (std::fwrite(p, 1, n, out_) != n) {
    throw std::runtime_error("cannot write " + file_.string() + ": " + std::strerror(errno));
  }
  data_crc_.update(p, n);
  position_ += n;
}

void Writer::emit(const Bytes& bytes) { emit_raw(bytes.data().data(), bytes.size()); }

std::uint16_t Writer::add_schema(std::string_view name, std::string_view encoding,
                                 std::string_view data) {
  check_open();
  const std::uint16_t id = next_schema_++;
  schema_record(schemas_, id, name, encoding, data);
  schema_record(chunk_, id, name, encoding, data);
  return id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, std::string_view topic,
                                  std::string_view message_encoding,
                                  const std::map<std::string, std::string>& metadata) {
  check_open();
  const std::uint16_t id = next_channel_++;
  channel_record(channels_, id, schema_id, topic, message_encoding, metadata);
  channel_record(chunk_, id, schema_id, topic, message_encoding, metadata);
  sequence_.push_back(0);
  return id;
}

void Writer::write(std::uint16_t channel, std::uint64_t log_time, std::uint64_t publish_time,
                   const void* data, std::size_t size) {
  check_open();
  if (channel >= sequence_.size()) throw std::logic_error("MCAP message on an unknown channel");
  if (!chunk_has_messages_) {
    chunk_start_ = chunk_end_ = log_time;
    chunk_has_messages_ = true;
  }
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  chunk_index_[channel].emplace_back(log_time, chunk_.size());
  const std::size_t at = chunk_.begin_record(Op::message);
  chunk_.u16(channel);
  chunk_.u32(sequence_[channel]++);
  chunk_.u64(log_time);
  chunk_.u64(publish_time);
  chunk_.raw(data, size);
  chunk_.end_record(at);

  if (message_count_ == 0) start_time_ = end_time_ = log_time;
  start_time_ = std::min(start_time_, log_time);
  end_time_ = std::max(end_time_, log_time);
  ++message_count_;
  ++channel_counts_[channel];
  if (chunk_.size() >= options_.chunk_size) flush_chunk();
}

void Writer::flush_chunk() {
  if (chunk_.size() == 0) return;
  ChunkIndex index;
  index.start_time = chunk_has_messages_ ? chunk_start_ : 0;
  index.end_time = chunk_has_messages_ ? chunk_end_ : 0;
  index.offset = position_;
  index.size = chunk_.size();

  Bytes head;  // the chunk record up to its records, which follow as they are
  head.u8(static_cast<std::uint8_t>(Op::chunk));
  const std::string_view compression;  // none
  const std::uint64_t body = 8 + 8 + 8 + 4 + 4 + compression.size() + 8 + chunk_.size();
  head.u64(body);
  head.u64(index.start_time);
  head.u64(index.end_time);
  head.u64(chunk_.size());
  head.u32(crc32(chunk_.data().data(), chunk_.size()));
  head.string(compression);
  head.u64(chunk_.size());
  emit(head);
  emit(chunk_);
  index.length = kRecordPrefix + body;

  const std::uint64_t indexes_at = position_;
  Bytes indexes;
  for (const auto& [channel, entries] : chunk_index_) {
    index.message_index_offsets[channel] = indexes_at + indexes.size();
    const std::size_t at = indexes.begin_record(Op::message_index);
    indexes.u16(channel);
    indexes.u32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, offset] : entries) {
      indexes.u64(time);
      indexes.u64(offset);
    }
    indexes.end_record(at);
  }
  emit(indexes);
  index.message_index_length = indexes.size();
  chunk_indexes_.push_back(std::move(index));

  chunk_.data().clear();
  chunk_index_.clear();
  chunk_has_messages_ = false;
}

void Writer::add_metadata(std::string_view name, const std::map<std::string, std::string>& values) {
  check_open();
  flush_chunk();  // metadata records live outside chunks
  Bytes b;
  const std::size_t at = b.begin_record(Op::metadata);
  b.string(name);
  const std::size_t map_at = b.size();
  b.u32(0);
  for (const auto& [k, v] : values) {
    b.string(k);
    b.string(v);
  }
  b.patch_u32(map_at, static_cast<std::uint32_t>(b.size() - map_at - 4));
  b.end_record(at);
  metadata_indexes_.push_back({position_, b.size(), std::string(name)});
  emit(b);
}

void Writer::close() {
  if (closed_) return;
  flush_chunk();
  closed_ = true;

  Bytes end;
  const std::size_t end_at = end.begin_record(Op::data_end);
  end.u32(data_crc_.value());
  end.end_record(end_at);
  emit(end);

  // The summary: one group per record kind, each pointed at by a summary offset.
  const std::uint64_t summary_start = position_;
  Bytes summary;
  struct Group {
    Op op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  const auto group = [&](Op op, const auto& fill) {
    const std::size_t from = summary.size();
    fill();
    if (summary.size() > from) groups.push_back({op, summary_start + from, summary.size() - from});
  };
  group(Op::schema, [&] { summary.raw(schemas_.data().data(), schemas_.size()); });
  group(Op::channel, [&] { summary.raw(channels_.data().data(), channels_.size()); });
  group(Op::statistics, [&] {
    const std::size_t at = summary.begin_record(Op::statistics);
    summary.u64(message_count_);
    summary.u16(static_cast<std::uint16_t>(next_schema_ - 1));
    summary.u32(next_channel_);
    summary.u32(0);  // attachments
    summary.u32(static_cast<std::uint32_t>(metadata_indexes_.size()));
    summary.u32(static_cast<std::uint32_t>(chunk_indexes_.size()));
    summary.u64(start_time_);
    summary.u64(end_time_);
    summary.u32(static_cast<std::uint32_t>(channel_counts_.size() * 10));
    for (const auto& [channel, n] : channel_counts_) {
      summary.u16(channel);
      summary.u64(n);
    }
    summary.end_record(at);
  });
  group(Op::chunk_index, [&] {
    for (const ChunkIndex& c : chunk_indexes_) {
      const std::size_t at = summary.begin_record(Op::chunk_index);
      summary.u64(c.start_time);
      summary.u64(c.end_time);
      summary.u64(c.offset);
      summary.u64(c.length);
      summary.u32(static_cast<std::uint32_t>(c.message_index_offsets.size() * 10));
      for (const auto& [channel, offset] : c.message_index_offsets) {
        summary.u16(channel);
        summary.u64(offset);
      }
      summary.u64(c.message_index_length);
      summary.string("");  // compression
      summary.u64(c.size);  // compressed size: stored as it is
      summary.u64(c.size);
      summary.end_record(at);
    }
  });
  group(Op::metadata_index, [&] {
    for (const MetadataIndex& m : metadata_indexes_) {
      const std::size_t at = summary.begin_record(Op::metadata_index);
      summary.u64(m.offset);
      summary.u64(m.length);
      summary.string(m.name);
      summary.end_record(at);
    }
  });
  const std::uint64_t offsets_start = summary_start + summary.size();
  for (const Group& g : groups) {
    const std::size_t at = summary.begin_record(Op::summary_offset);
    summary.u8(static_cast<std::uint8_t>(g.op));
    summary.u64(g.start);
    summary.u64(g.length);
    summary.end_record(at);
  }
  // The footer; its CRC covers the summary and the footer's fields before it.
  summary.u8(static_cast<std::uint8_t>(Op::footer));
  summary.u64(8 + 8 + 4);
  summary.u64(summary_start);
  summary.u64(offsets_start);
  summary.u32(crc32(summary.data().data(), summary.size()));
  emit(summary);
  emit_raw(kMagic, sizeof kMagic);

  const bool flushed = std::fflush(out_) == 0;
  const bool ok = std::fclose(out_) == 0 && flushed;
  out_ = nullptr;
  if (!ok) throw std::runtime_error("cannot write " + file_.string() + ": " + std::strerror(errno));
}

}  // namespace uavcov::mcap
