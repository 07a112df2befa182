#pragma once
// FutexWord: a 32-bit state word that threads block on (a private Linux
// futex), the one hand-off primitive of the executive: a rate group's go and
// done (rate_group.cpp) and the lockstep clock's tick state
// (lockstep_clock.cpp). It replaced a PI mutex + condition variable pair
// (issue 30): glibc re-locks the PI mutex after a condvar wait with its
// waiters bit set, so every hand-off paid an extra FUTEX_UNLOCK_PI system
// call; here a hand-off is one atomic store and, only when someone waits,
// one FUTEX_WAKE.
//
// Priority inversion. A PI mutex guards against a low-priority thread holding
// a lock that a high-priority thread needs. Here no lock exists: no thread
// ever holds anything across a wait, or while another thread waits; a waiter
// waits for a *value* (a job done, a tick posted), which priority
// inheritance never sped up either (a condvar wait releases its mutex, so the
// old PI mutex only covered critical sections of a few instructions). Given
// up: nothing a rate group relied on; FUTEX_LOCK_PI is not needed. Kept: the
// waiter with the highest priority is woken first (the kernel's futex queue
// is priority-ordered), and every store/load pair is sequentially consistent,
// so it orders the data handed over like the mutex did.
//
// Memory: a waiter-count word beside the state word lets a store skip the
// system call when nobody waits (Dekker: both sides are seq_cst, so either
// the storer sees the count or the waiter sees the new value).

#include <atomic>
#include <cstdint>
#include <limits>

namespace syncarm::exec {

/// A state word to wait on. Any thread; no allocation, no exception.
class FutexWord {
 public:
  /// Deadline of a wait without timeout.
  static constexpr std::int64_t kForever = std::numeric_limits<std::int64_t>::max();

  /// A word holding `value`.
  explicit constexpr FutexWord(std::uint32_t value = 0) noexcept : m_word(value) {}
  FutexWord(const FutexWord&) = delete;
  FutexWord& operator=(const FutexWord&) = delete;

  /// The word now (seq_cst: acquires what the storer wrote before its store).
  std::uint32_t load() const noexcept { return m_word.load(std::memory_order_seq_cst); }

  /// Stores `value` (seq_cst: releases what this thread wrote before) and
  /// wakes every waiter, if any.
  void store(std::uint32_t value) noexcept;

  /// Replaces `expected` by `desired` if the word holds `expected`, then
  /// wakes every waiter. Returns true if it did, false (word unchanged) if not.
  bool compareExchange(std::uint32_t expected, std::uint32_t desired) noexcept;

  /// Blocks while the word holds `value`, at most until CLOCK_MONOTONIC
  /// reaches `deadlineNs` (absolute; kForever: no bound; a past deadline just
  /// looks). Retries on EINTR, EAGAIN and spurious wake-ups. Returns the
  /// word's value when it returned: equal to `value` only on timeout.
  std::uint32_t waitWhile(std::uint32_t value, std::int64_t deadlineNs) noexcept;

 private:
  void wakeWaiters() noexcept;

  std::atomic<std::uint32_t> m_word;
  std::atomic<std::uint32_t> m_waiters{0};  ///< threads inside waitWhile
  static_assert(std::atomic<std::uint32_t>::is_always_lock_free);
  static_assert(sizeof(std::atomic<std::uint32_t>) == sizeof(std::uint32_t),
                "the kernel reads the word itself");
};

}  // namespace syncarm::exec
