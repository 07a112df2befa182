#pragma once
// An encoder of cannelloni's UDP format v2 written for the tests from the
// format document alone (github mguentner/cannelloni doc/udp_format.md),
// independent of fsw/can/cannelloni_codec: header version 2, op code 0
// (DATA), seq, u16 count; per frame u32 can_id, u8 len (MSB set: CAN FD, then
// a flags byte), data (none for RTR); big-endian throughout.
#include <cstdint>
#include <vector>

namespace syncarm::can::test {

struct SpecFrame {
  std::uint32_t id = 0;            ///< canid_t with flags
  bool fd = false;                 ///< CAN FD frame
  std::uint8_t fdFlags = 0;        ///< BRS/ESI bits (FD only)
  std::uint8_t rtrDlc = 0;         ///< the len of an RTR frame (no data on the wire)
  std::vector<std::uint8_t> data;  ///< payload (classic 0..8, FD 0..64)
};

inline void appendBe32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

/// The datagram for `frames` with sequence number `seq`.
inline std::vector<std::uint8_t> specPacket(const std::vector<SpecFrame>& frames,
                                            std::uint8_t seq) {
  std::vector<std::uint8_t> out = {2, 0, seq, static_cast<std::uint8_t>(frames.size() >> 8),
                                   static_cast<std::uint8_t>(frames.size() & 0xFF)};
  for (const SpecFrame& f : frames) {
    appendBe32(out, f.id);
    const bool rtr = (f.id & 0x40000000u) != 0;
    const std::uint8_t len = rtr ? f.rtrDlc : static_cast<std::uint8_t>(f.data.size());
    out.push_back(f.fd ? static_cast<std::uint8_t>(len | 0x80) : len);
    if (f.fd) out.push_back(f.fdFlags);
    if (!rtr) out.insert(out.end(), f.data.begin(), f.data.end());
  }
  return out;
}

}  // namespace syncarm::can::test
