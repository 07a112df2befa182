// Every bad value of the two per-tick inputs (issue 15 item 6; the table in
// docs/icd/inputs.md), without DDS: the generated C structs only.
// - NavState through NavInput::accept: each field the FSW uses x {NaN, +Inf,
//   -Inf, out of range} is refused with its reason, counted (navRejected)
//   and reported (kSampleRejected, a0 kTopicNav, a1 the reason), and the
//   held sample stays the last good one; so is an older tick of the episode.
// - JointState through DdsJointBus::accept: each joint's position and rate x
//   {NaN, +Inf, -Inf, beyond the URDF limit} is counted and reported
//   (kTopicJoint) and still answers its tick, with the joint's last good
//   value, its missing bit set and the bus faulted (the FSW holds, reason
//   joint-bus: ControlTest.AJointBusFaultHoldsFromSyncOrStandbyUntilACommand)
//   until a good sample.
// The bounds are written out here from their sources (nav: docs/icd/inputs.md;
// joints: sim/models/servicer.urdf, +-6.2832 rad and 0.5 rad/s).
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <vector>

#include "fsw/app/nav_input.hpp"
#include "fsw/io/dds_joint_bus.hpp"
#include "fsw/io/io_events.hpp"
#include "fsw/model/urdf_loader.hpp"

namespace syncarm::app::test {
namespace {

namespace ev = io::events;

constexpr std::uint32_t kRun = 9;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Every event, no throttle.
class Recorder final : public exec::EventSink {
 public:
  void report(exec::EventId id, exec::Severity s, std::int32_t a0,
              std::int32_t a1) noexcept override {
    events.push_back(exec::Event{0, id, s, a0, a1});
  }
  std::vector<exec::Event> events;
};

syncarm_msg_NavState goodNav(std::uint32_t tick = 10) {
  syncarm_msg_NavState s;
  std::memset(&s, 0, sizeof(s));
  s.run_id = kRun;
  s.episode = 2;
  s.tick = tick;
  s.q0[0] = 1.0;
  s.target_q[0] = 1.0;
  s.target_w[2] = 0.05;
  s.r0[0] = -5.0;
  s.w0[0] = 0.05;  // 2.9 deg/s
  s.ee_p[0] = -0.5;
  s.ee_w[0] = 0.05;
  s.ee_v[1] = 0.02;
  for (int i = 0; i < 9; ++i) s.ee_R[i] = i % 4 == 0 ? 1.0 : 0.0;
  return s;
}

/// A NavState field, with the value just beyond its bound (docs/icd/inputs.md).
struct NavField {
  const char* name;
  double* (*at)(syncarm_msg_NavState&);
  int n;
  double beyond;   ///< one element at this value puts the field out of range
  int outOfRange;  ///< the reason for it
};
const NavField kNavFields[] = {
    {"r0", [](syncarm_msg_NavState& s) { return s.r0; }, 3, 100.01, ev::kOutOfRange},
    {"ee_p", [](syncarm_msg_NavState& s) { return s.ee_p; }, 3, 100.01, ev::kOutOfRange},
    {"w0", [](syncarm_msg_NavState& s) { return s.w0; }, 3, 1.001, ev::kOutOfRange},
    {"ee_w", [](syncarm_msg_NavState& s) { return s.ee_w; }, 3, 1.001, ev::kOutOfRange},
    {"r0dot", [](syncarm_msg_NavState& s) { return s.r0dot; }, 3, 10.01, ev::kOutOfRange},
    {"ee_v", [](syncarm_msg_NavState& s) { return s.ee_v; }, 3, 10.01, ev::kOutOfRange},
    {"target_w", [](syncarm_msg_NavState& s) { return s.target_w; }, 3, 1.001, ev::kOutOfRange},
    {"q0", [](syncarm_msg_NavState& s) { return s.q0; }, 4, 0.2, ev::kBadQuaternion},
    {"target_q", [](syncarm_msg_NavState& s) { return s.target_q; }, 4, 0.2, ev::kBadQuaternion},
    {"ee_R", [](syncarm_msg_NavState& s) { return s.ee_R; }, 9, 0.2, ev::kBadRotation},
};

struct NavInputValues : ::testing::Test {
  NavInputValues() {
    nav.setRunId(kRun);
    EXPECT_TRUE(nav.accept(goodNav()));
  }
  Recorder log;
  NavInput nav{log};
};

TEST_F(NavInputValues, EachFieldNanInfAndOutOfRangeIsRefusedCountedAndReported) {
  std::uint32_t rejected = nav.navRejected();
  for (const NavField& f : kNavFields) {
    for (int i = 0; i < f.n; ++i) {
      const struct {
        double v;
        int reason;
      } bad[] = {{kNan, ev::kNonFinite},
                 {kInf, ev::kNonFinite},
                 {-kInf, ev::kNonFinite},
                 {f.beyond, f.outOfRange},
                 {-1e300, f.outOfRange}};
      for (const auto& b : bad) {
        syncarm_msg_NavState s = goodNav(11);
        f.at(s)[i] = b.v;
        EXPECT_FALSE(nav.accept(s)) << f.name << "[" << i << "] = " << b.v;
        EXPECT_EQ(nav.navRejected(), ++rejected);
        ASSERT_FALSE(log.events.empty());
        const exec::Event e = log.events.back();
        EXPECT_EQ(e.id, ev::kSampleRejected);
        EXPECT_EQ(e.severity, exec::Severity::kWarningLo);
        EXPECT_EQ(e.a0, ev::kTopicNav);
        EXPECT_EQ(e.a1, b.reason) << f.name << "[" << i << "] = " << b.v;
        EXPECT_TRUE(nav.navIs(2, 10)) << "the last good sample stays held";
      }
    }
  }
}

TEST_F(NavInputValues, ValuesJustInsideTheBoundsAreAccepted) {
  syncarm_msg_NavState s = goodNav(11);
  s.r0[0] = -99.99;
  s.ee_p[2] = 99.99;
  s.w0[0] = 0.999;
  s.ee_w[0] = 0.0;
  s.ee_w[1] = -0.999;
  s.r0dot[2] = 9.99;
  s.ee_v[0] = -9.99;
  EXPECT_TRUE(nav.accept(s));
  EXPECT_EQ(nav.navRejected(), 0U);
  EXPECT_TRUE(log.events.empty());
}

TEST_F(NavInputValues, EeRMustBeARotation) {
  const auto withR = [](std::initializer_list<double> r) {
    syncarm_msg_NavState s = goodNav(11);
    std::copy(r.begin(), r.end(), s.ee_R);
    return s;
  };
  // 90 deg about z: a rotation.
  EXPECT_EQ(checkNavState(withR({0, -1, 0, 1, 0, 0, 0, 0, 1}), kRun), 0);
  // Scaled by 1.005 (rows' norms^2 1.010: inside 2 %) and by 1.02 (1.040: out).
  EXPECT_EQ(checkNavState(withR({1.005, 0, 0, 0, 1.005, 0, 0, 0, 1.005}), kRun), 0);
  EXPECT_EQ(checkNavState(withR({1.02, 0, 0, 0, 1.02, 0, 0, 0, 1.02}), kRun), ev::kBadRotation);
  // A reflection (orthonormal, det -1) and a zero matrix.
  EXPECT_EQ(checkNavState(withR({1, 0, 0, 0, 1, 0, 0, 0, -1}), kRun), ev::kBadRotation);
  EXPECT_EQ(checkNavState(withR({0, 0, 0, 0, 0, 0, 0, 0, 0}), kRun), ev::kBadRotation);
}

TEST_F(NavInputValues, AnOlderTickOfTheEpisodeIsRefusedATickZeroOrANewEpisodeIsNot) {
  EXPECT_TRUE(nav.accept(goodNav(10)));  // a resend of the tick held
  EXPECT_TRUE(nav.accept(goodNav(12)));
  EXPECT_FALSE(nav.accept(goodNav(11)));
  EXPECT_EQ(log.events.back().a1, ev::kTickBackwards);
  EXPECT_TRUE(nav.navIs(2, 12));
  EXPECT_TRUE(nav.accept(goodNav(0)));  // a restarted simulator begins the episode again
  EXPECT_TRUE(nav.accept(goodNav(1)));
  syncarm_msg_NavState other = goodNav(5);
  other.episode = 1;  // another episode, whatever its number
  EXPECT_TRUE(nav.accept(other));
  EXPECT_EQ(nav.navRejected(), 1U);
  // The pure rule, with nothing accepted before.
  EXPECT_EQ(checkNavOrder(2, 3, false, 2, 9), 0);
  EXPECT_EQ(checkNavOrder(2, 3, true, 2, 9), ev::kTickBackwards);
}

TEST_F(NavInputValues, AnotherRunIsRefusedBeforeAnyValue) {
  syncarm_msg_NavState s = goodNav(11);
  s.run_id = kRun + 1;
  s.r0[0] = kNan;
  EXPECT_FALSE(nav.accept(s));
  EXPECT_EQ(log.events.back().a1, ev::kWrongRun);
}

/// The JointState of tick `tick` with every joint at 0.1 rad, 0.01 rad/s.
syncarm_msg_JointState goodJoints(std::uint32_t tick) {
  syncarm_msg_JointState s;
  std::memset(&s, 0, sizeof(s));
  s.run_id = kRun;
  s.episode = 2;
  s.tick = tick;
  for (int i = 0; i < 7; ++i) {
    s.qm[i] = 0.1 * (i + 1);
    s.qmdot[i] = 0.01;
  }
  return s;
}

struct JointInputValues : ::testing::Test {
  JointInputValues() {
    model::RobotModel m;
    EXPECT_TRUE(model::loadUrdfFile("sim/models/servicer.urdf", m).ok());
    bus.setRange(jointRangeOf(m), io::BadSample::kAnswerFaulted);
    bus.setRunId(kRun);
  }
  Recorder log;
  io::DdsJointBus bus{&log};
};

TEST_F(JointInputValues, TheRangeIsTheServicersUrdfLimits) {
  model::RobotModel m;
  ASSERT_TRUE(model::loadUrdfFile("sim/models/servicer.urdf", m).ok());
  const io::JointRange r = jointRangeOf(m);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(r.lower[i], -6.2832);
    EXPECT_EQ(r.upper[i], 6.2832);
    EXPECT_EQ(r.rate[i], 0.5);
  }
}

TEST_F(JointInputValues, EachJointNanInfAndBeyondItsLimitAnswersItsTickFaultedThenClears) {
  io::JointMeasurement out;
  ASSERT_TRUE(bus.accept(goodJoints(1), out));
  ASSERT_FALSE(bus.faulted());
  std::uint32_t tick = 2, rejected = 0;
  for (int rate = 0; rate < 2; ++rate) {
    for (int j = 0; j < 7; ++j) {
      const struct {
        double v;
        int reason;
      } bad[] = {{kNan, ev::kNonFinite},
                 {kInf, ev::kNonFinite},
                 {-kInf, ev::kNonFinite},
                 {rate != 0 ? 0.5001 : 6.2833, ev::kOutOfRange},
                 {rate != 0 ? -0.5001 : -6.2833, ev::kOutOfRange}};
      for (const auto& b : bad) {
        syncarm_msg_JointState s = goodJoints(tick);
        (rate != 0 ? s.qmdot : s.qm)[j] = b.v;
        const char* what = rate != 0 ? "qmdot" : "qm";
        ASSERT_TRUE(bus.accept(s, out)) << what << j << " = " << b.v;
        EXPECT_EQ(bus.rejected(), ++rejected);
        EXPECT_EQ(log.events.back().id, ev::kSampleRejected);
        EXPECT_EQ(log.events.back().a0, ev::kTopicJoint);
        EXPECT_EQ(log.events.back().a1, b.reason) << what << j << " = " << b.v;
        EXPECT_EQ(out.tick, tick);
        EXPECT_EQ(out.missing, 1U << j);
        EXPECT_TRUE(bus.faulted());
        EXPECT_EQ(bus.faultBits(), 1U << j);
        EXPECT_EQ(out.qm[static_cast<std::size_t>(j)], 0.1 * (j + 1)) << "the last good value";
        EXPECT_EQ(out.qmdot[static_cast<std::size_t>(j)], 0.01);
        ++tick;
        ASSERT_TRUE(bus.accept(goodJoints(tick++), out));  // a good sample clears the fault
        EXPECT_FALSE(bus.faulted());
        EXPECT_EQ(out.missing, 0U);
      }
    }
  }
}

TEST_F(JointInputValues, TheBridgesDefaultDropsABadSampleAndStaysUnfaulted) {
  // hil/bridge's drives: no valid reading, no answer (the FSW then sees a
  // missing TPDO1 on the CAN bus). Finite is the only bound by default.
  io::DdsJointBus drives(&log);
  drives.setRunId(kRun);
  io::JointMeasurement out;
  syncarm_msg_JointState s = goodJoints(1);
  s.qm[3] = 100.0;  // beyond the servicer's limit, but no range is set
  EXPECT_TRUE(drives.accept(s, out));
  s.tick = 2;
  s.qmdot[3] = kNan;
  EXPECT_FALSE(drives.accept(s, out));
  EXPECT_EQ(out.tick, 1U) << "nothing delivered";
  EXPECT_FALSE(drives.faulted());
  EXPECT_EQ(drives.rejected(), 1U);
  EXPECT_EQ(log.events.back().a1, ev::kNonFinite);
}

TEST_F(JointInputValues, TheLimitsThemselvesAreAcceptedAndAnotherRunIsDropped) {
  io::JointMeasurement out;
  syncarm_msg_JointState s = goodJoints(1);
  s.qm[0] = 6.2832;
  s.qm[1] = -6.2832;
  s.qmdot[2] = 0.5;
  s.qmdot[3] = -0.5;
  EXPECT_TRUE(bus.accept(s, out));
  EXPECT_FALSE(bus.faulted());
  EXPECT_EQ(bus.rejected(), 0U);
  s.run_id = kRun + 1;
  s.tick = 2;
  EXPECT_FALSE(bus.accept(s, out));
  EXPECT_EQ(out.tick, 1U) << "nothing delivered";
  EXPECT_EQ(bus.rejected(), 1U);
  EXPECT_EQ(log.events.back().a1, ev::kWrongRun);
}

}  // namespace
}  // namespace syncarm::app::test
