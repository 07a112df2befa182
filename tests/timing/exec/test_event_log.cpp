// The event log: fixed storage, oldest-first order, per-id throttling with a
// suppression summary when the window closes, wrap-around accounting, and
// consistent counters under concurrent reporters.

#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "fsw/exec/event_log.hpp"
#include "fsw/exec/exec_events.hpp"

namespace syncarm::test {
namespace {

using exec::Event;
using exec::EventLog;
using exec::Severity;

constexpr exec::EventId kA = exec::event_range::kTest + 10;
constexpr exec::EventId kB = exec::event_range::kTest + 11;

TEST(EventLog, ThrottlesPerIdAndSummarizesTheWindow) {
  EventLog log;
  log.setTick(1);
  for (int i = 0; i < 50; ++i) log.report(kA, Severity::kWarningLo, i, 0);
  log.report(kB, Severity::kWarningLo, 7, 8);  // another id is not throttled by kA
  auto c = log.counters();
  EXPECT_EQ(c.reported, 51u);
  EXPECT_EQ(c.suppressed, 50u - exec::kThrottlePerWindow);
  EXPECT_EQ(log.size(), exec::kThrottlePerWindow + 1);
  // The window of kA opened at tick 1; the boundary tick 100 is < 1 + 100, so
  // nothing closes yet; at tick 200 it does and the summary is stored.
  log.setTick(100);
  EXPECT_EQ(log.size(), exec::kThrottlePerWindow + 1);
  log.setTick(200);
  std::array<Event, 16> ev{};
  const std::size_t n = log.drain(ev);
  ASSERT_EQ(n, exec::kThrottlePerWindow + 2);
  for (std::uint32_t i = 0; i < exec::kThrottlePerWindow; ++i) {
    EXPECT_EQ(ev[i].id, kA);
    EXPECT_EQ(ev[i].a0, static_cast<std::int32_t>(i));  // oldest first
    EXPECT_EQ(ev[i].tick, 1u);
  }
  EXPECT_EQ(ev[exec::kThrottlePerWindow].id, kB);
  const Event& summary = ev[exec::kThrottlePerWindow + 1];
  EXPECT_EQ(summary.id, exec::events::kEventsSuppressed);
  EXPECT_EQ(summary.a0, kA);
  EXPECT_EQ(summary.a1, static_cast<std::int32_t>(50 - exec::kThrottlePerWindow));
  EXPECT_EQ(summary.tick, 200u);
  // A new window stores again.
  log.report(kA, Severity::kWarningLo, 99, 0);
  EXPECT_EQ(log.size(), 1u);
}

TEST(EventLog, WrapsAroundKeepingTheNewest) {
  EventLog log;
  const std::size_t extra = 10;
  // Distinct ticks per window so the throttle never drops: one event per id per window.
  std::uint64_t tick = 0;
  for (std::size_t i = 0; i < exec::kEventLogCapacity + extra; ++i) {
    if (i % exec::kThrottlePerWindow == 0) {
      tick += exec::kThrottleWindowTicks;
      log.setTick(tick);
    }
    log.report(kA, Severity::kDiagnostic, static_cast<std::int32_t>(i), 0);
  }
  const auto c = log.counters();
  EXPECT_EQ(c.suppressed, 0u);
  EXPECT_EQ(c.overwritten, extra);
  std::vector<Event> ev(exec::kEventLogCapacity);
  ASSERT_EQ(log.peek(ev), exec::kEventLogCapacity);
  EXPECT_EQ(ev.front().a0, static_cast<std::int32_t>(extra));
  EXPECT_EQ(ev.back().a0, static_cast<std::int32_t>(exec::kEventLogCapacity + extra - 1));
  EXPECT_EQ(log.size(), exec::kEventLogCapacity);  // peek removes nothing
}

TEST(EventLog, ConcurrentReportersKeepCountersConsistent) {
  EventLog log;
  constexpr int kPerThread = 20'000;
  auto reporter = [&log](exec::EventId id) {
    for (int i = 0; i < kPerThread; ++i) log.report(id, Severity::kDiagnostic, i, 0);
  };
  std::thread t1(reporter, kA), t2(reporter, kB);
  t1.join();
  t2.join();
  const auto c = log.counters();
  EXPECT_EQ(c.reported, 2u * kPerThread);
  EXPECT_EQ(c.stored + c.suppressed, c.reported);
  EXPECT_EQ(c.stored, 2u * exec::kThrottlePerWindow);  // one window (tick 0)
}

TEST(EventLog, FormatsAnEvent) {
  std::array<char, 128> buf{};
  const Event e{330, exec::events::kBudgetOverrun, Severity::kWarningHi, 1, 25000};
  EXPECT_STREQ(exec::formatEvent(e, buf),
               "tick 330 WARNING_HI kBudgetOverrun(0x0103) a0=1 a1=25000");
}

}  // namespace
}  // namespace syncarm::test
