#pragma once
// The SIL's child processes (ground side: may allocate and throw): one
// process per Child, started with fork + execv, its output in a log file,
// killed and reaped on destruction.
#include <string>
#include <vector>

namespace syncarm::ground {

class Child;
/// Waits until the log at `path` contains `text` (`child`'s "up" line).
/// Throws with the log's text when the child exits first or on timeout.
void waitForLine(const std::string& path, const std::string& text, Child& child,
                 double timeoutS = 20.0);

/// One child process (fork + execv), killed and reaped on destruction.
class Child {
 public:
  Child(const std::string& exe, const std::vector<std::string>& args, const std::string& logPath);
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  int pid() const { return m_pid; }
  /// Sends SIGKILL now.
  void kill();
  /// Waits up to timeoutS for exit (0: just looks); returns the exit status or -1.
  int wait(double timeoutS);

 private:
  int m_pid = -1;
  bool m_reaped = false;
};

}  // namespace syncarm::ground
