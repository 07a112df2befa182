// The socket ports' wait for readability (fd_wait.hpp).
#include "fsw/can/fd_wait.hpp"

#include <poll.h>

#include <ctime>

namespace syncarm::can {

std::int64_t monotonicUs() noexcept {
  timespec t{};
  (void)::clock_gettime(CLOCK_MONOTONIC, &t);  // cannot fail for CLOCK_MONOTONIC
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000 + t.tv_nsec / 1000;
}

Status waitReadable(int fd, std::int64_t timeoutUs) noexcept {
  pollfd pfd{fd, POLLIN, 0};
  timespec ts{static_cast<time_t>(timeoutUs / 1000000),
              static_cast<long>(timeoutUs % 1000000) * 1000};
  const int r = ::ppoll(&pfd, 1, &ts, nullptr);
  if (r < 0) {
    return errno == EINTR ? Status::kTimeout : Status::kOsError;
  }
  return r == 0 ? Status::kTimeout : Status::kOk;
}

}  // namespace syncarm::can
