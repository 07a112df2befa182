#pragma once
// How `syncarm sil` starts syncarm-fsw (issue 16): the host's own build, or
// the flight binary of another architecture (aarch64) under qemu-user with
// the multiarch loader and libraries (`qemu-aarch64 -L /
// build/aarch64/bin/syncarm-fsw ...`). Ground side: throws.
#include <stdexcept>
#include <string>
#include <vector>

namespace syncarm::tools {

/// A prerequisite (a binary, qemu-user, the arm64 loader) is missing: `syncarm
/// sil` prints the message, which names the command that provides it, and
/// exits with kMissingToolExit.
struct MissingTool : std::runtime_error {
  using std::runtime_error::runtime_error;
};
inline constexpr int kMissingToolExit = 2;

/// The command that runs the FSW: execv(exe, exe + prefix + the FSW's arguments).
struct FswLaunch {
  std::string arch;                 ///< x86_64 or aarch64
  std::string binary;               ///< the syncarm-fsw executable
  std::string exe;                  ///< what is executed: the binary, or qemu-<arch>
  std::vector<std::string> prefix;  ///< qemu: -L / BINARY
  bool emulated = false;            ///< under qemu-user
  /// "exe prefix..." for logs and the result file.
  std::string commandLine() const;
};

/// The architecture this launcher was built for: "x86_64" or "aarch64".
std::string hostArch();

/// Resolves the FSW for `arch` (x86_64 or aarch64). `fswBin` empty: the
/// host's own `nativeBinDir`/syncarm-fsw, or for another architecture
/// `sourceDir`/build/<arch>/bin/syncarm-fsw (the preset's tree). Checks that
/// the binary exists and is an ELF of that architecture, and, emulated, that
/// qemu-<arch> is on PATH and the loader /lib/ld-linux-<arch>.so.1 exists.
/// Throws MissingTool (what to run to get it) or std::runtime_error.
FswLaunch resolveFsw(const std::string& arch, const std::string& fswBin,
                     const std::string& nativeBinDir, const std::string& sourceDir);

}  // namespace syncarm::tools
