// The nav input component's edge check (fsw/app/nav_input.*, checkNavState;
// docs/icd/dds.md, io::events::RejectReason): a NavState sample of another
// run is wrong-run; a NaN or infinity in any field the FSW uses (base
// state, desired EE state) is non-finite; a quaternion whose squared norm
// is off 1 by 2 % or more is bad-quaternion; anything else is accepted.
// No DDS: the generated C struct only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "fsw/app/nav_input.hpp"
#include "fsw/io/io_events.hpp"

namespace syncarm::app::test {
namespace {

namespace ev = io::events;

constexpr std::uint32_t kRun = 77;

/// A sample of run kRun with a unit attitude and every other value finite.
syncarm_msg_NavState goodSample() {
  syncarm_msg_NavState s;
  std::memset(&s, 0, sizeof(s));
  s.run_id = kRun;
  s.episode = 3;
  s.tick = 41;
  const double q[4] = {0.5, -0.5, 0.5, 0.5};  // unit norm
  std::memcpy(s.q0, q, sizeof(q));
  for (int i = 0; i < 3; ++i) {
    s.r0[i] = 0.1 * i - 5.0;
    s.w0[i] = 0.01 * i;
    s.r0dot[i] = -0.02 * i;
    s.ee_p[i] = 0.3 + i;
    s.ee_w[i] = 0.05;
    s.ee_v[i] = -0.05;
  }
  for (int i = 0; i < 9; ++i) s.ee_R[i] = i % 4 == 0 ? 1.0 : 0.0;
  s.target_q[0] = 1.0;
  return s;
}

/// Every double the check must look at: (name, first element, count).
struct Field {
  const char* name;
  double* (*at)(syncarm_msg_NavState&);
  int n;
};
const Field kFields[] = {
    {"r0", [](syncarm_msg_NavState& s) { return s.r0; }, 3},
    {"q0", [](syncarm_msg_NavState& s) { return s.q0; }, 4},
    {"w0", [](syncarm_msg_NavState& s) { return s.w0; }, 3},
    {"r0dot", [](syncarm_msg_NavState& s) { return s.r0dot; }, 3},
    {"ee_R", [](syncarm_msg_NavState& s) { return s.ee_R; }, 9},
    {"ee_p", [](syncarm_msg_NavState& s) { return s.ee_p; }, 3},
    {"ee_w", [](syncarm_msg_NavState& s) { return s.ee_w; }, 3},
    {"ee_v", [](syncarm_msg_NavState& s) { return s.ee_v; }, 3},
};

TEST(CheckNavState, AcceptsAGoodSample) {
  EXPECT_EQ(checkNavState(goodSample(), kRun), 0);
}

TEST(CheckNavState, AnotherRunIsWrongRun) {
  EXPECT_EQ(checkNavState(goodSample(), kRun + 1), ev::kWrongRun);
  syncarm_msg_NavState s = goodSample();
  s.r0[0] = std::numeric_limits<double>::quiet_NaN();  // the run is checked first
  EXPECT_EQ(checkNavState(s, kRun + 1), ev::kWrongRun);
}

TEST(CheckNavState, ANanOrInfinityInAnyUsedElementIsNonFinite) {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (const Field& f : kFields) {
    for (int i = 0; i < f.n; ++i) {
      for (const double v : bad) {
        syncarm_msg_NavState s = goodSample();
        f.at(s)[i] = v;
        EXPECT_EQ(checkNavState(s, kRun), ev::kNonFinite) << f.name << "[" << i << "] = " << v;
      }
    }
  }
}

TEST(CheckNavState, AQuaternionOffUnitByTwoPercentIsBad) {
  // Squared norm s^2 with s a scale of the unit quaternion: accepted for
  // 0.98 <= s^2 <= 1.02 (the 2 % band), rejected outside.
  const struct {
    double norm2;
    int want;
  } rows[] = {{1.0, 0},
              {0.981, 0},
              {1.019, 0},
              {0.975, ev::kBadQuaternion},
              {1.025, ev::kBadQuaternion},
              {0.0, ev::kBadQuaternion},
              {4.0, ev::kBadQuaternion}};
  for (const auto& r : rows) {
    syncarm_msg_NavState s = goodSample();
    const double k = std::sqrt(r.norm2);
    for (double& q : s.q0) q *= k;
    EXPECT_EQ(checkNavState(s, kRun), r.want) << "|q|^2 = " << r.norm2;
  }
}

}  // namespace
}  // namespace syncarm::app::test
