#include "fsw/exec/futex_word.hpp"

#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <ctime>

#include "fsw/core/assert.hpp"

namespace syncarm::exec {

namespace {

std::uint32_t* kernelWord(std::atomic<std::uint32_t>& w) noexcept {
  return reinterpret_cast<std::uint32_t*>(&w);
}

}  // namespace

void FutexWord::wakeWaiters() noexcept {
  if (m_waiters.load(std::memory_order_seq_cst) == 0) return;  // nobody to wake: no syscall
  const long rc =
      syscall(SYS_futex, kernelWord(m_word), FUTEX_WAKE_PRIVATE, INT_MAX, nullptr, nullptr, 0);
  // Fails only for a bad address or operation (EFAULT, EINVAL): a programming error.
  SYNCARM_ASSERT(rc >= 0);
}

void FutexWord::store(std::uint32_t value) noexcept {
  m_word.store(value, std::memory_order_seq_cst);
  wakeWaiters();
}

bool FutexWord::compareExchange(std::uint32_t expected, std::uint32_t desired) noexcept {
  if (!m_word.compare_exchange_strong(expected, desired, std::memory_order_seq_cst)) return false;
  wakeWaiters();
  return true;
}

std::uint32_t FutexWord::waitWhile(std::uint32_t value, std::int64_t deadlineNs) noexcept {
  timespec ts{};
  const timespec* until = nullptr;
  if (deadlineNs != kForever) {
    const std::int64_t d = deadlineNs < 0 ? 0 : deadlineNs;
    ts.tv_sec = static_cast<time_t>(d / 1'000'000'000);
    ts.tv_nsec = static_cast<long>(d % 1'000'000'000);
    until = &ts;
  }
  m_waiters.fetch_add(1, std::memory_order_seq_cst);
  std::uint32_t now = m_word.load(std::memory_order_seq_cst);
  // Bounded by the deadline; with kForever by the other side's store, as the
  // condvar wait it replaced. Each pass rechecks the word, so EINTR, EAGAIN
  // (the word changed before the kernel looked) and spurious wake-ups only
  // loop. FUTEX_WAIT_BITSET takes an absolute CLOCK_MONOTONIC deadline.
  while (now == value) {
    const long rc = syscall(SYS_futex, kernelWord(m_word), FUTEX_WAIT_BITSET_PRIVATE, value, until,
                            nullptr, FUTEX_BITSET_MATCH_ANY);
    if (rc != 0) {
      const int err = errno;
      // Anything else (EFAULT, EINVAL, ENOSYS) is a programming or platform error.
      SYNCARM_ASSERT(err == EINTR || err == EAGAIN || err == ETIMEDOUT);
      if (err == ETIMEDOUT) {
        now = m_word.load(std::memory_order_seq_cst);
        break;
      }
    }
    now = m_word.load(std::memory_order_seq_cst);
  }
  m_waiters.fetch_sub(1, std::memory_order_seq_cst);
  return now;
}

}  // namespace syncarm::exec
