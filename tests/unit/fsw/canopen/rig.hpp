#pragma once
// Test rig: the FSW's master and the 7 virtual drives (RigidJoints behind
// them) on one bus, cycled in lockstep the way fsw/io drives it (ICD §Timing).

#include <array>
#include <cmath>

#include "fsw/canopen/master.hpp"
#include "hil/bridge/drive_set.hpp"

namespace syncarm::canopen::test {

namespace co = syncarm::canopen;
namespace br = syncarm::hil::bridge;

inline constexpr double kInertia = 2.0;  // kg m^2 per joint
inline constexpr double kDt = 0.01;      // s, one tick
inline constexpr double kLimit = 100.0;  // N m, drive torque limit

/// Position of a joint from rest under torque tau latched at SYNC 1 (sent in
/// tick 0) and held: the sample at SYNC k (k >= 1) is the state at t_k, after
/// k-1 ticks of torque: q = tau/(2J) ((k-1) dt)^2, qd = tau/J (k-1) dt.
inline double analyticQ(double tau, std::uint64_t k) {
  const double t = k >= 1 ? static_cast<double>(k - 1) * kDt : 0.0;
  return tau / (2.0 * kInertia) * t * t;
}
inline double analyticQd(double tau, std::uint64_t k) {
  const double t = k >= 1 ? static_cast<double>(k - 1) * kDt : 0.0;
  return tau / kInertia * t;
}

/// Master on `masterPort`, drives on `drivePort` (shared), serviced in the
/// same thread after every master send (a bus with no latency).
struct LockstepRig {
  br::RigidJoints joints{kInertia, kDt};
  br::DriveSet drives{joints, kLimit};
  co::Master master;
  std::uint64_t k = 0;

  LockstepRig(can::CanPort& masterPort, can::CanPort& drivePort) : master(masterPort) {
    drives.attachShared(drivePort);
  }
  /// configure, boot, NMT start, SYNC(0). Returns false on any failure.
  bool start() {
    if (drives.configure() != can::Status::kOk || master.configure() != co::MasterStatus::kOk)
      return false;
    if (drives.boot() != can::Status::kOk) return false;
    if (master.sendNmt(co::NmtCommand::kStart, 0) != co::MasterStatus::kOk) return false;
    if (drives.service(0) != can::Status::kOk) return false;
    if (master.sendSync(0) != co::MasterStatus::kOk) return false;
    return drives.service(0) == can::Status::kOk;
  }
  /// One tick k: collect, torques, SYNC(k+1); drives answer. Returns collect's status.
  co::MasterStatus tick(const std::array<double, co::kNodes>& tau,
                        std::uint16_t cw = co::kCwEnable) {
    const co::MasterStatus s = master.collect(0);
    (void)master.sendTorques(tau, cw);  // status checked by the tests that care
    (void)master.sendSync(k + 1);
    (void)drives.service(0);
    ++k;
    return s;
  }
};

}  // namespace syncarm::canopen::test
