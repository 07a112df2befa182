#pragma once
// The GNC part of a flight composition's rate groups, written once for the
// two compositions that run the GNC tasks: syncarm-fsw's topology
// (flight_topology.cpp) and the ground's lockstep run
// (toolchain/cli/lockstep). Each composition declares the instances; this
// connects them. Init time only.
#include "fsw/app/control_task.hpp"
#include "fsw/app/gnc_ports.hpp"
#include "fsw/app/guidance_task.hpp"
#include "fsw/exec/executive.hpp"

namespace syncarm::app {

/// The ports between the GNC tasks, held by the composition.
struct GncPortRefs {
  exec::Port<NavFrame>& nav;  ///< the external input (written by the I/O side)
  exec::Port<RateCommand>& rates;
  exec::Port<ActuatorFrame>& actuators;
  exec::Port<ControlStatus>& controlStatus;
  exec::Port<GuidanceStatus>& guidanceStatus;
};

/// `nav` as the external input; control and guidance in their groups, each
/// with the inputs its group latches at release and the ports it publishes
/// at its deadline. kOk or the executive's first refusal.
exec::Status connectGncGroups(exec::Executive& ex, ControlTask& control, GuidanceTask& guidance,
                              const GncPortRefs& ports) noexcept;

}  // namespace syncarm::app
