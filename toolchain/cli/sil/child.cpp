#include "toolchain/cli/sil/child.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>

#include "toolchain/cli/sil/steady_seconds.hpp"

namespace syncarm::ground {

void waitForLine(const std::string& path, const std::string& text, Child& child,
                 double timeoutS) {
  const auto log = [&] {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const double end = nowS() + timeoutS;
  while (nowS() < end) {
    if (log().find(text) != std::string::npos) return;
    if (const int rc = child.wait(0.0); rc >= 0)
      throw std::runtime_error(path + ": exited with status " + std::to_string(rc) + ": " + log());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  throw std::runtime_error("no '" + text + "' in " + path + " within " + std::to_string(timeoutS) +
                           " s; it says: " + log());
}

Child::Child(const std::string& exe, const std::vector<std::string>& args,
             const std::string& logPath) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  m_pid = fork();
  if (m_pid < 0) throw std::runtime_error("fork failed");
  if (m_pid == 0) {
    const int fd = open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
}

void Child::kill() {
  if (m_pid > 0 && !m_reaped) ::kill(m_pid, SIGKILL);
}

int Child::wait(double timeoutS) {
  if (m_pid <= 0 || m_reaped) return -1;
  const double t0 = nowS();
  for (;;) {  // polls at least once: wait(0) tells whether it has exited
    int st = 0;
    if (waitpid(m_pid, &st, WNOHANG) == m_pid) {
      m_reaped = true;
      return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    }
    if (nowS() - t0 >= timeoutS) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

Child::~Child() {
  if (m_pid > 0 && !m_reaped) {
    if (wait(3.0) < 0) {
      kill();
      (void)wait(2.0);
    }
  }
}

}  // namespace syncarm::ground
