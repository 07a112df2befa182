#pragma once
// One long-lived SIL process set for the soak and the zero-heap check:
// syncarm-fsw (or its allocation-counting build), syncarm-sim and, on the CAN
// joint path, syncarm-bridge, from a binary folder given at run time (the
// soak runs copies, so a rebuild of the tree cannot swap a binary under it),
// on a SilSlot of their own, with a ground station. Plus what the soak
// samples of the FSW process: RSS, open fds, threads (/proc/PID).
#include <cstdint>
#include <memory>
#include <string>

#include "tests/support/sil_slot.hpp"
#include "toolchain/cli/sil/child.hpp"
#include "toolchain/cli/sil/ground.hpp"

namespace syncarm::test {

struct RigOptions {
  std::string binDir;               ///< holds syncarm-fsw, syncarm-sim, syncarm-bridge
  std::string fswExe = "syncarm-fsw";
  std::string guidance = "dls";     ///< "dls" or "policy"
  bool canJoints = false;           ///< CAN-over-UDP through syncarm-bridge (false: DDS)
  std::string outDir;               ///< logs, store, Cyclone config (created, emptied)
  int staleTimeoutMs = 5000;        ///< lockstep: far above any stall of a loaded host
};

/// The FSW process as the soak samples it.
struct ProcSample {
  long rssKb = -1;   ///< VmRSS
  long threads = -1; ///< Threads
  long fds = -1;     ///< entries of /proc/PID/fd
};
/// Reads /proc/`pid`; fields stay -1 when the process is gone.
ProcSample sampleProcess(int pid);

class SoakRig {
 public:
  explicit SoakRig(const RigOptions& o);
  ~SoakRig();
  ground::Ground& ground() { return *m_ground; }
  int fswPid() const { return m_fsw->pid(); }
  /// Commands SYNC (throws when refused) and runs one episode to its end.
  syncarm_msg_EpisodeStatus episode(std::uint64_t seed, std::uint8_t campaign,
                                    std::uint32_t steps);
  /// SHUTDOWN; waits for the processes; returns the FSW's exit status (-1: killed).
  int stop();
  std::string fswLogPath() const { return m_o.outDir + "/fsw.log"; }

 private:
  RigOptions m_o;
  std::unique_ptr<SilSlot> m_slot;  ///< held until the processes are gone
  std::unique_ptr<ground::Child> m_fsw, m_sim, m_bridge;
  std::unique_ptr<ground::Ground> m_ground;
  bool m_stopped = false;
  int m_fswStatus = -1;
};

}  // namespace syncarm::test
