#pragma once
// The flight process of syncarm-fsw without its DDS edge: the same parts,
// wired as FlightApp::init wires them (fsw/io/flight_app.cpp) — executive on
// a lockstep clock, single thread, the flight table with overruns logged
// only; GncTask on the control group with the nav frame as an external
// input; TelemetryTask on the telemetry group; the table service; the
// telecommand handler reporting to the event log. A test plays the I/O
// thread: tick(&frame) is a fresh (episode, tick) pair, tick(nullptr) a
// tick released on stale data; after each, the control job's egress.
// Large (table service, executive): make_unique it before start().

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "fsw/exec/event_log.hpp"
#include "fsw/exec/executive.hpp"
#include "fsw/exec/lockstep_clock.hpp"
#include "fsw/io/dls_or_policy.hpp"
#include "fsw/io/gnc_task.hpp"
#include "fsw/io/telecommand.hpp"
#include "fsw/io/telemetry_task.hpp"
#include "tests/unit/fsw/gnc/gnc_fixtures.hpp"
#include "tests/unit/fsw/io/counting_guidance.hpp"
#include "tests/unit/fsw/io/io_test_support.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace syncarm::io::test {

/// Which guidance law the GNC task runs.
enum class Law { kStub, kDls, kPolicy };

struct FlightRigConfig {
  Law law = Law::kStub;
  std::uint32_t ticksPerStep = 30;
  std::uint32_t staleLimit = 3;
};

class FlightRig {
 public:
  /// Configures every part as FlightApp::init does and starts the executive.
  /// False (with a gtest failure) on any refusal.
  [[nodiscard]] bool start(const FlightRigConfig& c) {
    model = gnc::test::loadServicer();
    tables::TableService::Config tc{syncarm::test::trustedKeys(), dir.imagePath(), &tableEvents};
    if (tables.configure(tc) != tables::TableStatus::kOk) return fail("table service");
    (void)tables.boot();  // kNoImage unless a test persisted one: policy guidance then holds
    if (laws.dls.configure(model, gnc::DlsParams{}) != gnc::Status::kOk) return fail("DLS");
    GncTaskConfig g;
    g.model = &model;
    g.ticksPerStep = c.ticksPerStep;
    g.staleLimit = c.staleLimit;
    g.policy = c.law == Law::kPolicy;
    g.guidance = c.law == Law::kStub  ? static_cast<gnc::GuidanceLaw*>(&stub)
                 : c.law == Law::kDls ? static_cast<gnc::GuidanceLaw*>(&laws.dls)
                                      : static_cast<gnc::GuidanceLaw*>(&laws.policy);
    g.tables = &tables;
    g.events = &log;
    if (gnc.configure(g) != gnc::Status::kOk) return fail("GNC task");
    exec::ExecConfig ec{kLoggedFlightTable, exec::Threading::kSingle, false};
    bool ok = ex.configure(ec, clock) == exec::Status::kOk;
    ok = ok && ex.addExternalInput(navPort) == exec::Status::kOk;
    ok = ok && ex.addTask(exec::kControl, gnc) == exec::Status::kOk;
    ok = ok && ex.addInput(exec::kControl, gnc.navIn) == exec::Status::kOk;
    ok = ok && ex.addOutput(exec::kControl, actPort) == exec::Status::kOk;
    ok = ok && ex.addOutput(exec::kControl, statusPort) == exec::Status::kOk;
    ok = ok && ex.addTask(exec::kTelemetry, tm) == exec::Status::kOk;
    ok = ok && ex.addInput(exec::kTelemetry, tm.gncIn) == exec::Status::kOk;
    ok = ok && ex.addInput(exec::kTelemetry, tm.healthIn) == exec::Status::kOk;
    ok = ok && ex.addOutput(exec::kTelemetry, tmPort) == exec::Status::kOk;
    ok = ok && ex.start() == exec::Status::kOk;
    return ok || fail("executive");
  }
  ~FlightRig() { (void)ex.stop(); }  // kWrongState when never started: nothing to stop

  /// One executive tick: `fresh` is the new sensor frame (its seq is set
  /// here), nullptr a tick on stale data. Waits for the control job (egress).
  [[nodiscard]] exec::Status tick(const NavFrame* fresh) {
    if (fresh != nullptr) {
      navPort.out() = *fresh;
      navPort.out().seq = ++m_navSeq;
    }
    stub.execTick = m_execTick;
    const exec::Status s = clock.release(m_execTick++);
    return s != exec::Status::kOk ? s : ex.waitForJob(exec::kControl, 1'000'000'000);
  }
  /// The frame for (episode, tick) of state `x`, then the tick.
  [[nodiscard]] exec::Status tick(const gnc::RobotState& x, std::uint32_t episode,
                                  std::uint32_t episodeTick) {
    const NavFrame f = navFrame(x, episode, episodeTick);
    return tick(&f);
  }
  /// The control job's output of the last tick and its GNC status.
  const ActuatorFrame& actuators() const { return actPort.pending(); }
  const GncStatus& status() const { return statusPort.pending(); }
  /// The next executive tick to be released.
  std::uint64_t execTick() const { return m_execTick; }

  /// Hands a telecommand to the handler (as the I/O thread does between ticks).
  TcResult send(const syncarm_msg_Telecommand& c) { return handler.handle(c, ack); }

  /// Every stored event with id `id`, oldest first (allocates: not under a scope).
  std::vector<exec::Event> eventsWithId(exec::EventId id) const {
    std::vector<exec::Event> all(exec::kEventLogCapacity), out;
    all.resize(log.peek(all));
    for (const exec::Event& e : all) {
      if (e.id == id) out.push_back(e);
    }
    return out;
  }

  ScratchDir dir;
  model::RobotModel model;
  exec::EventLog log;
  exec::LockstepClock clock{log};
  exec::Executive ex{log};
  TableEventBridge tableEvents{log};
  tables::TableService tables;
  DlsOrPolicy laws{tables};
  CountingGuidance stub;
  exec::Port<NavFrame> navPort{"nav"};
  exec::Port<ActuatorFrame> actPort{"actuators"};
  exec::Port<GncStatus> statusPort{"gnc.status"};
  exec::Port<syncarm_msg_Telemetry> tmPort{"telemetry"};
  GncTask gnc{navPort, actPort, statusPort};
  TelemetryTask tm{statusPort, ex.telemetryPort(), tmPort};
  TelecommandHandler handler{kRunId, ex, tables, log};
  syncarm_msg_TelecommandAck ack{};

 private:
  static bool fail(const char* what) {
    ADD_FAILURE() << "flight rig: " << what << " refused its configuration";
    return false;
  }
  std::uint64_t m_navSeq = 0;
  std::uint64_t m_execTick = 0;
};

/// Uploads and commits `image` straight through the table service (not a
/// test of the telecommands); the swap then waits for a guidance boundary.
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

}  // namespace syncarm::io::test
