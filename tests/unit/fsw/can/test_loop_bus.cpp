// In-memory bus: broadcast without self-reception, filters, full queues, bus-off.
#include <gtest/gtest.h>

#include <array>

#include "fsw/can/loop_bus.hpp"

namespace can = syncarm::can;

TEST(LoopBus, BroadcastsToEveryOtherPort) {
  can::LoopBus bus;
  can::CanFrame f{};
  f.id = 0x123;
  f.dlc = 2;
  f.data[0] = 1;
  ASSERT_EQ(bus.port(0).send(f), can::Status::kOk);
  can::CanFrame got{};
  EXPECT_EQ(bus.port(0).receive(got, 0), can::Status::kTimeout);  // not its own frame
  for (std::size_t i = 1; i < can::kLoopPorts; ++i) {
    ASSERT_EQ(bus.port(i).receive(got, 0), can::Status::kOk);
    EXPECT_EQ(got, f);
  }
}

TEST(LoopBus, FiltersAndCountsDrops) {
  can::LoopBus bus;
  const std::array<can::CanFilter, 1> flt{{{0x080, 0x7FF}}};
  ASSERT_EQ(bus.port(1).setFilters(flt), can::Status::kOk);
  can::CanFrame f{};
  f.id = 0x081;
  ASSERT_EQ(bus.port(0).send(f), can::Status::kOk);
  can::CanFrame got{};
  EXPECT_EQ(bus.port(1).receive(got, 0), can::Status::kTimeout);
  EXPECT_EQ(bus.port(1).stats().rxFiltered, 1u);
  for (std::size_t i = 0; i < can::kLoopQueue + 3; ++i)
    ASSERT_EQ(bus.port(0).send(f), can::Status::kOk);
  EXPECT_EQ(bus.port(2).stats().dropped, 4u);  // 1 + 515 sent, 512 fit
}

TEST(LoopBus, BusOffRefusesSendsAndErrorFramesReachEveryPort) {
  can::LoopBus bus;
  bus.setBusOff(true);
  can::CanFrame f{};
  EXPECT_EQ(bus.port(0).send(f), can::Status::kBusOff);
  bus.setBusOff(false);
  const std::array<can::CanFilter, 1> flt{{{0x080, 0x7FF}}};
  ASSERT_EQ(bus.port(3).setFilters(flt), can::Status::kOk);
  can::CanFrame err{};
  err.id = can::kErrFlag | can::kErrBusOff;
  err.dlc = 8;
  ASSERT_EQ(bus.inject(err), can::Status::kOk);
  can::CanFrame got{};
  EXPECT_EQ(bus.port(3).receive(got, 0), can::Status::kBusOff);
  EXPECT_EQ(bus.port(3).busState(), can::BusState::kBusOff);
  err.id = can::kErrFlag | can::kErrCrtl;
  err.data[1] = can::kCrtlTxPassive;
  ASSERT_EQ(bus.inject(err), can::Status::kOk);
  EXPECT_EQ(bus.port(4).receive(got, 0), can::Status::kBusOff);  // the first one
  EXPECT_EQ(bus.port(4).receive(got, 0), can::Status::kErrorFrame);
  EXPECT_EQ(bus.port(4).busState(), can::BusState::kErrorPassive);
}
