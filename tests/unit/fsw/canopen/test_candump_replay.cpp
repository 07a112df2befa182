// Replays a candump log (can-utils format) through the FSW's master over the
// in-memory bus and checks its decoding against values computed by hand.
// The vcan harness replays the same file with canplayer onto vcan0
// (tests/sil/vcan), where the master listens on a SocketCAN port.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "fsw/can/loop_bus.hpp"
#include "hil/can/candump_log.hpp"
#include "replay_check.hpp"

namespace can = syncarm::can;
namespace co = syncarm::canopen;

TEST(CandumpReplay, MasterDecodesALoggedTick) {
  can::LoopBus bus;
  co::Master master(bus.port(0));
  ASSERT_EQ(master.configure(), co::MasterStatus::kOk);
  ASSERT_EQ(master.sendSync(0), co::MasterStatus::kOk);
  std::ifstream in(SYNCARM_CANOPEN_DATA "/drives_one_tick.log");
  ASSERT_TRUE(in.good());
  std::string line;
  int frames = 0;
  while (std::getline(in, line)) {
    can::CanFrame f{};
    std::string_view ifn;
    ASSERT_EQ(syncarm::hil::candump::parseLine(line, f, ifn), can::Status::kOk) << line;
    ASSERT_EQ(bus.inject(f), can::Status::kOk);
    ++frames;
  }
  EXPECT_EQ(frames, 11);
  (void)master.collect(0);  // node 6's EMCY makes it kNodeFault; checked below
  // collect stops once every node answered; the rest is read with the next SYNC.
  ASSERT_EQ(master.sendSync(1), co::MasterStatus::kOk);
  syncarm::canopen::test::expectReplayDecoding(master);
}
