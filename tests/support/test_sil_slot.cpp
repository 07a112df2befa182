// The SIL slot allocator: live slots never share a domain, run id or UDP
// port, whichever process holds them; a killed holder's slot is free at
// once; a domain whose ports someone else has bound is passed over.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <stdexcept>
#include <vector>

#include "tests/support/sil_slot.hpp"
#include "toolchain/cli/sil/joint_path.hpp"

namespace syncarm::test {
namespace {

/// A private lock folder per test, so the SIL tests running beside it keep theirs.
std::string freshDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("syncarm-slot-test-" + std::string(info->name()) + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

/// Forks a child that claims a slot in `dir`, reports its domain and waits to be killed.
pid_t childHoldingASlot(const std::string& dir, std::uint32_t& domain) {
  int fds[2];
  EXPECT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const auto slot = SilSlot::claim(dir);
    const std::uint32_t d = slot->domain();
    if (write(fds[1], &d, sizeof(d)) != static_cast<ssize_t>(sizeof(d))) _exit(1);
    pause();
    _exit(0);
  }
  close(fds[1]);
  EXPECT_EQ(read(fds[0], &domain, sizeof(domain)), static_cast<ssize_t>(sizeof(domain)));
  close(fds[0]);
  return pid;
}

TEST(SilSlot, LiveSlotsShareNothing) {
  const std::string dir = freshDir();
  std::vector<std::unique_ptr<SilSlot>> slots;
  std::set<std::uint32_t> domains, runIds, ports;
  for (int i = 0; i < 40; ++i) {
    slots.push_back(SilSlot::claim(dir));
    const SilSlot& s = *slots.back();
    EXPECT_GE(s.domain(), SilSlot::kFirstDomain);
    EXPECT_LE(s.domain(), SilSlot::kLastDomain);
    EXPECT_TRUE(domains.insert(s.domain()).second) << "domain " << s.domain();
    EXPECT_TRUE(runIds.insert(s.runId()).second) << "run id " << s.runId();
    EXPECT_NE(s.runId(), 1u);  // the launcher's default
    const std::uint32_t p = ground::canUdpPort(s.domain());
    EXPECT_TRUE(ports.insert(p).second && ports.insert(p + 1).second) << "port " << p;
  }
}

TEST(SilSlot, AnotherProcessesSlotIsNotTakenAndIsFreedWhenItIsKilled) {
  const std::string dir = freshDir();
  std::uint32_t held = 0;
  const pid_t pid = childHoldingASlot(dir, held);
  ASSERT_GT(held, 0u);
  {
    const auto mine = SilSlot::claim(dir);
    EXPECT_NE(mine->domain(), held);
  }
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  // The lowest free slot is the killed child's again (mine was released too).
  const auto again = SilSlot::claim(dir);
  EXPECT_EQ(again->domain(), held);
}

TEST(SilSlot, ADomainWhosePortIsBoundElsewhereIsPassedOver) {
  const std::string dir = freshDir();
  std::uint32_t first = 0;
  { first = SilSlot::claim(dir)->domain(); }
  // Someone outside the tests binds the bridge port of that domain.
  const int s = socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(s, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(ground::canUdpPort(first) + 1));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(bind(s, reinterpret_cast<const sockaddr*>(&a), sizeof(a)), 0);
  const auto slot = SilSlot::claim(dir);
  EXPECT_NE(slot->domain(), first);
  close(s);
}

TEST(SilSlot, ClaimingMoreThanExistFailsLoudly) {
  const std::string dir = freshDir();
  std::vector<std::unique_ptr<SilSlot>> slots;
  bool threw = false;
  try {
    for (std::uint32_t i = 0; i <= SilSlot::kLastDomain; ++i) slots.push_back(SilSlot::claim(dir));
  } catch (const std::runtime_error& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find("taken"), std::string::npos);
  }
  EXPECT_TRUE(threw);
  EXPECT_LE(slots.size(), SilSlot::kLastDomain);
}

}  // namespace
}  // namespace syncarm::test
