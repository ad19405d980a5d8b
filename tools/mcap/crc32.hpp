#pragma once
// CRC-32 as MCAP uses it (ISO-HDLC: polynomial 0x04C11DB7 reflected, initial and final value
// 0xFFFFFFFF; the zlib one), computed incrementally so that a writer can keep the CRC of
// everything it wrote without reading it back.
#include <cstddef>
#include <cstdint>

namespace uavcov::mcap {

class Crc32 {
 public:
  void update(const void* data, std::size_t size);
  std::uint32_t value() const { return ~state_; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

std::uint32_t crc32(const void* data, std::size_t size);

}  // namespace uavcov::mcap
