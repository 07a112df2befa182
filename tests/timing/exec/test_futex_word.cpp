// FutexWord, the executive's hand-off primitive: a store wakes a waiter and
// hands over what was written before it; a wait returns at once when the
// word already differs; a bounded wait times out on CLOCK_MONOTONIC; signals
// (EINTR) do not end a wait; a compare-exchange changes only the expected
// value. No wall-time goal is asserted: only that a timeout is not early.

#include <gtest/gtest.h>

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <cstdint>

#include "fsw/exec/futex_word.hpp"
#include "fsw/exec/rt_thread.hpp"

namespace syncarm::test {
namespace {

using exec::FutexWord;

TEST(FutexWord, ReturnsAtOnceWhenTheWordDiffers) {
  FutexWord w{3};
  EXPECT_EQ(w.waitWhile(1, FutexWord::kForever), 3u);
  EXPECT_EQ(w.waitWhile(1, 0), 3u);  // a past deadline just looks
}

TEST(FutexWord, BoundedWaitTimesOutNotBeforeItsDeadline) {
  FutexWord w{0};
  const std::int64_t deadline = exec::monotonicNs() + 20'000'000;
  EXPECT_EQ(w.waitWhile(0, deadline), 0u);
  EXPECT_GE(exec::monotonicNs(), deadline);
  EXPECT_EQ(w.waitWhile(0, exec::monotonicNs() - 1), 0u);  // past deadline: no wait
}

TEST(FutexWord, CompareExchangeChangesOnlyTheExpectedValue) {
  FutexWord w{1};
  EXPECT_FALSE(w.compareExchange(2, 5));
  EXPECT_EQ(w.load(), 1u);
  EXPECT_TRUE(w.compareExchange(1, 5));
  EXPECT_EQ(w.load(), 5u);
}

/// A ping-pong: the waiter sees the data written before each store.
struct PingPong {
  FutexWord turn{0};  ///< 0: main writes, 1: the thread reads
  std::uint64_t data = 0;
  std::uint64_t sum = 0;
  static constexpr std::uint64_t kRounds = 20'000;
};

void* pong(void* p) {
  auto& pp = *static_cast<PingPong*>(p);
  for (std::uint64_t i = 0; i < PingPong::kRounds; ++i) {
    (void)pp.turn.waitWhile(0, FutexWord::kForever);  // returns with 1
    pp.sum += pp.data;                                // plain data, ordered by the word
    pp.turn.store(0);
  }
  return nullptr;
}

TEST(FutexWord, StoreWakesTheWaiterAndHandsOverTheData) {
  PingPong pp;
  pthread_t t{};
  exec::ThreadStart info{};
  ASSERT_EQ(exec::createThread(t, &pong, &pp, 0, "pong", info), exec::Status::kOk);
  std::uint64_t expect = 0;
  for (std::uint64_t i = 1; i <= PingPong::kRounds; ++i) {
    pp.data = i;
    expect += i;
    pp.turn.store(1);
    ASSERT_EQ(pp.turn.waitWhile(1, FutexWord::kForever), 0u);
  }
  ASSERT_EQ(pthread_join(t, nullptr), 0);
  EXPECT_EQ(pp.sum, expect);
}

std::atomic<int> g_signals{0};
void onSignal(int) {
  g_signals.fetch_add(1);
}

struct Interrupted {
  FutexWord word{0};
  std::atomic<bool> waiting{false};
  std::atomic<bool> returned{false};
  std::uint32_t got = 0;  ///< read once `returned`
};

void* waitLong(void* p) {
  auto& s = *static_cast<Interrupted*>(p);
  s.waiting.store(true);
  s.got = s.word.waitWhile(0, FutexWord::kForever);
  s.returned.store(true);
  return nullptr;
}

TEST(FutexWord, SignalsDoNotEndAWait) {
  struct sigaction sa {};
  sa.sa_handler = &onSignal;  // no SA_RESTART: the futex wait sees EINTR
  ASSERT_EQ(sigemptyset(&sa.sa_mask), 0);
  struct sigaction old {};
  ASSERT_EQ(sigaction(SIGUSR1, &sa, &old), 0);
  Interrupted s;
  pthread_t t{};
  exec::ThreadStart info{};
  ASSERT_EQ(exec::createThread(t, &waitLong, &s, 0, "eintr", info), exec::Status::kOk);
  while (!s.waiting.load()) exec::sleepForNs(1'000'000);
  for (int i = 0; i < 5; ++i) {
    exec::sleepForNs(5'000'000);  // most likely inside the futex wait by now
    ASSERT_EQ(pthread_kill(t, SIGUSR1), 0);
  }
  while (g_signals.load() < 5) exec::sleepForNs(1'000'000);
  exec::sleepForNs(5'000'000);
  EXPECT_FALSE(s.returned.load());  // still waiting: nothing stored yet
  s.word.store(7);
  ASSERT_EQ(pthread_join(t, nullptr), 0);
  EXPECT_EQ(s.got, 7u);
  ASSERT_EQ(sigaction(SIGUSR1, &old, nullptr), 0);
}

}  // namespace
}  // namespace syncarm::test
