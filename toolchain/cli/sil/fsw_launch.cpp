#include "toolchain/cli/sil/fsw_launch.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace syncarm::tools {
namespace {

namespace fs = std::filesystem;

/// ELF e_machine of each architecture we build for (elf.h: EM_X86_64, EM_AARCH64).
int elfMachine(const std::string& arch) {
  return arch == "aarch64" ? 183 : 62;
}

/// The e_machine field of an ELF file, or -1 when it is not one.
int readElfMachine(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[20] = {};
  if (!in.read(reinterpret_cast<char*>(h), sizeof(h))) return -1;
  if (h[0] != 0x7f || h[1] != 'E' || h[2] != 'L' || h[3] != 'F') return -1;
  return h[18] | (h[19] << 8);  // little-endian on both targets (EI_DATA = 1)
}

/// `name` found on PATH as an executable file, or "".
std::string onPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::string d;
  while (std::getline(dirs, d, ':')) {
    const std::string p = (d.empty() ? "." : d) + "/" + name;
    if (access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p)) return p;
  }
  return "";
}

/// What provides the build of `arch` (the message of a missing binary).
std::string howToBuild(const std::string& arch, const std::string& host) {
  if (arch == host) return "toolchain/syncarm build";
  return "toolchain/bootstrap --cross, then toolchain/syncarm build --preset " + arch +
         " (or cmake --build --preset " + arch + " --target syncarm-fsw)";
}

}  // namespace

std::string hostArch() {
#if defined(__aarch64__)
  return "aarch64";
#elif defined(__x86_64__)
  return "x86_64";
#else
#error "syncarm sil: unknown host architecture"
#endif
}

std::string FswLaunch::commandLine() const {
  std::string s = exe;
  for (const std::string& a : prefix) s += " " + a;
  return s;
}

FswLaunch resolveFsw(const std::string& arch, const std::string& fswBin,
                     const std::string& nativeBinDir, const std::string& sourceDir) {
  if (arch != "x86_64" && arch != "aarch64")
    throw std::runtime_error("--fsw-arch must be x86_64 or aarch64, not " + arch);
  const std::string host = hostArch();
  FswLaunch l;
  l.arch = arch;
  l.emulated = arch != host;
  l.binary = !fswBin.empty() ? fswBin
             : l.emulated    ? sourceDir + "/build/" + arch + "/bin/syncarm-fsw"
                             : nativeBinDir + "/syncarm-fsw";
  if (!fs::is_regular_file(l.binary))
    throw MissingTool("no " + arch + " flight binary " + l.binary + ": run " +
                      howToBuild(arch, host));
  l.binary = fs::absolute(l.binary).string();
  if (const int m = readElfMachine(l.binary); m != elfMachine(arch))
    throw std::runtime_error(l.binary + " is not an " + arch + " ELF executable (e_machine " +
                             std::to_string(m) + ")");
  if (!l.emulated) {
    l.exe = l.binary;
    return l;
  }
  l.exe = onPath("qemu-" + arch);
  if (l.exe.empty())
    throw MissingTool("no qemu-" + arch + " on PATH (qemu-user) to run the " + arch +
                      " flight binary: run toolchain/bootstrap --cross");
  const std::string loader = "/lib/ld-linux-" + arch + ".so.1";
  if (!fs::exists(loader))
    throw MissingTool("no " + loader + " (libc6:arm64, the loader and libc qemu-user runs): " +
                      "run toolchain/bootstrap --cross");
  // -L /: the multiarch loader and libc the binary was linked against, as
  // the toolchain file's emulator (toolchain/cmake/aarch64-linux-gnu.cmake:
  // the cross package's loader with the multiarch libc hangs at the first
  // pthread_create).
  l.prefix = {"-L", "/", l.binary};
  return l;
}

}  // namespace syncarm::tools
