#pragma once
// The I/O thread's port into the flight core: the few things FlightLoop
// (flight_loop.hpp) may ask of the executive side, and nothing else. What a
// stale tick carries, how a hold is explained and what a telemetry frame
// holds are the core side's business (CoreLink, core_link.hpp); the loop
// only decides when a tick is due and moves samples and frames at the edge.
// Every operation: the I/O thread, between ticks, after the topology's init.
#include <cstdint>

#include "fsw/app/gnc_ports.hpp"
#include "fsw/exec/status.hpp"
#include "syncarm.h"

namespace syncarm::app {

/// What one released tick gave the I/O thread.
struct TickOutcome {
  bool released = false;  ///< false: the executive refused the tick (it stopped): run nothing more
  /// The control job's answer to a fresh tick, valid until the next tick;
  /// nullptr on an idle or stale tick, or when the job was not done in time.
  const ActuatorFrame* commands = nullptr;
  bool lastTick = false;  ///< a fresh tick flagged as its episode's last
};

class CorePort {
 public:
  /// Releases the next executive tick on the nav input's held pair (a new
  /// seq) and waits for its control job.
  virtual TickOutcome releaseFresh() noexcept = 0;
  /// Releases a tick on an idle frame (no episode runs: alignment padding).
  virtual TickOutcome releaseIdle() noexcept = 0;
  /// No fresh nav came for the stale timeout: releases a tick on the last
  /// frame, flagged stale and marked with the joint bus's fault state
  /// (control counts it and holds after its stale limit; guidance skips it).
  virtual TickOutcome reportNavTimeout() noexcept = 0;
  /// The next executive tick is in phase with `episodeTick` in the guidance
  /// period (guidance then runs at episode ticks 30n).
  virtual bool inGuidancePhase(std::uint32_t episodeTick) const noexcept = 0;
  /// A MODE telecommand was accepted (a commanded HOLD names the hold reason).
  virtual void reportModeCommand(exec::Mode mode) noexcept = 0;
  /// The telemetry frame to send for the tick just released, complete but
  /// for run id and seq; nullptr when none is due. Call once after each
  /// released tick. The frame is valid until the next call.
  virtual const syncarm_msg_Telemetry* telemetry() noexcept = 0;
  /// Stops the executive (shutdown).
  virtual void stop() noexcept = 0;

 protected:
  ~CorePort() = default;
};

}  // namespace syncarm::app
