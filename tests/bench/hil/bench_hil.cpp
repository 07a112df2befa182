// Joint-bus benchmarks (figures only; no test asserts on them).
//  BM_Tick/<transport>: one lockstep tick, master side: collect the 7 TPDO1s
//    answering SYNC(k), send 7 RPDO1s, send SYNC(k+1); the drives answer from
//    their own thread (in-memory bus: same thread). Counter frames_per_tick =
//    frames the master sent and received per tick.
//    BM_Tick_Udp/1 batches each side's frames of a tick into one datagram.
//  BM_FrameRoundTrip/<transport>: one frame out, echoed back by a thread.
// SocketCAN variants need vcan0 and are skipped without it (run them in the
// guest: tests/sil/vcan/run_vcan.sh -- tests/bench/hil/guest_bench.sh <bench_hil>).
#include <benchmark/benchmark.h>

#include <array>
#include <atomic>
#include <memory>
#include <thread>

#include "fsw/can/loop_bus.hpp"
#include "fsw/can/socketcan_port.hpp"
#include "fsw/can/udp_port.hpp"
#include "fsw/canopen/master.hpp"
#include "hil/bridge/drive_set.hpp"

namespace can = syncarm::can;
namespace co = syncarm::canopen;
namespace br = syncarm::hil::bridge;

namespace {

constexpr std::array<double, co::kNodes> kTau = {1, -1, 1, -1, 1, -1, 1};

struct Drives {
  br::RigidJoints joints{2.0, 0.01};
  br::DriveSet set{joints, 100.0};
  std::atomic<bool> stop{false};
  std::thread thread;
  void run() {
    thread = std::thread([this] {
      while (!stop.load(std::memory_order_relaxed)) (void)set.service(20000);
    });
  }
  ~Drives() {
    stop.store(true);
    if (thread.joinable()) thread.join();
  }
};

void tickLoop(benchmark::State& state, co::Master& master, Drives* threaded, Drives* inline_) {
  std::uint64_t k = 0;
  const auto frames = [&] { return master.counters().txFrames + master.counters().rxFrames; };
  if (master.configure() != co::MasterStatus::kOk) {
    state.SkipWithError("configure");
    return;
  }
  (void)(threaded ? threaded : inline_)->set.configure();
  (void)(threaded ? threaded : inline_)->set.boot();
  if (threaded) threaded->run();
  (void)master.sendNmt(co::NmtCommand::kStart, 0);
  if (inline_) (void)inline_->set.service(0);
  (void)master.sendSync(0);
  if (inline_) (void)inline_->set.service(0);
  const std::uint64_t f0 = frames();
  std::uint64_t faults = 0;
  for (auto _ : state) {
    if (master.collect(1000000) != co::MasterStatus::kOk) ++faults;
    (void)master.sendTorques(kTau, co::kCwEnable);
    (void)master.sendSync(++k);
    if (inline_) (void)inline_->set.service(0);
  }
  state.counters["frames_per_tick"] =
      benchmark::Counter(static_cast<double>(frames() - f0) / static_cast<double>(k));
  state.counters["faulted_ticks"] = benchmark::Counter(static_cast<double>(faults));
}

void BM_Tick_LoopBus(benchmark::State& state) {
  can::LoopBus bus;
  co::Master master(bus.port(0));
  Drives d;
  d.set.attachShared(bus.port(1));
  tickLoop(state, master, nullptr, &d);
}
BENCHMARK(BM_Tick_LoopBus);

void BM_Tick_Udp(benchmark::State& state) {
  can::UdpCanPort a, b;
  if (a.open("127.0.0.1", 0, 0) != can::Status::kOk ||
      b.open("127.0.0.1", 0, a.localPort()) != can::Status::kOk ||
      a.setRemotePort(b.localPort()) != can::Status::kOk ||
      a.setTxBatching(state.range(0) != 0) != can::Status::kOk ||
      b.setTxBatching(state.range(0) != 0) != can::Status::kOk) {
    state.SkipWithError("udp open");
    return;
  }
  co::Master master(a);
  Drives d;
  d.set.attachShared(b);
  tickLoop(state, master, &d, nullptr);
}
// Arg: 0 one frame per datagram, 1 batched (a tick's frames per side in one datagram).
BENCHMARK(BM_Tick_Udp)->Arg(0)->Arg(1)->UseRealTime();

void BM_Tick_SocketCan(benchmark::State& state) {
  can::SocketCanPort m;
  std::array<can::SocketCanPort, co::kNodes> p;
  std::array<can::CanPort*, co::kNodes> ptr{};
  if (m.open("vcan0") != can::Status::kOk) {
    state.SkipWithError("no vcan0");
    return;
  }
  for (std::size_t i = 0; i < co::kNodes; ++i) {
    if (p[i].open("vcan0") != can::Status::kOk) {
      state.SkipWithError("vcan0 open");
      return;
    }
    ptr[i] = &p[i];
  }
  co::Master master(m);
  Drives d;
  d.set.attachPerNode(ptr);
  tickLoop(state, master, &d, nullptr);
}
BENCHMARK(BM_Tick_SocketCan)->UseRealTime();

void roundTrip(benchmark::State& state, can::CanPort& a, can::CanPort& b) {
  std::atomic<bool> stop{false};
  std::thread echo([&] {
    can::CanFrame f{};
    while (!stop.load(std::memory_order_relaxed)) {
      if (b.receive(f, 20000) == can::Status::kOk) (void)b.send(f);
    }
  });
  can::CanFrame f{};
  f.id = 0x181;
  f.dlc = 8;
  std::uint64_t lost = 0;
  for (auto _ : state) {
    (void)a.send(f);
    can::CanFrame r{};
    if (a.receive(r, 1000000) != can::Status::kOk) ++lost;
  }
  stop.store(true);
  echo.join();
  state.counters["lost"] = benchmark::Counter(static_cast<double>(lost));
}

void BM_FrameRoundTrip_Udp(benchmark::State& state) {
  can::UdpCanPort a, b;
  if (a.open("127.0.0.1", 0, 0) != can::Status::kOk ||
      b.open("127.0.0.1", 0, a.localPort()) != can::Status::kOk ||
      a.setRemotePort(b.localPort()) != can::Status::kOk) {
    state.SkipWithError("udp open");
    return;
  }
  roundTrip(state, a, b);
}
BENCHMARK(BM_FrameRoundTrip_Udp)->UseRealTime();

void BM_FrameRoundTrip_SocketCan(benchmark::State& state) {
  can::SocketCanPort a, b;
  if (a.open("vcan0") != can::Status::kOk || b.open("vcan0") != can::Status::kOk) {
    state.SkipWithError("no vcan0");
    return;
  }
  roundTrip(state, a, b);
}
BENCHMARK(BM_FrameRoundTrip_SocketCan)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
