#pragma once
// The fsw/app tests' rig: a FlightCore (fsw/app/flight_topology.hpp: executive
// on the lockstep clock, GNC components, table service, telemetry task)
// configured as syncarm-fsw configures it, with the SPEC §3 servicer as the
// controller's model, the trusted test key, a scratch store, the guidance
// deadline D under test and, for the stub law, FlightOptions::lawOverride
// (with rta: in the network's place inside the run-time assurance guard).
// A test plays the I/O thread (CoreLink): tick(&frame) writes a fresh nav
// frame (new seq), tick(nullptr) releases a tick on stale data, idle() an
// idle frame (kNavIdle); each then waits for the control job (egress).
// Large (FlightCore): make_unique it before any allocation scope.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "fsw/app/flight_topology.hpp"
#include "fsw/nn/crc32c.hpp"
#include "tests/support/scratch_dir.hpp"
#include "tests/unit/fsw/app/counting_guidance.hpp"
#include "tests/unit/fsw/gnc/gnc_fixtures.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace syncarm::app::test {

using exec::Mode;

/// Which guidance law the core runs.
enum class Law { kStub, kDls, kPolicy };

struct RigConfig {
  Law law = Law::kStub;
  std::uint32_t deadline = 1;  ///< guidance LET deadline D, ticks
  std::uint32_t staleLimit = 3;
  /// The flight table's rta_enabled. With Law::kStub the stub is then the
  /// network (guidance policy) inside the guard, DLS its recovery.
  bool rta = false;
};

/// The nav frame of (episode, tick) for the measured state `x`, written
/// field by field (not with app::writeState, which is under test); the
/// desired EE state is the identity pose at the origin. seq is the rig's.
inline NavFrame navFrame(const gnc::RobotState& x, std::uint32_t episode, std::uint32_t tick) {
  NavFrame f;
  f.episode = episode;
  f.tick = tick;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    f.r0[i] = x.q.r0(e);
    f.w0[i] = x.u(e);
    f.r0dot[i] = x.u(3 + e);
  }
  f.q0 = {x.q.q0.w(), x.q.q0.x(), x.q.q0.y(), x.q.q0.z()};
  for (std::size_t i = 0; i < 7; ++i) {
    f.qm[i] = x.q.qm(static_cast<Eigen::Index>(i));
    f.qmdot[i] = x.u(6 + static_cast<Eigen::Index>(i));
  }
  return f;
}

/// Sets the desired EE state of `f` (R row-major, p, w, v; SI, in I).
inline void setDesired(NavFrame& f, const gnc::EeState& d) {
  for (std::size_t r = 0; r < 3; ++r) {
    const auto i = static_cast<Eigen::Index>(r);
    for (std::size_t c = 0; c < 3; ++c) f.eeR[3 * r + c] = d.R(i, static_cast<Eigen::Index>(c));
    f.eeP[r] = d.p(i);
    f.eeW[r] = d.w(i);
    f.eeV[r] = d.v(i);
  }
}

class CoreRig {
 public:
  /// Configures the core and starts its executive. False (with a gtest
  /// failure) on any refusal.
  [[nodiscard]] bool start(const RigConfig& c) {
    model = gnc::test::loadServicer();
    FlightOptions o;
    o.policy = c.law == Law::kPolicy || (c.law == Law::kStub && c.rta);
    o.table.rta.enabled = c.rta;
    o.model = &model;
    o.table.navStaleLimitTicks = c.staleLimit;
    o.table.guidanceDeadlineTicks = c.deadline;
    o.keys = syncarm::test::trustedKeys();
    o.storePath = dir.imagePath();
    o.lawOverride = c.law == Law::kStub ? &stub : nullptr;
    if (core.configure(o) != 0) return fail("FlightCore::configure");
    return core.executive.start() == exec::Status::kOk || fail("Executive::start");
  }
  ~CoreRig() { (void)core.executive.stop(); }  // kWrongState when never started: nothing to stop

  /// One executive tick: `fresh` is the new frame (its seq is set here),
  /// nullptr a tick on stale data. Waits for the control job (egress).
  [[nodiscard]] exec::Status tick(const NavFrame* fresh) {
    if (fresh != nullptr) {
      core.nav.out() = *fresh;
      core.nav.out().seq = ++m_navSeq;
    }
    stub.execTick = m_execTick;
    const exec::Status s = core.lockstepClock.release(m_execTick++);
    return s != exec::Status::kOk ? s : core.executive.waitForJob(exec::kControl, 1'000'000'000);
  }
  /// The frame of (episode, tick) at state `x` with `flags`, then the tick.
  [[nodiscard]] exec::Status tick(const gnc::RobotState& x, std::uint32_t episode,
                                  std::uint32_t episodeTick, std::uint32_t flags = 0) {
    NavFrame f = navFrame(x, episode, episodeTick);
    f.flags = flags;
    return tick(&f);
  }
  /// An idle tick (no episode runs), as CoreLink releases them.
  [[nodiscard]] exec::Status idle() {
    NavFrame f = core.nav.out();
    f.flags = kNavIdle;
    return tick(&f);
  }

  /// The control job's output and status of the last tick (egress).
  const ActuatorFrame& actuators() const { return core.actuators.pending(); }
  const ControlStatus& control() const { return core.controlStatus.pending(); }
  /// The guidance job's status of its last release (done: one thread).
  const GuidanceStatus& guidance() const { return core.guidanceStatus.pending(); }
  /// The next executive tick to be released.
  std::uint64_t execTick() const { return m_execTick; }
  Mode mode() const { return core.executive.mode(); }
  /// Asks for mode `m`; in force from the next tick. Always kOk.
  void command(Mode m) { (void)core.executive.commandMode(m); }

  /// Every stored event with id `id`, oldest first (allocates: not under a scope).
  std::vector<exec::Event> eventsWithId(exec::EventId id) const {
    std::vector<exec::Event> all(exec::kEventLogCapacity), out;
    all.resize(core.eventLog.peek(all));
    for (const exec::Event& e : all) {
      if (e.id == id) out.push_back(e);
    }
    return out;
  }

  syncarm::test::ScratchDir dir;
  model::RobotModel model;  ///< outlives the core (declared before it)
  CountingGuidance stub;
  FlightCore core;

 private:
  static bool fail(const char* what) {
    ADD_FAILURE() << "core rig: " << what << " refused";
    return false;
  }
  std::uint64_t m_navSeq = 0;
  std::uint64_t m_execTick = 0;
};

/// Uploads and commits `image` straight through the table service (the
/// telecommands are tests/unit/fsw/io's); the swap waits for a guidance release.
inline void commitImage(tables::TableService& t, const std::vector<std::uint8_t>& image) {
  ASSERT_EQ(t.beginUpload(static_cast<std::uint32_t>(image.size())), tables::TableStatus::kOk);
  for (std::size_t at = 0; at < image.size(); at += 4096) {
    const std::size_t n = std::min<std::size_t>(4096, image.size() - at);
    ASSERT_EQ(t.writeChunk(static_cast<std::uint32_t>(at), image.data() + at,
                           static_cast<std::uint32_t>(n), nn::crc32c(image.data() + at, n)),
              tables::TableStatus::kOk);
  }
  ASSERT_EQ(t.commit(), tables::TableStatus::kOk);
}

}  // namespace syncarm::app::test
