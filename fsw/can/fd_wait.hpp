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

/// `n = read()` on the non-blocking `fd`; when that would block
/// (EAGAIN/EWOULDBLOCK) and `timeoutUs` > 0, waitReadable(fd, timeoutUs) and,
/// once readable, `n = read()` again. `read` is a callable wrapping one system
/// call (read, recv: ssize_t, -1 with errno set). Returns kOk with `n` the
/// last call's result (the caller classifies n < 0 by errno), or
/// waitReadable's kTimeout / kOsError (errno from ppoll kept for the caller).
template <class Read>
Status readWithin(int fd, std::int64_t timeoutUs, Read read, ssize_t& n) noexcept {
  n = read();
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK) && timeoutUs > 0) {
    const Status s = waitReadable(fd, timeoutUs);
    if (s != Status::kOk) {
      return s;
    }
    n = read();
  }
  return Status::kOk;
}

}  // namespace syncarm::can
