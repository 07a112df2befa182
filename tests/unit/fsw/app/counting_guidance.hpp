#pragma once
// A stub guidance law for the fsw/app tests (FlightOptions::lawOverride):
// counts its calls and resets, records the episode tick (from
// GuidanceInput::t) and the executive tick of each call, and answers a known
// command per call (or a set status), so a test knows exactly when guidance
// ran and which command it produced. Fixed storage, no heap.

#include <array>
#include <cmath>
#include <cstdint>

#include "fsw/gnc/guidance.hpp"

namespace syncarm::app::test {

class CountingGuidance final : public gnc::GuidanceLaw {
 public:
  static constexpr std::size_t kMaxCalls = 64;

  /// The command of call `n` (0-based): distinct per call and per joint,
  /// within the 3 deg/s limit for n < 8 (rad/s).
  static gnc::ArmVector commandOfCall(std::size_t n) {
    gnc::ArmVector c;
    for (int i = 0; i < gnc::kArmJoints; ++i) {
      c(i) = 0.0008 * static_cast<double>(n + 1) * (1.0 + 0.25 * i) * (i % 2 == 0 ? 1.0 : -1.0);
    }
    return c;
  }

  void reset() override { ++resets; }

  gnc::Status step(const gnc::GuidanceInput& in, gnc::ArmVector& qmdotCmd) override {
    const std::size_t n = calls++;
    if (n < kMaxCalls) {
      episodeTicks[n] = static_cast<std::uint32_t>(std::lround(in.t / controlPeriod));
      execTicks[n] = execTick;
    }
    qmdotCmd.setZero();
    if (n == failCall) return failStatus;
    qmdotCmd = useFixed ? fixed : commandOfCall(n);
    return gnc::Status::kOk;
  }

  double controlPeriod = 0.01;       ///< s, to turn GuidanceInput::t into a tick
  std::uint64_t execTick = 0;        ///< set by the rig before each release
  std::size_t failCall = kMaxCalls;  ///< this call answers failStatus (zero command)
  gnc::Status failStatus = gnc::Status::kSingular;
  bool useFixed = false;  ///< answer `fixed` on every call instead of commandOfCall
  gnc::ArmVector fixed = gnc::ArmVector::Zero();

  std::size_t calls = 0;
  std::size_t resets = 0;
  std::array<std::uint32_t, kMaxCalls> episodeTicks{};
  std::array<std::uint64_t, kMaxCalls> execTicks{};
};

}  // namespace syncarm::app::test
