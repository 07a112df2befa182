// Inside the vcan guest (tests/sil/vcan/guest_sil.sh): one SIL episode with
// the joint path over SocketCAN on vcan0 (one socket per drive) and the same
// episode over CAN-over-UDP: the same quantization, the same lockstep, so the
// same bits, which are also those of the reference runner with the bus's
// rounding in its joint path. The harness records vcan0 with candump during the SocketCAN run;
// the second test decodes that recording against the episode's tick count.
// Skips outside the guest (no SYNCARM_CAN_IF).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>

#include "fsw/canopen/codec.hpp"
#include "hil/can/candump_log.hpp"
#include "tests/sil/dds/sil_fixture.hpp"

namespace syncarm::test {
namespace {

namespace co = canopen;

std::uint32_t steps() {
  const char* s = std::getenv("SYNCARM_VCAN_SIL_STEPS");
  return s != nullptr ? static_cast<std::uint32_t>(std::strtoul(s, nullptr, 10)) : 40;
}

struct SilRun {
  syncarm_msg_EpisodeStatus status{};
  std::uint64_t telemetry = 0;
  double wallS = 0.0;
};

SilRun runOver(const ground::JointPath& joints, const std::string& tag) {
  SilPair p("dls", tag, joints);
  const auto t0 = std::chrono::steady_clock::now();
  p.start(2, sim::Campaign::kNominal, steps());
  SilRun r;
  r.status = p.finish();
  r.wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.telemetry = p.telemetryHash();
  p.stop();
  std::printf("%s", p.bridgeLog().c_str());
  return r;
}

TEST(VcanSil, SocketCanEpisodeEqualsTheUdpEpisodeToTheBit) {
  const char* ifName = std::getenv("SYNCARM_CAN_IF");
  if (ifName == nullptr) FAIL() << "SYNCARM_CAN_IF not set: this test runs inside the vcan guest (ctest -R vcan.sil)";
  ground::JointPath socketcan;
  socketcan.udp = false;
  socketcan.canIf = ifName;
  const SilRun v = runOver(socketcan, "#vcan");  // first: the harness's candump records it
  const SilRun u = runOver(ground::JointPath{}, "#udp");
  ASSERT_EQ(v.status.state, 2);
  ASSERT_EQ(u.status.state, 2);
  EXPECT_EQ(v.status.hash, u.status.hash);
  EXPECT_EQ(v.telemetry, u.telemetry);
  // Both are the reference runner with the bus's rounding, bit for bit.
  expectStatusEqualsReference(
      v.status, referenceRun(2, sim::Campaign::kNominal, steps(), {}, canJointQuantization()));
  EXPECT_EQ(v.status.steps, steps());
  const double simS = steps() * 0.3;
  std::printf("vcan-sil: %u agent steps (%.1f s simulated): SocketCAN %.2f s wall (%.2fx real time), "
              "CAN-over-UDP %.2f s wall (%.2fx), sim exchange median %.0f / %.0f us\n",
              steps(), simS, v.wallS, simS / v.wallS, u.wallS, simS / u.wallS,
              v.status.exchange_median_us, u.status.exchange_median_us);
  if (const char* out = std::getenv("SYNCARM_OUT"); out != nullptr && *out != '\0') {
    std::ofstream(std::string(out) + "/vcan_sil.txt")
        << "steps " << steps() << "\nsim_s " << simS << "\nwall_socketcan_s " << v.wallS
        << "\nwall_udp_s " << u.wallS << "\nlast_tick " << steps() * 30 << "\n";
  }
}

// The candump -L recording of the SocketCAN episode: the ICD's frames per tick.
TEST(VcanSil, CandumpRecordingOfTheSilBusDecodes) {
  const char* path = std::getenv("SYNCARM_CANDUMP_LOG");
  if (path == nullptr) FAIL() << "SYNCARM_CANDUMP_LOG not set: the vcan harness sets it (ctest -R vcan.sil)";
  const std::uint64_t last = steps() * 30ULL;  // ticks 0..last
  std::ifstream in(path);
  ASSERT_TRUE(in.good()) << path;
  std::string line;
  std::uint64_t sync = 0, rpdo = 0, tpdo = 0, hb = 0, nmt = 0, emcy = 0, other = 0;
  while (std::getline(in, line)) {
    can::CanFrame f{};
    std::string_view ifn;
    ASSERT_EQ(hil::candump::parseLine(line, f, ifn), can::Status::kOk) << line;
    switch (co::classify(f).kind) {
      case co::MessageKind::kSync: ++sync; break;
      case co::MessageKind::kRpdo1: ++rpdo; break;
      case co::MessageKind::kTpdo1: {
        ++tpdo;
        std::uint8_t node = 0;
        co::Tpdo1 t{};
        EXPECT_EQ(co::decodeTpdo1(f, node, t), co::CodecStatus::kOk) << line;
        break;
      }
      case co::MessageKind::kHeartbeat: ++hb; break;
      case co::MessageKind::kNmt: ++nmt; break;
      case co::MessageKind::kEmcy: ++emcy; break;
      default: ++other;
    }
  }
  // SYNC opening tick 0, then one closing each tick 0..last; RPDO1s with each
  // closing SYNC; TPDO1s answer every SYNC but the one closing the last tick.
  EXPECT_EQ(sync, last + 2);
  EXPECT_EQ(rpdo, (last + 1) * co::kNodes);
  EXPECT_EQ(tpdo, (last + 1) * co::kNodes);
  EXPECT_EQ(nmt, 1u);  // one episode: one NMT start
  EXPECT_GE(hb, co::kNodes * (1 + (last + 1) / co::kHeartbeatPeriodTicks));
  EXPECT_EQ(emcy, 0u);
  EXPECT_EQ(other, 0u);
  std::printf("vcan-sil candump: %llu frames over %llu ticks (%.2f per tick)\n",
              static_cast<unsigned long long>(sync + rpdo + tpdo + hb + nmt),
              static_cast<unsigned long long>(last + 1),
              static_cast<double>(sync + rpdo + tpdo + hb + nmt) / static_cast<double>(last + 1));
}

}  // namespace
}  // namespace syncarm::test
