#pragma once
// syncarm sil's options (ground side): what one SIL run is, and the
// options that say which FSW runs and how its processes are placed.
#include <sched.h>  // CPU_SETSIZE

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "toolchain/cli/sil/fsw_launch.hpp"
#include "toolchain/cli/sil/joint_path.hpp"

namespace syncarm::tools {

struct Options {
  std::uint64_t seed = 1;
  std::string campaign = "nominal";
  std::string image;
  std::string guidance;
  std::string out = "out/sil";
  std::uint32_t domain = 0;
  std::uint32_t runId = 1;   ///< the key of every topic (docs/icd/dds.md)
  std::uint32_t source = 0;  ///< telecommand source; 0: ground::defaultSource()
  std::string trust = SYNCARM_SOURCE_DIR "/tests/data/keys/policy_test.pub";
  std::string config = SYNCARM_SOURCE_DIR "/sim/models/scenario.json";
  std::uint32_t steps = 0;
  bool reference = true;
  bool freeRun = false;
  ground::JointPath joints;
  std::string fswArch = hostArch();
  std::string fswBin;         ///< empty: the tree of fswArch (fsw_launch.hpp)
  std::uint32_t staleMs = 0;  ///< FSW --stale-timeout-ms; 0: its own, or kEmulatedStaleMs
  std::uint32_t spinUs = 0;   ///< --spin-us of the FSW (--io-spin-us), the sim and the bridge
  int cpu = -1;  ///< --cpu: the CPU of all three processes (-1: not pinned)
  bool view = false;          ///< --view: serve the live page (toolchain/view/live.py)
  std::uint32_t viewPort = 8766;
};

/// --fsw-arch, --fsw-bin, --stale-timeout-ms: which FSW runs, and how (fsw_launch.hpp).
inline void addFswOptions(CLI::App& app, Options& o) {
  app.add_option("--fsw-arch", o.fswArch,
                 "the FSW's architecture: the host's, or aarch64 (build/aarch64/bin/syncarm-fsw "
                 "under qemu-aarch64 -L /)")
      ->check(CLI::IsMember({"x86_64", "aarch64"}))
      ->capture_default_str();
  app.add_option("--fsw-bin", o.fswBin, "the syncarm-fsw executable (an ELF of --fsw-arch)");
  app.add_option("--stale-timeout-ms", o.staleMs,
                 "the FSW's stale timeout (default: its own 250 ms; 5000 under qemu-user)")
      ->check(CLI::Range(1, 60000));
  app.add_option("--spin-us", o.spinUs,
                 "each DDS wait of the FSW's I/O thread, the sim and the bridge polls this long "
                 "before it blocks (docs/sil.md, Lockstep speed)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app.add_option("--cpu", o.cpu,
                 "pin every thread of the FSW, the sim and the bridge to this CPU (-1: none "
                 "pinned); on a loaded host one CPU for all three is faster and steadier "
                 "(docs/sil.md, Lockstep speed)")
      ->check(CLI::Range(-1, CPU_SETSIZE - 1))
      ->capture_default_str();
}

}  // namespace syncarm::tools
