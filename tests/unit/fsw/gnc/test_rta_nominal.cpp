// The run-time assurance guard on nominal states (rta_fixtures.hpp's
// kinematic rig): a good primary (DLS) on SPEC §4 nominal episode starts
// never switches; the same inputs give the same bits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "fsw/gnc/dls_guidance.hpp"
#include "tests/unit/fsw/gnc/rta_fixtures.hpp"

namespace syncarm::gnc {
namespace {

using test::enabled;
using test::intoTheFace;
using test::kDt;
using test::kRadPerDeg;
using test::RtaTest;
using test::ScriptLaw;

/// A SPEC §4 nominal episode's start: Eq. 15 +- 15 deg per joint, the base
/// 5 m +- 0.25 m from the target and synchronized to its spin (|wT| <= 3
/// deg/s), the goal on the face disc at 0.10 m stand-off, tilted <= 10 deg,
/// rolled +- 90 deg. The desired EE state is fixed to the target.
struct Nominal {
  Eigen::Vector3d pT;    ///< goal in T
  Eigen::Matrix3d RTee;  ///< goal attitude in T
  void desired(const model::TargetState& t, EeState& d) const {
    const Eigen::Matrix3d RIT = t.q.toRotationMatrix();
    d.R = RIT * RTee;
    d.p = RIT * pT;
    d.w = RIT * t.w;
    d.v = d.w.cross(d.p);
  }
};

Nominal sampleNominal(std::mt19937_64& rng, test::Rig& rig) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
  rig.x = test::nominalState();
  for (int i = 0; i < kArmJoints; ++i) rig.x.q.qm(i) += 15.0 * kRadPerDeg * u(rng);
  rig.x.q.r0.z() = -5.0 - 0.25 * u(rng);
  const double wT = 3.0 * kRadPerDeg * u(rng);
  rig.x.u(0) = wT;  // Eq. 14: w0 = [wT, 0, 0] in B
  rig.target = model::TargetState{};
  rig.target.w = Eigen::Vector3d(0.0, 0.0, wT);
  Nominal n;
  const double r = 0.5 * std::sqrt(u01(rng)), a = M_PI * u(rng);
  n.pT = Eigen::Vector3d(r * std::cos(a), r * std::sin(a), -0.4 - 0.10);
  // x_EE along +z_T tilted <= 10 deg about a random horizontal axis, rolled.
  const double tilt = 10.0 * kRadPerDeg * u01(rng), dir = M_PI * u(rng);
  const Eigen::Matrix3d base =
      Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  n.RTee = Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(dir), std::sin(dir), 0.0)) * base *
           Eigen::AngleAxisd(90.0 * kRadPerDeg * u(rng), Eigen::Vector3d::UnitX());
  return n;
}

TEST_F(RtaTest, AGoodPrimaryNeverSwitchesOnNominalStates) {
  std::mt19937_64 rng(8675309);
  DlsGuidance primary, recovery;
  ASSERT_EQ(primary.configure(model, DlsParams{}), Status::kOk);
  ASSERT_EQ(recovery.configure(model, DlsParams{}), Status::kOk);
  RtaGuidance rta(primary, recovery);
  ASSERT_EQ(rta.configure(model, enabled()), Status::kOk);
  double least = 1e9, leastSigma = 1e9;
  std::uint32_t fired = 0;
  for (int e = 0; e < 8; ++e) {
    test::Rig rig(model);
    const Nominal n = sampleNominal(rng, rig);
    rta.reset();
    for (int k = 0; k < 400; ++k) {  // 120 s: DLS reaches the goal well inside it
      n.desired(rig.target, rig.desired);
      ArmVector cmd;
      ASSERT_EQ(rig.guideOnce(rta, cmd), Status::kOk) << "episode " << e << " step " << k;
      fired |= rta.report().primaryFired;
      least = std::min(least, rta.report().primary.clearance);
      leastSigma = std::min(leastSigma, rta.report().primary.sigma);
      ASSERT_EQ(rta.mode(), RtaMode::kPrimary)
          << "episode " << e << " step " << k << " fired " << rta.report().primaryFired;
      rig.apply(cmd);
    }
  }
  EXPECT_EQ(fired, 0u);
  EXPECT_GT(least, 0.0);
  std::printf("nominal: least clearance margin %.4f m, least sigma margin %.4f\n", least,
              leastSigma);
}

TEST_F(RtaTest, SameInputsSameBits) {
  std::vector<double> bits[2];
  for (auto& out : bits) {
    test::Rig rig(model);
    test::facingTheFace(rig, 0.25);
    rig.target.w = Eigen::Vector3d(0.0, 0.0, 2.0 * kRadPerDeg);
    ScriptLaw primary = intoTheFace(model, 0.05);
    DlsGuidance dls;
    ASSERT_EQ(dls.configure(model, DlsParams{}), Status::kOk);
    RtaGuidance rta(primary, dls);
    ASSERT_EQ(rta.configure(model, enabled()), Status::kOk);
    for (int k = 0; k < 30; ++k) {
      ArmVector cmd;
      (void)rig.guideOnce(rta, cmd);  // the bits are compared, the statuses with them
      const RtaReport& r = rta.report();
      out.insert(out.end(), cmd.data(), cmd.data() + kArmJoints);
      out.insert(out.end(),
                 {r.primary.clearance, r.primary.sigma, r.primary.joint, r.recovery.clearance,
                  static_cast<double>(r.primaryFired), static_cast<double>(r.mode)});
      rig.apply(cmd);
    }
  }
  ASSERT_EQ(bits[0].size(), bits[1].size());
  EXPECT_EQ(std::memcmp(bits[0].data(), bits[1].data(), bits[0].size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace syncarm::gnc
