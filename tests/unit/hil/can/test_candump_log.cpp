// candump -L lines <-> frames (the format can-utils' candump writes and canplayer reads).
#include <gtest/gtest.h>

#include <string>

#include "hil/can/candump_log.hpp"

namespace can = syncarm::can;
namespace candump = syncarm::hil::candump;

TEST(CandumpLog, ParsesStandardExtendedRemoteAndEmpty) {
  can::CanFrame f{};
  std::string_view ifn;
  ASSERT_EQ(candump::parseLine("(1700000000.000100) vcan0 181#0000400001000000", f, ifn),
            can::Status::kOk);
  EXPECT_EQ(ifn, "vcan0");
  EXPECT_EQ(f.id, 0x181u);
  EXPECT_EQ(f.dlc, 8);
  EXPECT_EQ(f.data[2], 0x40);
  EXPECT_EQ(f.data[4], 0x01);
  ASSERT_EQ(candump::parseLine("(1.0) can1 12345678#AB\n", f, ifn), can::Status::kOk);
  EXPECT_EQ(f.id, can::kEffFlag | 0x12345678u);
  ASSERT_EQ(candump::parseLine("(1.0) vcan0 701#R", f, ifn), can::Status::kOk);
  EXPECT_TRUE(f.isRemote());
  ASSERT_EQ(candump::parseLine("(1.0) vcan0 080#", f, ifn), can::Status::kOk);
  EXPECT_EQ(f.dlc, 0);
  ASSERT_EQ(candump::parseLine("(1.0) vcan0 20000040#0000000000000000", f, ifn),
            can::Status::kOk);
  EXPECT_TRUE(f.isError());
  EXPECT_FALSE(f.isExtended());
}

TEST(CandumpLog, RefusesBadLines) {
  can::CanFrame f{};
  std::string_view ifn;
  for (const char* l :
       {"", "vcan0 181#00", "(1.0) vcan0", "(1.0) vcan0 18#00", "(1.0) vcan0 181#0",
        "(1.0) vcan0 181#000000000000000000", "(1.0) vcan0 1G1#00", "(1.0) vcan0 181#ZZ"}) {
    EXPECT_EQ(candump::parseLine(l, f, ifn), can::Status::kMalformed) << l;
  }
}

TEST(CandumpLog, FormatsWhatItParses) {
  can::CanFrame f{};
  f.id = 0x205;
  f.dlc = 6;
  f.data = {0x40, 0x42, 0x0F, 0x00, 0x0F, 0x00, 0, 0};
  char buf[40];
  ASSERT_GT(candump::formatFrame(f, buf, sizeof buf), 0u);
  EXPECT_STREQ(buf, "205#40420F000F00");
  can::CanFrame g{};
  std::string_view ifn;
  ASSERT_EQ(candump::parseLine(std::string("(0.0) vcan0 ") + buf, g, ifn), can::Status::kOk);
  EXPECT_EQ(g, f);
}
