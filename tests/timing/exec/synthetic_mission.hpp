#pragma once
// A synthetic mission for the executive's timing tests: a small discrete
// plant, a PD controller, a slower "guidance" setpoint generator, a health
// monitor and a telemetry accumulator, wired through LET ports onto the
// flight rate-group table. The maths are pure functions (reused verbatim by
// the hand-written LET reference loop in test_let_determinism.cpp); the
// tasks are thin wrappers with optional injected delays. A delay is both
// slept (it really reorders the group threads) and declared to the rig's job
// clock (declared_time.hpp), so the executive measures exactly the injected
// cost whatever else the host was doing.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "fsw/core/fnv1a.hpp"
#include "fsw/exec/event_sink.hpp"
#include "fsw/exec/executive.hpp"
#include "fsw/exec/port.hpp"
#include "fsw/exec/rt_thread.hpp"
#include "fsw/exec/task.hpp"
#include "tests/timing/exec/declared_time.hpp"

namespace syncarm::test {

using exec::Mode;

inline constexpr double kDt = 0.01;  ///< s, one tick
inline constexpr exec::EventId kEvSaturated = exec::event_range::kTest + 1;

struct PlantState {
  double x[2];  ///< position, m
  double v[2];  ///< velocity, m/s
  double time;  ///< s
};
struct Command {
  double u[2];  ///< force, N
};
struct Setpoint {
  double r[2];    ///< position setpoint, m
  double serial;  ///< guidance release index that produced it
  double mode;    ///< mode the guidance job saw
};
struct HealthSummary {
  double energy;     ///< J
  double peakError;  ///< m, max |x0| + |x1| so far
};
struct TelemetryFrame {
  double checksum;
  double frames;
};

/// Plant: two coupled nonlinear masses (semi-implicit Euler, m = 2 kg).
inline PlantState plantStep(const PlantState& s, const Command& c) {
  PlantState n = s;
  for (int i = 0; i < 2; ++i) {
    const double a = (c.u[i] - 0.2 * s.v[i] - 0.5 * std::sin(s.x[i]) + 0.1 * s.x[1 - i]) / 2.0;
    n.v[i] = s.v[i] + a * kDt;
    n.x[i] = s.x[i] + n.v[i] * kDt;
  }
  n.time = s.time + kDt;
  return n;
}

/// Controller: PD on the setpoint in SYNC, on the origin in STANDBY, rate damping in HOLD;
/// saturates at 3 N and says whether it did.
inline Command controlLaw(const PlantState& s, const Setpoint& sp, Mode mode, bool& saturated) {
  Command c{};
  saturated = false;
  for (int i = 0; i < 2; ++i) {
    const double target = mode == Mode::kSync ? sp.r[i] : 0.0;
    double u = mode == Mode::kHold ? -1.5 * s.v[i] : 6.0 * (target - s.x[i]) - 3.0 * s.v[i];
    if (std::fabs(u) > 3.0) {
      u = std::copysign(3.0, u);
      saturated = true;
    }
    c.u[i] = u;
  }
  return c;
}

/// Guidance: a wandering setpoint that also reacts to the plant state.
inline Setpoint guidanceLaw(const PlantState& s, std::uint64_t release, Mode mode) {
  const double phase = 0.07 * static_cast<double>(release);
  return Setpoint{{0.8 * std::sin(phase) + 0.05 * std::tanh(s.x[1]),
                   0.5 * std::cos(0.5 * phase) - 0.05 * std::tanh(s.x[0])},
                  static_cast<double>(release),
                  static_cast<double>(mode)};
}

/// Health: energy and the running peak of the position error.
inline HealthSummary healthLaw(const PlantState& s, const Command& c, double peak) {
  double e = 0.0;
  for (int i = 0; i < 2; ++i)
    e += s.v[i] * s.v[i] + 0.5 * (1.0 - std::cos(s.x[i])) + 1e-3 * c.u[i] * c.u[i];
  const double err = std::fabs(s.x[0]) + std::fabs(s.x[1]);
  return HealthSummary{e, err > peak ? err : peak};
}

/// Telemetry: a leaky checksum of what it sees.
inline TelemetryFrame telemetryLaw(const TelemetryFrame& prev, const PlantState& s,
                                   const HealthSummary& h, const Setpoint& sp) {
  return TelemetryFrame{
      0.999 * prev.checksum + s.x[0] + 2.0 * s.x[1] + 3.0 * h.energy + 4.0 * sp.r[0],
      prev.frames + 1.0};
}

/// Initial plant state (away from the origin so the loop has work to do).
inline constexpr PlantState kInitialState{{0.3, -0.2}, {0.0, 0.05}, 0.0};

/// Sleeps inside a task body: with probability `probability`, for U[0, maxFraction x budget],
/// and declares that time as the task's cost.
class DelayInjector {
 public:
  DelayInjector() = default;
  DelayInjector(std::uint64_t seed, double probability, double maxFraction, std::int64_t budgetNs)
      : m_rng(seed), m_p(probability), m_max(maxFraction * static_cast<double>(budgetNs)) {}
  void maybeDelay() {
    if (m_p <= 0.0) return;
    if (std::uniform_real_distribution<double>(0.0, 1.0)(m_rng) >= m_p) return;
    const auto ns =
        static_cast<std::int64_t>(std::uniform_real_distribution<double>(0.0, m_max)(m_rng));
    exec::sleepForNs(ns);
    DeclaredJobTime::spend(ns);
  }

 private:
  std::mt19937_64 m_rng{1};
  double m_p = 0.0;
  double m_max = 0.0;
};

/// FNV-1a 64 over bytes (fsw/core/fnv1a.hpp).
using core::fnv1a;
using core::kFnvBasis;

/// The mission's ports, inputs and tasks. Allocate before start().
struct SyntheticMission {
  explicit SyntheticMission(exec::EventSink& ev) : events(ev) {}

  exec::EventSink& events;
  exec::Port<PlantState> state{"state", kInitialState};
  exec::Port<Command> command{"command"};
  exec::Port<Setpoint> setpoint{"setpoint"};
  exec::Port<HealthSummary> healthOut{"health"};
  exec::Port<TelemetryFrame> telemetry{"telemetry"};
  DelayInjector delays[4];  ///< per group: control, guidance, health, telemetry

  struct Plant final : exec::Task {
    explicit Plant(SyntheticMission& m) : self(m), cmd(m.command) {}
    const char* name() const noexcept override { return "plant"; }
    void step(exec::TaskContext&) noexcept override {
      self.state.write(plantStep(self.state.out(), cmd.get()));
    }
    SyntheticMission& self;
    exec::Input<Command> cmd;
  } plant{*this};

  struct Controller final : exec::Task {
    explicit Controller(SyntheticMission& m) : self(m), st(m.state), sp(m.setpoint) {}
    const char* name() const noexcept override { return "controller"; }
    void step(exec::TaskContext& ctx) noexcept override {
      self.delays[exec::kControl].maybeDelay();
      bool sat = false;
      self.command.write(controlLaw(st.get(), sp.get(), ctx.mode(), sat));
      if (sat)
        self.events.report(kEvSaturated, exec::Severity::kWarningLo,
                           static_cast<std::int32_t>(ctx.tick()));
    }
    SyntheticMission& self;
    exec::Input<PlantState> st;
    exec::Input<Setpoint> sp;
  } controller{*this};

  struct Guidance final : exec::Task {
    explicit Guidance(SyntheticMission& m) : self(m), st(m.state) {}
    const char* name() const noexcept override { return "guidance"; }
    void step(exec::TaskContext& ctx) noexcept override {
      self.delays[exec::kGuidance].maybeDelay();
      self.setpoint.write(guidanceLaw(st.get(), ctx.releaseIndex(), ctx.mode()));
    }
    SyntheticMission& self;
    exec::Input<PlantState> st;
  } guidance{*this};

  struct Health final : exec::Task {
    explicit Health(SyntheticMission& m) : self(m), st(m.state), cmd(m.command) {}
    const char* name() const noexcept override { return "health"; }
    void step(exec::TaskContext&) noexcept override {
      self.delays[exec::kHealth].maybeDelay();
      self.healthOut.write(healthLaw(st.get(), cmd.get(), self.healthOut.out().peakError));
    }
    SyntheticMission& self;
    exec::Input<PlantState> st;
    exec::Input<Command> cmd;
  } health{*this};

  struct Telemetry final : exec::Task {
    explicit Telemetry(SyntheticMission& m)
        : self(m), st(m.state), hs(m.healthOut), sp(m.setpoint) {}
    const char* name() const noexcept override { return "telemetry"; }
    void step(exec::TaskContext&) noexcept override {
      self.delays[exec::kTelemetry].maybeDelay();
      self.telemetry.write(telemetryLaw(self.telemetry.out(), st.get(), hs.get(), sp.get()));
    }
    SyntheticMission& self;
    exec::Input<PlantState> st;
    exec::Input<HealthSummary> hs;
    exec::Input<Setpoint> sp;
  } telemetryTask{*this};

  /// Puts every task and port on the flight groups. Returns the first non-kOk status.
  exec::Status bind(exec::Executive& ex) {
    using exec::Status;
    const Status all[] = {ex.addTask(exec::kControl, plant),
                          ex.addTask(exec::kControl, controller),
                          ex.addInput(exec::kControl, plant.cmd),
                          ex.addInput(exec::kControl, controller.st),
                          ex.addInput(exec::kControl, controller.sp),
                          ex.addOutput(exec::kControl, state),
                          ex.addOutput(exec::kControl, command),
                          ex.addTask(exec::kGuidance, guidance),
                          ex.addInput(exec::kGuidance, guidance.st),
                          ex.addOutput(exec::kGuidance, setpoint),
                          ex.addTask(exec::kHealth, health),
                          ex.addInput(exec::kHealth, health.st),
                          ex.addInput(exec::kHealth, health.cmd),
                          ex.addOutput(exec::kHealth, healthOut),
                          ex.addTask(exec::kTelemetry, telemetryTask),
                          ex.addInput(exec::kTelemetry, telemetryTask.st),
                          ex.addInput(exec::kTelemetry, telemetryTask.hs),
                          ex.addInput(exec::kTelemetry, telemetryTask.sp),
                          ex.addOutput(exec::kTelemetry, telemetry)};
    for (Status s : all) {
      if (s != Status::kOk) return s;
    }
    return Status::kOk;
  }

  /// Injects delays up to `maxFraction` of each flight budget with probability `p` per release.
  void injectDelays(std::uint64_t seed, double p, double maxFraction) {
    for (std::size_t g = 0; g < 4; ++g) {
      delays[g] =
          DelayInjector(seed + g, p, maxFraction,
                        static_cast<std::int64_t>(exec::kFlightRateGroups[g].budgetUs) * 1000);
    }
  }

  /// Folds every published port value (and the mode) into `h`. Between ticks.
  std::uint64_t hashPublished(std::uint64_t h, Mode mode) const {
    h = fnv1a(h, &state.published(), sizeof(PlantState));
    h = fnv1a(h, &command.published(), sizeof(Command));
    h = fnv1a(h, &setpoint.published(), sizeof(Setpoint));
    h = fnv1a(h, &healthOut.published(), sizeof(HealthSummary));
    h = fnv1a(h, &telemetry.published(), sizeof(TelemetryFrame));
    const auto m = static_cast<std::uint8_t>(mode);
    return fnv1a(h, &m, 1);
  }
};

/// Mode commands of the 420 s test mission: SYNC at 1 s, HOLD at 300 s, SYNC at 330 s.
inline bool missionCommand(std::uint64_t tick, Mode& m) {
  switch (tick) {
    case 100:
      m = Mode::kSync;
      return true;
    case 30'000:
      m = Mode::kHold;
      return true;
    case 33'000:
      m = Mode::kSync;
      return true;
    default:
      return false;
  }
}

}  // namespace syncarm::test
