#pragma once
// Expected decoding of tests/unit/fsw/canopen/data/drives_one_tick.log: the
// drives' side of one tick as candump logs it. Values computed by hand from
// the bytes (little-endian int32, 2^24 increments per revolution):
//   181 pos 0x00400000 =  2^22        ->  pi/2 rad           vel 0
//   182 pos 0xFFC00000 = -2^22        -> -pi/2 rad           vel 0x00010000 = 2^16 -> 2pi/256 rad/s
//   183 pos 0x01000000 =  2^24        ->  2pi rad            vel 0
//   184 pos -1, vel -1 counts         -> -2pi/2^24
//   185 pos 1 count, vel -2 counts
//   186 pos 0x80000000 = -2^31        -> -256 pi rad         vel 0xC0000000 = -2^30 -> -128 pi
//   rad/s 187 pos 0xFF000000 = -2^24        -> -2pi rad            vel 0x05F5E100 = 1e8 counts
//   705#05 heartbeat operational; 086 EMCY 0x8311, error register 0x81, detail bytes 80 51 F0 08 =
//   0x08F05180 ; 123 unknown; 183 with dlc 2: wrong DLC (node 3 keeps the first TPDO1).

#include <gtest/gtest.h>

#include <numbers>

#include "fsw/canopen/master.hpp"

namespace syncarm::canopen::test {

inline void expectReplayDecoding(const canopen::Master& m) {
  namespace co = syncarm::canopen;
  constexpr double pi = std::numbers::pi;
  constexpr double inc = 2.0 * pi / 16777216.0;
  const double pos[7] = {pi / 2, -pi / 2, 2 * pi, -inc, inc, -256 * pi, -2 * pi};
  const double vel[7] = {0, 2 * pi / 256, 0, -inc, -2 * inc, -128 * pi, 1e8 * inc};
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_TRUE(m.health(static_cast<std::uint8_t>(i + 1)).tpdoSeen) << i;
    EXPECT_DOUBLE_EQ(m.joint(i).position, pos[i]) << i;
    EXPECT_DOUBLE_EQ(m.joint(i).velocity, vel[i]) << i;
  }
  EXPECT_EQ(m.health(5).state, co::NmtState::kOperational);
  EXPECT_EQ(m.health(6).lastEmcyCode, 0x8311);
  EXPECT_EQ(m.health(6).lastEmcyDetail, 0x08F05180);
  EXPECT_NE(m.health(6).faults & co::kFaultEmcy, 0);
  EXPECT_EQ(m.counters().unknownCob, 1u);
  EXPECT_EQ(m.counters().wrongDlc, 1u);
}

}  // namespace syncarm::canopen::test
