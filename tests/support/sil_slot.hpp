#pragma once
// The network resources of one SIL process set in a test: a DDS domain, a
// run id and the CAN-over-UDP port pair, all from one allocator.
//
// A slot is claimed with an exclusive flock on <dir>/domain-<d>.lock and held
// until the SilSlot is destroyed, so any number of ctest jobs (and test runs
// of other checkouts on the same host) get distinct slots; the kernel drops
// the lock of a killed test, so its slot is free again at once. A domain is
// only taken when its UDP port pair can be bound, which keeps a user's SIL
// run on the same host out of the way too. The run id is the domain's own,
// so no two live slots share one either.
#include <cstdint>
#include <memory>
#include <string>

namespace syncarm::test {

class SilSlot {
 public:
  /// Claims the lowest free slot. Throws std::runtime_error when all 232 are taken.
  /// `dir`: where the lock files live (created if missing).
  static std::unique_ptr<SilSlot> claim(const std::string& dir = defaultDir());
  ~SilSlot();
  SilSlot(const SilSlot&) = delete;
  SilSlot& operator=(const SilSlot&) = delete;

  static constexpr std::uint32_t kFirstDomain = 1;
  static constexpr std::uint32_t kLastDomain = 232;  ///< the launcher's range
  static std::string defaultDir();

  std::uint32_t domain() const { return m_domain; }
  /// 1000 + domain: never the launcher's default run id 1.
  std::uint32_t runId() const { return 1000 + m_domain; }

 private:
  SilSlot(std::uint32_t domain, int fd) : m_domain(domain), m_fd(fd) {}
  std::uint32_t m_domain;
  int m_fd;
};

}  // namespace syncarm::test
