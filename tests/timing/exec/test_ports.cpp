// LET ports against the analytic rule: a value written by a job released at
// tick r (writer divisor d, offset o) is seen by readers released at ticks
// >= r + d, and never earlier; before the first publication readers see the
// port's initial value.

#include <gtest/gtest.h>

#include <type_traits>

#include "tests/timing/exec/rig.hpp"

namespace syncarm::test {
namespace {

using exec::Status;
using exec::Threading;

struct Value {
  std::int64_t tick;
};
static_assert(std::is_trivially_copyable_v<Value>);

/// Writer: publishes its release tick (sleeping a little on odd releases).
class Writer final : public exec::Task {
 public:
  explicit Writer(exec::Port<Value>& p) : m_p(p) {}
  const char* name() const noexcept override { return "writer"; }
  void step(exec::TaskContext& ctx) noexcept override {
    if (ctx.releaseIndex() % 2 == 1) exec::sleepForNs(300'000);
    m_p.write(Value{static_cast<std::int64_t>(ctx.tick())});
  }

 private:
  exec::Port<Value>& m_p;
};

/// Reader: records what its latch held at each of its releases.
class Reader final : public exec::Task {
 public:
  explicit Reader(const exec::Port<Value>& p) : in(p) {}
  const char* name() const noexcept override { return "reader"; }
  void step(exec::TaskContext& ctx) noexcept override {
    if (ctx.tick() < seen.size()) seen[ctx.tick()] = in.get().tick;
  }
  exec::Input<Value> in;
  std::array<std::int64_t, 200> seen{};
};

/// Runs 200 ticks of `table` with the Writer on group 1 and the Reader on
/// group 0; returns what the reader's latch held at each tick.
std::array<std::int64_t, 200> writerToReader(std::span<const exec::RateGroupSpec> table,
                                             Threading threading) {
  auto rig = makeRig();
  exec::Port<Value> port{"value", Value{-1}};
  Writer writer(port);
  Reader reader(port);
  reader.seen.fill(-99);
  EXPECT_EQ(rig->configure(table, threading), Status::kOk);
  EXPECT_EQ(rig->ex.addTask(1, writer), Status::kOk);
  EXPECT_EQ(rig->ex.addOutput(1, port), Status::kOk);
  EXPECT_EQ(rig->ex.addTask(0, reader), Status::kOk);
  EXPECT_EQ(rig->ex.addInput(0, reader.in), Status::kOk);
  EXPECT_EQ(rig->ex.start(), Status::kOk);
  for (std::uint64_t k = 0; k < 200; ++k) EXPECT_EQ(rig->clock.release(k), Status::kOk);
  EXPECT_EQ(rig->ex.stop(), Status::kOk);  // the last reader job is done once stop() returns
  return reader.seen;
}

class LetPorts : public ::testing::TestWithParam<Threading> {};

TEST_P(LetPorts, ReaderSeesWriterOutputExactlyAtWriterNextRelease) {
  // Writer on a group with divisor 7 offset 2; reader on a group with divisor 1.
  static constexpr std::array<exec::RateGroupSpec, 2> kTable{{
      {"fast", 1, 0, 40, 5'000, exec::OverrunPolicy::kLog},
      {"slow", 7, 2, 30, 20'000, exec::OverrunPolicy::kLog},
  }};
  static_assert(exec::isValidTable(kTable));
  const std::array<std::int64_t, 200> seen = writerToReader(kTable, GetParam());
  for (std::int64_t k = 0; k < 200; ++k) {
    // Latest writer release r = 2 + 7n with r + 7 <= k.
    std::int64_t expected = -1;
    if (k >= 9) expected = 2 + 7 * ((k - 9) / 7);
    EXPECT_EQ(seen[static_cast<std::size_t>(k)], expected) << "tick " << k;
  }
}

TEST_P(LetPorts, ADeadlineBeforeTheNextReleasePublishesThen) {
  // Writer with divisor 7 offset 2 and LET deadline 3: its output of release
  // r is seen by every reader released at or after r + 3 (and before r + 10).
  static constexpr std::array<exec::RateGroupSpec, 2> kTable{{
      {"fast", 1, 0, 40, 5'000, exec::OverrunPolicy::kLog},
      {"slow", 7, 2, 30, 20'000, exec::OverrunPolicy::kLog, 3},
  }};
  static_assert(exec::isValidTable(kTable));
  const std::array<std::int64_t, 200> seen = writerToReader(kTable, GetParam());
  for (std::int64_t k = 0; k < 200; ++k) {
    // Latest writer release r = 2 + 7n with r + 3 <= k.
    std::int64_t expected = -1;
    if (k >= 5) expected = 2 + 7 * ((k - 5) / 7);
    EXPECT_EQ(seen[static_cast<std::size_t>(k)], expected) << "tick " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Threading, LetPorts,
                         ::testing::Values(Threading::kSingle, Threading::kPerGroup),
                         threadingName);

}  // namespace
}  // namespace syncarm::test
