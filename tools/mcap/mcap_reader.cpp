#include "mcap_reader.hpp"

#include "crc32.hpp"
#include "mcap_format.hpp"

#include <cstring>

namespace uavcov::mcap {

namespace {

std::map<std::string, std::string> string_map(Cursor& c) {
  Cursor m = c.take(c.u32());
  std::map<std::string, std::string> values;
  while (m.left() > 0) {
    std::string k = m.string();
    values[std::move(k)] = m.string();
  }
  return values;
}

}  // namespace

Reader::Reader(const std::filesystem::path& file) : file_(file), in_(file, std::ios::binary) {
  if (!in_) throw FormatError(file.string() + ": cannot open the file");
  std::uint8_t magic[sizeof kMagic];
  if (!in_.read(reinterpret_cast<char*>(magic), sizeof magic) ||
      std::memcmp(magic, kMagic, sizeof kMagic) != 0) {
    throw FormatError(file.string() + ": not an MCAP file (no MCAP magic at its start)");
  }
}

void Reader::fail(std::uint64_t at, const std::string& what) const {
  throw FormatError(file_.string() + ": byte " + std::to_string(at) + ": " + what);
}

void Reader::read(const std::function<void(const MessageView&)>& on_message) {
  Crc32 data_crc;
  data_crc.update(kMagic, sizeof kMagic);
  bool in_data = true;  // before the Data End record
  Crc32 summary_crc;    // of everything after the Data End record
  std::uint64_t summary_from = 0;
  std::uint64_t at = sizeof kMagic;
  std::vector<std::uint8_t> body;
  for (;;) {
    std::uint8_t prefix[kRecordPrefix];
    in_.read(reinterpret_cast<char*>(prefix), sizeof prefix);
    if (in_.gcount() == 0) return;  // ends without a footer: written by a process that died
    if (in_.gcount() != static_cast<std::streamsize>(sizeof prefix)) fail(at, "the file ends inside a record");
    Cursor p(prefix, sizeof prefix);
    const std::uint8_t op = p.u8();
    const std::uint64_t length = p.u64();
    if (length > (std::uint64_t{1} << 34)) fail(at, "record of " + std::to_string(length) + " bytes");
    body.resize(static_cast<std::size_t>(length));
    if (!in_.read(reinterpret_cast<char*>(body.data()), static_cast<std::streamsize>(length))) {
      fail(at, "the file ends inside a record");
    }
    if (op == static_cast<std::uint8_t>(Op::data_end)) {
      Cursor c(body.data(), body.size());
      try {
        const std::uint32_t expected = c.u32();
        if (expected != 0 && expected != data_crc.value()) fail(at, "the data section's CRC does not match");
      } catch (const std::out_of_range& e) {
        fail(at, e.what());
      }
      in_data = false;
      summary_from = at + kRecordPrefix + length;
    } else if (op == static_cast<std::uint8_t>(Op::footer)) {
      Cursor c(body.data(), body.size());
      try {
        const std::uint64_t summary_start = c.u64();
        c.u64();  // summary offset start
        summary_crc.update(prefix, sizeof prefix);
        summary_crc.update(body.data(), 16);
        const std::uint32_t expected = c.u32();
        if (expected != 0 && summary_start == summary_from && summary_crc.value() != expected) {
          fail(at, "the summary's CRC does not match");
        }
      } catch (const std::out_of_range& e) {
        fail(at, e.what());
      }
      std::uint8_t magic[sizeof kMagic];
      if (!in_.read(reinterpret_cast<char*>(magic), sizeof magic) ||
          std::memcmp(magic, kMagic, sizeof kMagic) != 0) {
        fail(at + kRecordPrefix + length, "no MCAP magic after the footer");
      }
      complete_ = true;
      return;
    } else {
      record(op, body.data(), body.size(), at, false, on_message);
    }
    if (in_data && op != static_cast<std::uint8_t>(Op::data_end)) {
      data_crc.update(prefix, sizeof prefix);
      data_crc.update(body.data(), body.size());
    } else if (!in_data && op != static_cast<std::uint8_t>(Op::data_end)) {
      summary_crc.update(prefix, sizeof prefix);
      summary_crc.update(body.data(), body.size());
    }
    at += kRecordPrefix + length;
  }
}

void Reader::record(std::uint8_t op, const std::uint8_t* data, std::size_t size, std::uint64_t at,
                    bool in_chunk, const std::function<void(const MessageView&)>& on_message) {
  Cursor c(data, size);
  try {
    switch (static_cast<Op>(op)) {
      case Op::header:
        profile_ = c.string();
        library_ = c.string();
        break;
      case Op::schema: {
        Schema s;
        s.id = c.u16();
        s.name = c.string();
        s.encoding = c.string();
        s.data = c.string();
        const auto [it, fresh] = schemas_.try_emplace(s.id, s);
        if (!fresh && (it->second.name != s.name || it->second.data != s.data)) {
          fail(at, "schema " + std::to_string(s.id) + " defined twice, differently");
        }
        break;
      }
      case Op::channel: {
        Channel ch;
        ch.id = c.u16();
        ch.schema_id = c.u16();
        ch.topic = c.string();
        ch.message_encoding = c.string();
        ch.metadata = string_map(c);
        if (ch.schema_id != 0 && schemas_.find(ch.schema_id) == schemas_.end()) {
          fail(at, "channel " + ch.topic + " names schema " + std::to_string(ch.schema_id) +
                       ", not defined before it");
        }
        const auto [it, fresh] = channels_.try_emplace(ch.id, ch);
        if (!fresh && (it->second.topic != ch.topic || it->second.schema_id != ch.schema_id)) {
          fail(at, "channel " + std::to_string(ch.id) + " defined twice, differently");
        }
        break;
      }
      case Op::message: {
        MessageView m;
        m.channel = c.u16();
        m.sequence = c.u32();
        m.log_time = c.u64();
        m.publish_time = c.u64();
        m.data = c.here();
        m.size = c.left();
        if (channels_.find(m.channel) == channels_.end()) {
          fail(at, "message on channel " + std::to_string(m.channel) + ", not defined before it");
        }
        if (on_message) on_message(m);
        break;
      }
      case Op::chunk: {
        if (in_chunk) fail(at, "a chunk inside a chunk");
        c.u64();  // message start time
        c.u64();  // message end time
        const std::uint64_t uncompressed = c.u64();
        const std::uint32_t crc = c.u32();
        const std::string compression = c.string();
        Cursor records = c.take(c.u64());
        if (!compression.empty()) {
          fail(at, "a chunk compressed with " + compression + " (uavcov reads uncompressed chunks)");
        }
        if (records.left() != uncompressed) fail(at, "a chunk's size does not match its records");
        if (crc != 0 && crc32(records.here(), records.left()) != crc) {
          fail(at, "a chunk's CRC does not match");
        }
        while (records.left() > 0) {
          const auto offset = static_cast<std::uint64_t>(records.here() - data);
          const std::uint8_t inner = records.u8();
          Cursor inner_body = records.take(records.u64());
          record(inner, inner_body.here(), inner_body.left(), at + kRecordPrefix + offset, true,
                 on_message);
        }
        break;
      }
      case Op::statistics: {
        Statistics s;
        s.message_count = c.u64();
        s.schema_count = c.u16();
        s.channel_count = c.u32();
        c.u32();  // attachments
        s.metadata_count = c.u32();
        s.chunk_count = c.u32();
        s.message_start_time = c.u64();
        s.message_end_time = c.u64();
        Cursor counts = c.take(c.u32());
        while (counts.left() > 0) {
          const std::uint16_t channel = counts.u16();
          s.channel_message_counts[channel] = counts.u64();
        }
        statistics_ = s;
        has_statistics_ = true;
        break;
      }
      case Op::metadata: {
        std::string name = c.string();
        metadata_[std::move(name)] = string_map(c);
        break;
      }
      default:
        break;  // indexes, attachments, unknown opcodes: not needed to read in order
    }
  } catch (const std::out_of_range& e) {
    fail(at, e.what());
  }
}

}  // namespace uavcov::mcap
