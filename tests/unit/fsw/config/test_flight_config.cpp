// The flight table loader (fsw/config): the shipped table against the SPEC's
// numbers, a table of bad files (one per status, with its line and key),
// file-level failures, URDF path resolution, and no heap while loading.
#include "fsw/config/flight_config.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "fsw/gnc/singularity.hpp"
#include "tests/support/alloc_counter.hpp"

namespace {

using syncarm::config::FlightConfig;
using syncarm::config::FlightConfigResult;
using S = syncarm::config::FlightConfigStatus;
namespace config = syncarm::config;

constexpr const char* kShipped = "fsw/config/flight.cfg";  // tests run in the source root
constexpr double kDeg = std::numbers::pi / 180.0;

/// A complete, valid table, one entry per line (line i + 1 of the file).
std::vector<std::string> goodLines() {
  return {"base_kp 0.4",
          "base_kd 0.3",
          "arm_kp 2.5",
          "arm_kd 1.25",
          "base_torque_max_Nm 20",
          "base_force_max_N 50",
          "joint_torque_max_Nm 100",
          "joint_rate_cmd_max_deg_s 3",
          "success_position_m 0.05",
          "success_angle_deg 5",
          "success_hold_s 30",
          "singularity_threshold 0.01",
          "nav_stale_limit_ticks 3",
          "guidance_deadline_ticks 1",
          "urdf model.urdf"};
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

FlightConfigResult parse(const std::string& text, FlightConfig& c, std::string_view dir = "") {
  return config::parseFlightConfig(text, dir, c);
}

std::string tempPath(const char* name) {
  return ::testing::TempDir() + name;
}

TEST(FlightConfig, ShippedTableHoldsTheSpecNumbersInSiUnits) {
  FlightConfig c;
  const FlightConfigResult r = config::loadFlightConfig(kShipped, c);
  ASSERT_TRUE(r.ok()) << config::toString(r.status) << " line " << r.line;
  EXPECT_EQ(c.gains.baseKp, 0.4);
  EXPECT_EQ(c.gains.baseKd, 0.3);
  EXPECT_EQ(c.gains.armKp, 2.5);
  EXPECT_EQ(c.gains.armKd, 1.25);
  EXPECT_EQ(c.limits.baseTorque, 20.0);
  EXPECT_EQ(c.limits.baseForce, 50.0);
  EXPECT_EQ(c.limits.jointTorque, 100.0);
  EXPECT_EQ(c.limits.jointRateCmd, 3.0 * kDeg);
  EXPECT_EQ(c.thresholds.position, 0.05);
  EXPECT_EQ(c.thresholds.angle, 5.0 * kDeg);
  EXPECT_EQ(c.thresholds.hold, 30.0);
  EXPECT_EQ(c.singularityThreshold, syncarm::gnc::kDefaultSingularityThreshold);
  EXPECT_EQ(c.navStaleLimitTicks, 3u);
  EXPECT_EQ(c.guidanceDeadlineTicks, 1u);
  EXPECT_STREQ(c.urdfPath.data(), "fsw/config/../../sim/models/servicer.urdf");
  std::ifstream urdf(c.urdfPath.data());
  EXPECT_TRUE(urdf.good()) << c.urdfPath.data();
}

TEST(FlightConfig, CommentsBlankLinesTabsAndCrlfAreAccepted) {
  std::vector<std::string> lines = goodLines();
  lines[0] = "\tbase_kp   0.4   # Table 1\r";
  lines.insert(lines.begin(), "# a comment line");
  lines.insert(lines.begin() + 3, "   ");
  FlightConfig c;
  ASSERT_TRUE(parse(join(lines), c).ok());
  EXPECT_EQ(c.gains.baseKp, 0.4);
  EXPECT_STREQ(c.urdfPath.data(), "model.urdf");  // no base folder: as written
}

TEST(FlightConfig, GuidanceDeadlineIsOptionalAndDefaultsToOneTick) {
  std::vector<std::string> lines = goodLines();
  lines.erase(lines.begin() + 13);
  FlightConfig c;
  ASSERT_TRUE(parse(join(lines), c).ok());
  EXPECT_EQ(c.guidanceDeadlineTicks, 1u);
  lines.push_back("guidance_deadline_ticks 30");
  ASSERT_TRUE(parse(join(lines), c).ok());
  EXPECT_EQ(c.guidanceDeadlineTicks, 30u);
}

struct BadCase {
  const char* what;
  std::size_t index;  ///< line of goodLines() replaced (0-based); npos: appended
  const char* line;   ///< the replacement; nullptr: the line is removed
  S status;
  std::uint32_t expectLine;  ///< 1-based; 0 for a missing key
  const char* key;           ///< expected key, nullptr: none
};

constexpr std::size_t kAppend = static_cast<std::size_t>(-1);

// One row per status a table's text can produce (file-level ones below).
const BadCase kBadCases[] = {
    {"unknown key", 2, "arm_kpp 2.5", S::kUnknownKey, 3, nullptr},
    {"key without value", 0, "base_kp", S::kSyntax, 1, "base_kp"},
    {"two values", 1, "base_kd 0.3 0.4", S::kSyntax, 2, "base_kd"},
    {"duplicate", kAppend, "arm_kd 1.0", S::kDuplicateKey, 16, "arm_kd"},
    {"missing key", 4, nullptr, S::kMissingKey, 0, "base_torque_max_Nm"},
    {"missing urdf", 14, nullptr, S::kMissingKey, 0, "urdf"},
    {"not a number", 3, "arm_kd one", S::kNotANumber, 4, "arm_kd"},
    {"trailing junk", 3, "arm_kd 1.25x", S::kNotANumber, 4, "arm_kd"},
    {"hex", 3, "arm_kd 0x10", S::kNotANumber, 4, "arm_kd"},
    {"nan", 5, "base_force_max_N nan", S::kNonFinite, 6, "base_force_max_N"},
    {"inf", 5, "base_force_max_N inf", S::kNonFinite, 6, "base_force_max_N"},
    {"-inf", 5, "base_force_max_N -inf", S::kNonFinite, 6, "base_force_max_N"},
    {"negative gain", 0, "base_kp -0.4", S::kWrongSign, 1, "base_kp"},
    {"zero limit", 6, "joint_torque_max_Nm 0", S::kWrongSign, 7, "joint_torque_max_Nm"},
    {"negative zero", 6, "joint_torque_max_Nm -0.0", S::kWrongSign, 7, "joint_torque_max_Nm"},
    {"negative ticks", 12, "nav_stale_limit_ticks -3", S::kWrongSign, 13, "nav_stale_limit_ticks"},
    {"rate above 3 deg/s", 7, "joint_rate_cmd_max_deg_s 3.5", S::kOutOfRange, 8,
     "joint_rate_cmd_max_deg_s"},
    {"deadline above 30", 13, "guidance_deadline_ticks 31", S::kOutOfRange, 14,
     "guidance_deadline_ticks"},
    {"deadline zero", 13, "guidance_deadline_ticks 0", S::kWrongSign, 14,
     "guidance_deadline_ticks"},
    {"overflowing literal", 10, "success_hold_s 1e999", S::kOutOfRange, 11, "success_hold_s"},
    {"fractional ticks", 12, "nav_stale_limit_ticks 2.5", S::kNotAnInteger, 13,
     "nav_stale_limit_ticks"},
    {"fractional deadline", 13, "guidance_deadline_ticks 1.5", S::kNotAnInteger, 14,
     "guidance_deadline_ticks"},
    {"line too long", 9, "success_angle_deg 5", S::kLineTooLong, 10, nullptr},  // padded below
};

TEST(FlightConfig, EveryBadTableNamesItsStatusLineAndKey) {
  for (const BadCase& b : kBadCases) {
    std::vector<std::string> lines = goodLines();
    if (b.status == S::kLineTooLong) {
      lines[b.index] = std::string(b.line) + std::string(config::kMaxLineSize, ' ') + "# pad";
    } else if (b.index == kAppend) {
      lines.push_back(b.line);
    } else if (b.line == nullptr) {
      lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(b.index));
    } else {
      lines[b.index] = b.line;
    }
    FlightConfig c;
    c.gains.baseKp = 99.0;
    const FlightConfigResult r = parse(join(lines), c);
    EXPECT_EQ(r.status, b.status) << b.what << ": " << config::toString(r.status);
    EXPECT_EQ(r.line, b.expectLine) << b.what;
    if (b.key == nullptr) {
      EXPECT_TRUE(r.key == nullptr) << b.what << ": " << r.key;
    } else {
      ASSERT_NE(r.key, nullptr) << b.what;
      EXPECT_STREQ(r.key, b.key) << b.what;
    }
    EXPECT_EQ(c.gains.baseKp, 0.0) << b.what << ": outputs are zeroed on failure";
    EXPECT_EQ(c.urdfPath[0], '\0') << b.what;
  }
}

TEST(FlightConfig, ALineOfExactlyTheLimitIsAccepted) {
  std::vector<std::string> lines = goodLines();
  lines[0] = "base_kp 0.4 #";
  lines[0] += std::string(config::kMaxLineSize - lines[0].size(), '-');
  FlightConfig c;
  EXPECT_TRUE(parse(join(lines), c).ok());
  lines[0] += "-";
  EXPECT_EQ(parse(join(lines), c).status, S::kLineTooLong);
}

TEST(FlightConfig, EmptyTableMissesTheFirstKey) {
  FlightConfig c;
  const FlightConfigResult r = parse("", c);
  EXPECT_EQ(r.status, S::kMissingKey);
  EXPECT_STREQ(r.key, "base_kp");
}

TEST(FlightConfig, UrdfPathIsResolvedAgainstTheTablesFolder) {
  std::vector<std::string> lines = goodLines();
  FlightConfig c;
  ASSERT_TRUE(parse(join(lines), c, "a/b").ok());
  EXPECT_STREQ(c.urdfPath.data(), "a/b/model.urdf");
  ASSERT_TRUE(parse(join(lines), c, "/").ok());
  EXPECT_STREQ(c.urdfPath.data(), "/model.urdf");
  lines[14] = "urdf /abs/model.urdf";
  ASSERT_TRUE(parse(join(lines), c, "a/b").ok());
  EXPECT_STREQ(c.urdfPath.data(), "/abs/model.urdf");
  // A path that fits alone but not once resolved against a long folder.
  lines[14] = "urdf " + std::string(240, 'x');
  ASSERT_TRUE(parse(join(lines), c).ok());
  const std::string dir(config::kMaxPathSize - 240, 'd');
  const FlightConfigResult r = parse(join(lines), c, dir);
  EXPECT_EQ(r.status, S::kPathTooLong);
  EXPECT_EQ(r.line, 15u);
  EXPECT_STREQ(r.key, "urdf");
}

TEST(FlightConfig, FileLevelFailuresHaveTheirOwnStatus) {
  FlightConfig c;
  EXPECT_EQ(config::loadFlightConfig(nullptr, c).status, S::kBadArgument);
  EXPECT_EQ(config::loadFlightConfig("", c).status, S::kBadArgument);
  FlightConfigResult r = config::loadFlightConfig("/nonexistent/flight.cfg", c);
  EXPECT_EQ(r.status, S::kCannotOpen);
  EXPECT_EQ(r.osErrno, ENOENT);
  r = config::loadFlightConfig(::testing::TempDir().c_str(), c);  // a folder
  EXPECT_EQ(r.status, S::kReadError);
  EXPECT_EQ(r.osErrno, EISDIR);
  const std::string big = tempPath("flight_big.cfg");
  {
    std::ofstream out(big);
    out << join(goodLines());
    out << std::string(config::kMaxFileSize, '#') << "\n";
  }
  EXPECT_EQ(config::loadFlightConfig(big.c_str(), c).status, S::kFileTooLarge);
  std::remove(big.c_str());
}

TEST(FlightConfig, AFileResolvesTheUrdfNextToItAndLoadsWithoutHeap) {
  ASSERT_TRUE(syncarm::test::allocCounterIsLive());
  const std::string path = tempPath("flight_ok.cfg");
  std::ofstream(path) << join(goodLines());
  FlightConfig c;
  FlightConfigResult r;
  {
    const syncarm::test::AllocationScope scope;
    r = config::loadFlightConfig(path.c_str(), c);
    EXPECT_EQ(scope.count(), 0u);
  }
  ASSERT_TRUE(r.ok()) << config::toString(r.status);
  const std::string dir = path.substr(0, path.rfind('/'));
  EXPECT_EQ(std::string(c.urdfPath.data()), dir + "/model.urdf");
  std::remove(path.c_str());
}

TEST(FlightConfig, DescribeNamesFileLineKeyAndReason) {
  std::vector<std::string> lines = goodLines();
  lines[7] = "joint_rate_cmd_max_deg_s 4";
  FlightConfig c;
  const FlightConfigResult r = parse(join(lines), c);
  char buf[256];
  const std::size_t n = config::describe(r, "flight.cfg", buf, sizeof buf);
  EXPECT_EQ(n, std::string(buf).size());
  EXPECT_EQ(std::string(buf),
            "flight.cfg:8: joint_rate_cmd_max_deg_s: out of range (out-of-range), allowed (0, 3]");
  const FlightConfigResult missing = parse("", c);
  (void)config::describe(missing, "t.cfg", buf, sizeof buf);
  EXPECT_EQ(std::string(buf), "t.cfg: base_kp: missing (missing-key)");
  char tiny[8];
  EXPECT_EQ(config::describe(r, "flight.cfg", tiny, sizeof tiny), sizeof tiny - 1);
  EXPECT_EQ(std::string(tiny), "flight.");
}

TEST(FlightConfig, EveryStatusHasADistinctName) {
  std::vector<std::string> names;
  for (int s = 0; s <= static_cast<int>(S::kPathTooLong); ++s) {
    const std::string n = config::toString(static_cast<S>(s));
    for (const std::string& m : names) EXPECT_NE(n, m);
    names.push_back(n);
  }
  EXPECT_STREQ(config::toString(static_cast<S>(200)), "unknown");
}

}  // namespace
