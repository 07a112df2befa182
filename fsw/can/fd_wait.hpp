#pragma once
// The bounded wait of the socket ports' receive (socketcan_port, udp_port): a
// non-blocking read that, when nothing is queued, waits once for the socket
// to become readable (ppoll) and reads again. No heap, no exceptions, no loop.

#include <sys/types.h>

#include <cerrno>
#include <cstdint>

#include "fsw/can/can_status.hpp"

namespace syncarm::can {

/// Waits up to `timeoutUs` (µs, > 0) for `fd` to become readable: one ppoll
/// for POLLIN. Returns kOk (readable, or an error the next read reports),
/// kTimeout (the time passed, or a signal interrupted the wait: reported as a
/// timeout, the caller's next receive waits again), kOsError (ppoll failed;
/// errno says why). Any thread.
Status waitReadable(int fd, std::int64_t timeoutUs) noexcept;

/// Monotonic clock, µs (the spin's budget).
std::int64_t monotonicUs() noexcept;

/// `n = read()` on the non-blocking `fd`; when that would block
/// (EAGAIN/EWOULDBLOCK) and `timeoutUs` > 0: read again for up to `spinUs`
/// (0: not at all; the budget ends the bounded loop), then
/// waitReadable(fd, the rest of timeoutUs) and, once readable, `n = read()`
/// again. `read` is a callable wrapping one system call (read, recv:
/// ssize_t, -1 with errno set). Returns kOk with `n` the last call's result
/// (the caller classifies n < 0 by errno), or waitReadable's kTimeout /
/// kOsError (errno from ppoll kept for the caller).
template <class Read>
Status readWithin(int fd, std::int64_t timeoutUs, Read read, ssize_t& n,
                  std::int64_t spinUs = 0) noexcept {
  n = read();
  const auto wouldBlock = [&] { return n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK); };
  if (wouldBlock() && timeoutUs > 0 && spinUs > 0) {
    const std::int64_t start = monotonicUs();
    const std::int64_t budget = spinUs < timeoutUs ? spinUs : timeoutUs;
    std::int64_t spent = 0;
    for (std::int64_t i = 0; i < budget * 100 && spent < budget && wouldBlock(); ++i) {
      n = read();
      spent = monotonicUs() - start;
    }
    if (!wouldBlock()) return Status::kOk;
    timeoutUs = spent < timeoutUs ? timeoutUs - spent : 0;
    if (timeoutUs == 0) return Status::kTimeout;
  }
  if (wouldBlock() && timeoutUs > 0) {
    const Status s = waitReadable(fd, timeoutUs);
    if (s != Status::kOk) {
      return s;
    }
    n = read();
  }
  return Status::kOk;
}

}  // namespace syncarm::can
