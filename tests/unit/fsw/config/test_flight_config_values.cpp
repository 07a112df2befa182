// Every numeric key of the flight table x {nan, inf, -inf, beyond its bound,
// zero} (issue 15 item 6; docs/icd/inputs.md): refused with its status, the
// key and the line, the output zeroed; the bound itself is accepted. The
// bounds are written out here from fsw/config/README.md (each key's upper
// bound; every value > 0).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fsw/config/flight_config.hpp"

namespace {

namespace config = syncarm::config;
using S = config::FlightConfigStatus;

struct Key {
  const char* name;
  const char* good;   ///< the shipped value
  const char* bound;  ///< the largest value accepted
  const char* over;   ///< just beyond it
};
const Key kKeys[] = {
    {"base_kp", "0.4", "100", "100.001"},
    {"base_kd", "0.3", "100", "100.001"},
    {"arm_kp", "2.5", "100", "100.001"},
    {"arm_kd", "1.25", "100", "100.001"},
    {"base_torque_max_Nm", "20", "1000", "1000.001"},
    {"base_force_max_N", "50", "1000", "1000.001"},
    {"joint_torque_max_Nm", "100", "2000", "2000.001"},
    {"joint_rate_cmd_max_deg_s", "3", "3", "3.001"},
    {"success_position_m", "0.05", "1", "1.001"},
    {"success_angle_deg", "5", "180", "180.001"},
    {"success_hold_s", "30", "420", "420.001"},
    {"singularity_threshold", "0.01", "1", "1.001"},
    {"nav_stale_limit_ticks", "3", "100", "101"},
    {"guidance_deadline_ticks", "1", "30", "31"},
    {"clearance_keep_out_m", "0.03", "1", "1.001"},
    {"link_radius_m", "0.06", "0.5", "0.501"},
    {"tool_radius_m", "0.08", "0.5", "0.501"},
    {"tool_length_m", "0.1", "1", "1.001"},
    {"base_size_x_m", "1.5", "10", "10.001"},
    {"base_size_y_m", "1.2", "10", "10.001"},
    {"base_size_z_m", "1.2", "10", "10.001"},
    {"target_radius_m", "0.5", "10", "10.001"},
    {"target_height_m", "0.8", "10", "10.001"},
    {"panel_width_m", "1", "10", "10.001"},
    {"panel_inner_m", "0.5", "10", "10.001"},
    {"panel_outer_m", "2", "20", "20.001"},
    {"panel_thickness_m", "0.02", "1", "1.001"},
    {"rta_sigma_min", "0.02", "1", "1.001"},
    {"rta_joint_margin_deg", "2", "90", "90.001"},
    {"rta_recovery_clearance_m", "0.01", "1", "1.001"},
    {"rta_dwell_steps", "10", "1000", "1001"},
    {"rta_max_returns", "3", "1000", "1001"},
    {"rta_return_clearance_m", "0.02", "1", "1.001"},
    {"rta_return_sigma", "0.005", "1", "1.001"},
    {"rta_return_joint_deg", "1", "90", "90.001"},
    {"rta_growth_steps", "20", "1400", "1401"},
    {"rta_growth_position_m", "0.001", "1", "1.001"},
    {"rta_growth_angle_deg", "0.1", "180", "180.001"},
};

// The list above is this test's own (from the SPEC and README): it must
// cover every numeric row of the table but the flags, in the table's order.
TEST(FlightConfigValues, TheListCoversEveryNumericRow) {
  std::size_t numeric = 0;
  for (const config::KeyRow& r : config::kFlightKeys) {
    if (r.type == config::KeyType::kPath || r.type == config::KeyType::kFlag) continue;
    ASSERT_LT(numeric, std::size(kKeys)) << r.name << " is not in this test's list";
    EXPECT_STREQ(kKeys[numeric].name, r.name);
    ++numeric;
  }
  EXPECT_EQ(numeric, std::size(kKeys));
}

/// The table with key `k` (line k + 1) set to `value`.
std::string table(std::size_t k, const char* value) {
  std::string s;
  for (std::size_t i = 0; i < std::size(kKeys); ++i) {
    s += std::string(kKeys[i].name) + " " + (i == k ? value : kKeys[i].good) + "\n";
  }
  return s + "urdf model.urdf\n";
}

TEST(FlightConfigValues, EachKeyNanInfBeyondItsBoundAndZeroIsRefusedWithItsLineAndKey) {
  for (std::size_t k = 0; k < std::size(kKeys); ++k) {
    const struct {
      const char* value;
      S status;
    } bad[] = {{"nan", S::kNonFinite},    {"inf", S::kNonFinite},
               {"-inf", S::kNonFinite},   {kKeys[k].over, S::kOutOfRange},
               {"1e999", S::kOutOfRange}, {"0", S::kWrongSign},
               {"-1", S::kWrongSign}};
    for (const auto& b : bad) {
      config::FlightConfig c;
      c.gains.baseKp = 99.0;
      const config::FlightConfigResult r = config::parseFlightConfig(table(k, b.value), "", c);
      EXPECT_EQ(r.status, b.status)
          << kKeys[k].name << " " << b.value << ": " << config::toString(r.status);
      EXPECT_EQ(r.line, k + 1) << kKeys[k].name << " " << b.value;
      ASSERT_NE(r.key, nullptr) << kKeys[k].name << " " << b.value;
      EXPECT_STREQ(r.key, kKeys[k].name);
      EXPECT_EQ(c.gains.baseKp, 0.0) << "zeroed on failure";
    }
  }
}

TEST(FlightConfigValues, EachKeyAtItsBoundIsAccepted) {
  for (std::size_t k = 0; k < std::size(kKeys); ++k) {
    config::FlightConfig c;
    const config::FlightConfigResult r = config::parseFlightConfig(table(k, kKeys[k].bound), "", c);
    EXPECT_TRUE(r.ok()) << kKeys[k].name << " " << kKeys[k].bound << ": "
                        << config::toString(r.status);
  }
}

// The one flag, rta_enabled: 0 and 1 only (the one value that may be 0);
// absent, its default (off). Anything else is refused with its line and key.
TEST(FlightConfigValues, TheRtaFlagIsZeroOrOne) {
  const std::string base = table(0, kKeys[0].good);
  const struct {
    const char* value;
    S status;
    bool enabled;
  } cases[] = {{"1", S::kOk, true},          {"0", S::kOk, false},
               {"2", S::kOutOfRange, false}, {"0.5", S::kOutOfRange, false},
               {"-1", S::kOutOfRange, false}, {"nan", S::kNonFinite, false},
               {"on", S::kNotANumber, false}};
  for (const auto& c : cases) {
    config::FlightConfig out;
    const config::FlightConfigResult r =
        config::parseFlightConfig(base + "rta_enabled " + c.value + "\n", "", out);
    EXPECT_EQ(r.status, c.status) << c.value << ": " << config::toString(r.status);
    EXPECT_EQ(out.rta.enabled, c.enabled) << c.value;
    if (c.status != S::kOk) {
      EXPECT_EQ(r.line, std::size(kKeys) + 2) << c.value;
      ASSERT_NE(r.key, nullptr);
      EXPECT_STREQ(r.key, "rta_enabled");
    }
  }
  config::FlightConfig absent;
  ASSERT_TRUE(config::parseFlightConfig(base, "", absent).ok());
  EXPECT_FALSE(absent.rta.enabled);
  char range[32];
  (void)config::rangeText(config::keyRow(config::FlightKey::kRtaEnabled), range, sizeof range);
  EXPECT_STREQ(range, "0 or 1");
}

}  // namespace
