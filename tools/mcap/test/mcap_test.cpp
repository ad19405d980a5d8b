// The MCAP writer and reader: the CRC, the file's layout as the spec lays it out (checked here
// byte by byte, independently of our reader), and the reader on good and broken files. That the
// format's reference readers read our files is tested with them (tests/record).
#include "crc32.hpp"
#include "mcap_format.hpp"
#include "mcap_reader.hpp"
#include "mcap_writer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace uavcov::mcap {
namespace {

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / name;
}

std::vector<std::uint8_t> slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void spit(const std::filesystem::path& file, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::uint64_t u64_at(const std::vector<std::uint8_t>& b, std::size_t at) {
  Cursor c(b.data() + at, 8);
  return c.u64();
}

// A file of `n` messages alternating over two channels of one schema, message i at log time
// 1000 + i, publish time 500 + i, payload "m<i>"; small chunks so that there are several.
void write_sample(const std::filesystem::path& file, int n) {
  Writer w(file, {"", "uavcov-test", 256});
  const std::uint16_t schema = w.add_schema("pkg::Thing", "omgidl", "module pkg { struct Thing { long x; }; };");
  const std::uint16_t a = w.add_channel(schema, "a", "cdr", {{"k", "v"}});
  const std::uint16_t b = w.add_channel(schema, "b", "cdr");
  w.add_metadata("run", {{"seed", "3"}});
  for (int i = 0; i < n; ++i) {
    std::string payload = std::to_string(i);
    payload.insert(0, 1, 'm');  // (not "m" + ...: a false -Wrestrict of GCC 12)
    w.write(i % 2 == 0 ? a : b, 1000 + static_cast<std::uint64_t>(i), 500 + static_cast<std::uint64_t>(i),
            payload.data(), payload.size());
  }
  w.close();
}

TEST(Crc32, CheckValueAndIncremental) {
  // The CRC-32/ISO-HDLC check value of "123456789" is 0xCBF43926 (the catalogue's).
  const char* text = "123456789";
  EXPECT_EQ(crc32(text, 9), 0xCBF43926u);
  EXPECT_EQ(crc32(text, 0), 0u);
  // Split anywhere (the 4-byte path and the byte path meet), the same value.
  for (std::size_t cut = 0; cut <= 9; ++cut) {
    Crc32 c;
    c.update(text, cut);
    c.update(text + cut, 9 - cut);
    EXPECT_EQ(c.value(), 0xCBF43926u) << "cut at " << cut;
  }
}

TEST(McapWriter, LayoutFollowsTheSpec) {
  // GIVEN a file of 40 messages in chunks of about 256 bytes
  const auto file = scratch("layout.mcap");
  write_sample(file, 40);
  const std::vector<std::uint8_t> b = slurp(file);
  ASSERT_GT(b.size(), 2 * sizeof kMagic + 29);

  // THEN it starts and ends with the magic, and the footer (the last record) points at the
  // summary and at the summary offsets
  EXPECT_EQ(std::memcmp(b.data(), kMagic, 8), 0);
  EXPECT_EQ(std::memcmp(b.data() + b.size() - 8, kMagic, 8), 0);
  const std::size_t footer = b.size() - 8 - 29;
  ASSERT_EQ(b[footer], static_cast<std::uint8_t>(Op::footer));
  EXPECT_EQ(u64_at(b, footer + 1), 20u);
  const std::uint64_t summary_start = u64_at(b, footer + 9);
  const std::uint64_t offsets_start = u64_at(b, footer + 17);
  Cursor crc_field(b.data() + footer + 25, 4);
  EXPECT_EQ(crc_field.u32(), crc32(b.data() + summary_start, footer + 25 - summary_start));

  // AND the Data End record just before the summary holds the CRC of everything before it
  const std::size_t data_end = summary_start - (kRecordPrefix + 4);
  ASSERT_EQ(b[data_end], static_cast<std::uint8_t>(Op::data_end));
  Cursor data_crc(b.data() + data_end + 9, 4);
  EXPECT_EQ(data_crc.u32(), crc32(b.data(), data_end));

  // AND every summary offset names a group of records of its opcode, and together they tile the
  // summary up to the offsets
  std::map<std::uint8_t, std::pair<std::uint64_t, std::uint64_t>> groups;
  for (std::size_t at = offsets_start; at < footer;) {
    ASSERT_EQ(b[at], static_cast<std::uint8_t>(Op::summary_offset));
    Cursor c(b.data() + at + 9, 17);
    const std::uint8_t op = c.u8();
    const std::uint64_t start = c.u64();
    groups[op] = {start, c.u64()};
    at += kRecordPrefix + u64_at(b, at + 1);
  }
  for (Op op : {Op::schema, Op::channel, Op::statistics, Op::chunk_index, Op::metadata_index}) {
    ASSERT_EQ(groups.count(static_cast<std::uint8_t>(op)), 1u) << "group " << int(op);
  }
  std::uint64_t tiled = 0;
  for (const auto& [op, g] : groups) {
    for (std::uint64_t at = g.first; at < g.first + g.second;) {
      EXPECT_EQ(b[at], op);
      at += kRecordPrefix + u64_at(b, at + 1);
    }
    tiled += g.second;
  }
  EXPECT_EQ(tiled, offsets_start - summary_start);

  // AND each chunk index points at a chunk whose CRC matches, and at message indexes whose
  // entries point at messages of their channel with their log time
  std::uint64_t messages = 0, chunks = 0;
  const auto [ci, ci_length] = groups[static_cast<std::uint8_t>(Op::chunk_index)];
  for (std::uint64_t at = ci; at < ci + ci_length; at += kRecordPrefix + u64_at(b, at + 1)) {
    ++chunks;
    Cursor c(b.data() + at + 9, u64_at(b, at + 1));
    const std::uint64_t start_time = c.u64(), end_time = c.u64();
    const std::uint64_t chunk_at = c.u64(), chunk_length = c.u64();
    Cursor offsets = c.take(c.u32());
    const std::uint64_t index_length = c.u64();
    EXPECT_EQ(c.string(), "");
    const std::uint64_t compressed = c.u64(), uncompressed = c.u64();
    EXPECT_EQ(compressed, uncompressed);
    ASSERT_EQ(b[chunk_at], static_cast<std::uint8_t>(Op::chunk));
    EXPECT_EQ(chunk_length, kRecordPrefix + u64_at(b, chunk_at + 1));
    Cursor chunk(b.data() + chunk_at + 9, chunk_length - 9);
    EXPECT_EQ(chunk.u64(), start_time);
    EXPECT_EQ(chunk.u64(), end_time);
    EXPECT_EQ(chunk.u64(), uncompressed);
    const std::uint32_t crc = chunk.u32();
    EXPECT_EQ(chunk.string(), "");
    const std::uint64_t records_length = chunk.u64();
    ASSERT_EQ(records_length, uncompressed);
    const std::uint8_t* records = chunk.here();
    EXPECT_EQ(crc, crc32(records, records_length));
    // The message indexes follow the chunk at once.
    std::uint64_t indexes = 0;
    while (offsets.left() > 0) {
      const std::uint16_t channel = offsets.u16();
      const std::uint64_t index_at = offsets.u64();
      ASSERT_EQ(b[index_at], static_cast<std::uint8_t>(Op::message_index));
      EXPECT_GE(index_at, chunk_at + chunk_length);
      indexes += kRecordPrefix + u64_at(b, index_at + 1);
      Cursor mi(b.data() + index_at + 9, u64_at(b, index_at + 1));
      EXPECT_EQ(mi.u16(), channel);
      Cursor entries = mi.take(mi.u32());
      while (entries.left() > 0) {
        const std::uint64_t time = entries.u64(), offset = entries.u64();
        ASSERT_LT(offset, records_length);
        ASSERT_EQ(records[offset], static_cast<std::uint8_t>(Op::message));
        Cursor m(records + offset + 9, 14);
        EXPECT_EQ(m.u16(), channel);
        m.u32();
        EXPECT_EQ(m.u64(), time);
        EXPECT_GE(time, start_time);
        EXPECT_LE(time, end_time);
        ++messages;
      }
    }
    EXPECT_EQ(indexes, index_length);
  }
  EXPECT_GT(chunks, 2u);
  EXPECT_EQ(messages, 40u);
}

TEST(McapReader, ReadsWhatWasWrittenInOrder) {
  const auto file = scratch("roundtrip.mcap");
  write_sample(file, 40);
  Reader r(file);
  std::vector<std::string> payloads;
  std::vector<std::uint32_t> sequences;
  r.read([&](const MessageView& m) {
    payloads.emplace_back(reinterpret_cast<const char*>(m.data), m.size);
    sequences.push_back(m.sequence);
    EXPECT_EQ(m.log_time, 1000 + payloads.size() - 1);
    EXPECT_EQ(m.publish_time, 500 + payloads.size() - 1);
    EXPECT_EQ(m.channel, (payloads.size() - 1) % 2);
  });
  ASSERT_EQ(payloads.size(), 40u);
  EXPECT_EQ(payloads[0], "m0");
  EXPECT_EQ(payloads[39], "m39");
  EXPECT_EQ(sequences[0], 0u);
  EXPECT_EQ(sequences[1], 0u);  // per channel
  EXPECT_EQ(sequences[39], 19u);
  EXPECT_TRUE(r.complete());
  EXPECT_EQ(r.library(), "uavcov-test");
  ASSERT_EQ(r.schemas().size(), 1u);
  EXPECT_EQ(r.schemas().at(1).name, "pkg::Thing");
  EXPECT_EQ(r.schemas().at(1).encoding, "omgidl");
  ASSERT_EQ(r.channels().size(), 2u);
  EXPECT_EQ(r.channels().at(0).topic, "a");
  EXPECT_EQ(r.channels().at(0).metadata.at("k"), "v");
  EXPECT_EQ(r.metadata().at("run").at("seed"), "3");
  ASSERT_NE(r.statistics(), nullptr);
  EXPECT_EQ(r.statistics()->message_count, 40u);
  EXPECT_EQ(r.statistics()->channel_message_counts.at(1), 20u);
  EXPECT_EQ(r.statistics()->message_start_time, 1000u);
  EXPECT_EQ(r.statistics()->message_end_time, 1039u);
  EXPECT_EQ(r.statistics()->metadata_count, 1u);
}

TEST(McapReader, EmptyRecordingIsValid) {
  const auto file = scratch("empty.mcap");
  {
    Writer w(file);
    w.add_channel(0, "nothing", "json");
    w.close();
  }
  Reader r(file);
  int n = 0;
  r.read([&](const MessageView&) { ++n; });
  EXPECT_EQ(n, 0);
  EXPECT_TRUE(r.complete());
  EXPECT_EQ(r.channels().size(), 1u);
}

TEST(McapReader, RefusesBrokenFiles) {
  const auto file = scratch("broken.mcap");
  write_sample(file, 40);
  const std::vector<std::uint8_t> good = slurp(file);

  // A byte flipped inside the first message's payload: the chunk's CRC says so.
  std::vector<std::uint8_t> flipped = good;
  const std::string needle = "m0";
  const auto it = std::search(flipped.begin(), flipped.end(), needle.begin(), needle.end());
  ASSERT_NE(it, flipped.end());
  *it = 'X';
  spit(file, flipped);
  try {
    Reader(file).read({});
    FAIL() << "a corrupted chunk was read";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("CRC"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }

  // Cut inside a record: an error naming where.
  spit(file, std::vector<std::uint8_t>(good.begin(), good.begin() + 100));
  EXPECT_THROW(Reader(file).read({}), FormatError);

  // Not an MCAP file at all.
  spit(file, {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd'});
  EXPECT_THROW(Reader r(file), FormatError);
}

TEST(McapReader, TruncatedAtARecordBoundaryReadsWhatIsThere) {
  // GIVEN a file cut right after its header record (as if the writer died there)
  const auto file = scratch("cut.mcap");
  write_sample(file, 4);
  std::vector<std::uint8_t> b = slurp(file);
  const std::size_t header_end = 8 + kRecordPrefix + u64_at(b, 9);
  b.resize(header_end);
  spit(file, b);
  // THEN it reads without messages, and says it is not complete
  Reader r(file);
  int n = 0;
  r.read([&](const MessageView&) { ++n; });
  EXPECT_EQ(n, 0);
  EXPECT_FALSE(r.complete());
}

}  // namespace
}  // namespace uavcov::mcap
