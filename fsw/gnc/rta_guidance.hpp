#pragma once
// Run-time assurance in guidance (issue 28 item 4; Simplex, Sha 2001, with
// the reverse switch of the Neural Simplex Architecture; ASTM F3269's
// monitor / recovery / safe boundaries; fsw/gnc/README.md, "Run-time
// assurance"). A GuidanceLaw that decorates a primary law (the policy) with
// a recovery law (the DLS baseline), so every host that runs a GuidanceLaw
// gets the guard with no other change.
//
// Each agent step the primary's command is checked before it is applied
// (RtaEnvelope: clearance, sigma_min, joint limits one step ahead; finite,
// in-range output) and so is its record (its status; the EE error growing
// growthSteps steps in a row). The switching rule:
//   PRIMARY  -> RECOVERY  when any check fires (the recovery's command is
//                         used from this very step);
//   RECOVERY -> PRIMARY   after at least dwellSteps recovery commands AND when
//                         the primary's command passes every check with the
//                         return margins added (hysteresis), at most
//                         maxReturns times per episode (then the recovery
//                         flies to the episode's end);
//   RECOVERY -> HOLD      when the recovery's own command fails its checks
//                         (output, its status; clearance or joint limits
//                         only where it leaves that margin worse than the
//                         zero command would: near the boundary it may need
//                         more than a step to clear it): zero command and
//                         Status::kHold, latched until reset() (the
//                         executive goes to HOLD, left by command).
// sigma_min and the error growth are the primary's checks only: the
// recovery law damps near singularities itself, and its error is what the
// recovery exists to reduce. The primary's kNotConfigured (no policy image)
// passes through as is: the executive's no-policy HOLD (SPEC §9).
// Off (RtaParams::enabled false): the primary's step, its command and
// status bit for bit; the recovery never runs.

#include "fsw/gnc/guidance.hpp"
#include "fsw/gnc/rta_envelope.hpp"

namespace syncarm::gnc {

class RtaGuidance final : public GuidanceLaw {
 public:
  /// Both laws must outlive the guard; it resets them in reset().
  RtaGuidance(GuidanceLaw& primary, GuidanceLaw& recovery) noexcept
      : m_primary(primary), m_recovery(recovery) {}

  /// Init time (the envelope's workspace). Statuses: kOk; kBadArgument
  /// (RtaEnvelope::configure's reasons); then the guard stays unconfigured.
  [[nodiscard]] Status configure(const model::RobotModel& model, const RtaSetup& setup);

  /// Start of an episode: both laws reset, mode PRIMARY, counters zeroed.
  void reset() override;

  /// One agent step. Statuses: kOk (the primary's or the recovery's
  /// command); kNotConfigured (before configure(), or the primary's own);
  /// kBadArgument (a non-finite or mis-sized state or observation, no or a
  /// non-finite target state); kHold (mode HOLD). qmdotCmd is zero unless
  /// kOk. Off: the primary's step and nothing else. Guidance thread; no
  /// allocation.
  [[nodiscard]] Status step(const GuidanceInput& in, ArmVector& qmdotCmd) override;

  /// What the last step did (its mode, checks, margins, switch counters).
  const RtaReport& report() const { return m_report; }
  RtaMode mode() const { return m_mode; }
  const RtaEnvelope& envelope() const { return m_envelope; }

 private:
  void trackGrowth(const GuidanceInput& in);
  void enter(RtaMode mode);
  Status recover(const GuidanceInput& in, ArmVector& qmdotCmd);

  GuidanceLaw& m_primary;
  GuidanceLaw& m_recovery;
  RtaEnvelope m_envelope;
  RtaParams m_params;
  bool m_configured = false;
  RtaMode m_mode = RtaMode::kPrimary;
  RtaReport m_report;
  std::uint32_t m_recoverySteps = 0;  ///< recovery commands since the switch
  std::uint32_t m_runPosition = 0;    ///< steps in a row |r~| grew
  std::uint32_t m_runAngle = 0;       ///< steps in a row theta~ grew
  double m_lastPosition = 0.0;        ///< m, |r~| at the previous step
  double m_lastAngle = 0.0;           ///< rad, theta~ at the previous step
  bool m_haveLast = false;
};

}  // namespace syncarm::gnc
