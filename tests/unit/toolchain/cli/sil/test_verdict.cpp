// The launcher's verdict (issue 15 item 7): "bit-identical" only when every
// compared field equals the reference to the bit; otherwise "differs" with
// each differing field and both values. The case of the issue: after a
// commanded HOLD the outcome (success, entry, steps) may agree while the
// hash and the reward sum differ; the old verdict said "yes, quantized".
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "toolchain/cli/sil/verdict.hpp"

namespace syncarm::tools {
namespace {

/// A reference result and the status a faithful SIL reports for it.
struct Pair {
  sim::EpisodeResult ref;
  syncarm_msg_EpisodeStatus s{};
  Pair() {
    ref.hash = 0x0123456789ABCDEFULL;
    ref.steps = 1400;
    ref.success.success = true;
    ref.success.entered = true;
    ref.success.firstEntryTime = 123.3;
    ref.success.longestInside = 60.0;
    ref.success.totalInside = 61.2;
    ref.rewardSum = -17.25;
    ref.minSigma = 0.0421;
    ref.success.final.rAx = 0.0012;
    ref.success.final.rTx = 0.0034;
    ref.success.final.theta = 0.0101;
    ref.clearance.minClearance = 0.0837;
    s.hash = ref.hash;
    s.steps = 1400;
    s.success = 1;
    s.entered = 1;
    s.first_entry = 123.3;
    s.longest_inside = 60.0;
    s.total_inside = 61.2;
    s.reward_sum = -17.25;
    s.min_sigma = 0.0421;
    s.final_r_ax = 0.0012;
    s.final_r_tx = 0.0034;
    s.final_theta = 0.0101;
    s.min_clearance = 0.0837;
  }
};

double nextUp(double v) {
  return std::nextafter(v, std::numeric_limits<double>::infinity());
}

TEST(SilVerdict, EqualEverywhereIsBitIdentical) {
  const Pair p;
  const auto d = compareWithReference(p.s, p.ref);
  EXPECT_TRUE(d.empty());
  const std::string dds = verdictText(d, false), can = verdictText(d, true);
  EXPECT_NE(dds.find("SIL == reference (DDS)"), std::string::npos) << dds;
  EXPECT_NE(dds.find("bit-identical"), std::string::npos) << dds;
  EXPECT_NE(can.find("SIL == quantized reference (CAN)"), std::string::npos) << can;
  EXPECT_NE(can.find("bit-identical"), std::string::npos) << can;
  EXPECT_EQ(dds.find("differs"), std::string::npos);
}

TEST(SilVerdict, EachFieldOneUlpOffDiffersAndIsNamed) {
  struct Case {
    const char* field;
    void (*mutate)(syncarm_msg_EpisodeStatus&);
  };
  const Case cases[] = {
      {"state hash", [](auto& s) { s.hash ^= 1; }},
      {"agent steps", [](auto& s) { s.steps += 1; }},
      {"success", [](auto& s) { s.success = 0; }},
      {"entered", [](auto& s) { s.entered = 0; }},
      {"first entry (s)", [](auto& s) { s.first_entry = nextUp(s.first_entry); }},
      {"longest inside (s)", [](auto& s) { s.longest_inside = nextUp(s.longest_inside); }},
      {"total inside (s)", [](auto& s) { s.total_inside = nextUp(s.total_inside); }},
      {"reward sum", [](auto& s) { s.reward_sum = nextUp(s.reward_sum); }},
      {"min sigma", [](auto& s) { s.min_sigma = nextUp(s.min_sigma); }},
      {"final r~_ax (m)", [](auto& s) { s.final_r_ax = nextUp(s.final_r_ax); }},
      {"final r~_tx (m)", [](auto& s) { s.final_r_tx = nextUp(s.final_r_tx); }},
      {"final theta~ (rad)", [](auto& s) { s.final_theta = nextUp(s.final_theta); }},
      {"singular stop", [](auto& s) { s.singular = 1; }},
      {"collision stop", [](auto& s) { s.collision = 1; }},
      {"min clearance (m)", [](auto& s) { s.min_clearance = nextUp(s.min_clearance); }},
  };
  for (const Case& c : cases) {
    Pair p;
    c.mutate(p.s);
    const auto d = compareWithReference(p.s, p.ref);
    ASSERT_EQ(d.size(), 1u) << c.field;
    EXPECT_EQ(d[0].field, c.field);
    EXPECT_NE(d[0].sil, d[0].reference) << c.field;
    const std::string text = verdictText(d, true);
    EXPECT_NE(text.find("differs"), std::string::npos) << text;
    EXPECT_EQ(text.find("bit-identical"), std::string::npos) << text;
    EXPECT_NE(text.find(c.field), std::string::npos) << text;
  }
}

TEST(SilVerdict, BothValuesArePrintedExactly) {
  Pair p;
  p.s.reward_sum = nextUp(p.s.reward_sum);
  const auto d = compareWithReference(p.s, p.ref);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(std::stod(d[0].sil), p.s.reward_sum);  // 17 digits: the double round-trips
  EXPECT_EQ(std::stod(d[0].reference), p.ref.rewardSum);
  p = Pair();
  p.s.hash = 0xFEDCBA9876543210ULL;
  const auto h = compareWithReference(p.s, p.ref);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].sil, "fedcba9876543210");
  EXPECT_EQ(h[0].reference, "0123456789abcdef");
}

TEST(SilVerdict, ACommandedHoldWithTheSameOutcomeDiffers) {
  // The run: success, entry and steps agree, the hash and the reward do not.
  Pair p;
  p.s.hash = 0x1111111111111111ULL;
  p.s.reward_sum = -18.5;
  const auto d = compareWithReference(p.s, p.ref);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].field, "state hash");
  EXPECT_EQ(d[1].field, "reward sum");
  const std::string text = verdictText(d, true);
  EXPECT_NE(text.find("SIL == quantized reference (CAN)"), std::string::npos);
  EXPECT_NE(text.find("differs"), std::string::npos);
  EXPECT_EQ(text.find("yes"), std::string::npos) << text;
}

TEST(SilVerdict, SignedZeroAndNanAreNotEqualBits) {
  Pair p;
  p.ref.success.final.theta = 0.0;
  p.s.final_theta = -0.0;
  EXPECT_EQ(compareWithReference(p.s, p.ref).size(), 1u);
  p.s.final_theta = 0.0;
  EXPECT_TRUE(compareWithReference(p.s, p.ref).empty());
  p.s.min_sigma = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(compareWithReference(p.s, p.ref).size(), 1u);
}

}  // namespace
}  // namespace syncarm::tools
