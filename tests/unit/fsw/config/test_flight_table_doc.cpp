// The flight table's docs come from its rows (STYLE §7e): the key and status
// tables of fsw/config/README.md are rendered here from kFlightKeys and the
// status texts, and must equal the committed README. With
// SYNCARM_UPDATE_DOCS=1 the test rewrites the README's generated sections
// first (then checks them like any run). Also: the shipped table holds every
// row's default, which is what the in-code defaults are.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "fsw/config/flight_config.hpp"
#include "fsw/config/flight_keys.hpp"
#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/gnc/singularity.hpp"
#include "fsw/nn/nn_config.hpp"

namespace {

namespace config = syncarm::config;
using config::KeyType;
using S = config::FlightConfigStatus;

constexpr const char* kReadme = "fsw/config/README.md";  // tests run in the source root
constexpr const char* kShipped = "fsw/config/flight.cfg";

const char* typeName(KeyType t) {
  switch (t) {
    case KeyType::kReal:
      return "real";
    case KeyType::kDegrees:
      return "degrees";
    case KeyType::kTicks:
      return "ticks";
    case KeyType::kPath:
      return "path";
    case KeyType::kCount:
      return "count";
    case KeyType::kFlag:
      return "flag";
  }
  return "?";
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

/// The key table, one line per row.
std::string keyTable() {
  std::string s =
      "| key | type | range | unit | default | need | FlightConfig field | meaning |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const config::KeyRow& r : config::kFlightKeys) {
    const bool path = r.type == KeyType::kPath;
    char range[32];
    (void)config::rangeText(r, range, sizeof range);  // "" for a path
    s += std::string("| `") + r.name + "` | " + typeName(r.type) + " | " + (path ? "—" : range) +
         " | " + (path ? "—" : r.unit) + " | " + (path ? "—" : number(r.defaultValue)) + " | " +
         (r.need == config::Need::kRequired ? "required" : "optional") + " | `" + r.field + "` | " +
         r.meaning + " |\n";
  }
  return s;
}

/// The status table, one line per status.
std::string statusTable() {
  std::string s = "| status | name | reason (in `describe`) |\n| --- | --- | --- |\n";
  for (int i = 0; i <= static_cast<int>(S::kPathTooLong); ++i) {
    const auto st = static_cast<S>(i);
    s += "| " + std::to_string(i) + " | `" + config::toString(st) + "` | " +
         config::reasonText(st) + " |\n";
  }
  return s;
}

std::string beginMarker(const std::string& name) {
  return "<!-- " + name +
         ": generated from the rows (fsw/config/flight_keys.hpp, flight_config.cpp) "
         "by tests/unit/fsw/config/test_flight_table_doc.cpp; SYNCARM_UPDATE_DOCS=1 rewrites it "
         "-->\n";
}

std::string endMarker(const std::string& name) {
  return "<!-- end " + name + " -->\n";
}

std::string readAll(const char* path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The text between the section's markers; npos-style empty + false when absent.
bool section(const std::string& doc, const std::string& name, std::size_t& from, std::size_t& to) {
  const std::string b = beginMarker(name);
  const std::size_t at = doc.find(b);
  if (at == std::string::npos) return false;
  from = at + b.size();
  to = doc.find(endMarker(name), from);
  return to != std::string::npos;
}

/// With SYNCARM_UPDATE_DOCS set, rewrites the section `name` of the README.
void updateIfAsked(const std::string& name, const std::string& body) {
  if (std::getenv("SYNCARM_UPDATE_DOCS") == nullptr) return;
  std::string doc = readAll(kReadme);
  std::size_t from = 0, to = 0;
  ASSERT_TRUE(section(doc, name, from, to)) << kReadme << " has no section " << name;
  doc.replace(from, to - from, body);
  std::ofstream(kReadme) << doc;
}

void expectSection(const std::string& name, const std::string& body) {
  updateIfAsked(name, body);
  const std::string doc = readAll(kReadme);
  std::size_t from = 0, to = 0;
  ASSERT_TRUE(section(doc, name, from, to)) << kReadme << " lacks the markers:\n"
                                            << beginMarker(name) << endMarker(name);
  EXPECT_EQ(doc.substr(from, to - from), body)
      << kReadme << " section " << name
      << " differs from the rows; run the test with SYNCARM_UPDATE_DOCS=1 to rewrite it";
}

TEST(FlightTableDoc, TheReadmesKeyTableIsTheRows) {
  const std::string t = keyTable();
  EXPECT_NE(t.find("| `joint_rate_cmd_max_deg_s` | degrees | (0, 3] | deg/s | 3 | required |"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("| `guidance_deadline_ticks` | ticks | 1..30 | ticks | 1 | optional |"),
            std::string::npos)
      << t;
  expectSection("flight-keys", t);
}

TEST(FlightTableDoc, TheReadmesStatusTableIsTheStatusTexts) {
  const std::string t = statusTable();
  EXPECT_NE(t.find("| 7 | `unknown-key` | unknown key |"), std::string::npos) << t;
  expectSection("flight-statuses", t);
}

TEST(FlightTableDoc, TheShippedTableHoldsEveryRowsDefault) {
  config::FlightConfig shipped;
  const config::FlightConfigResult r = config::loadFlightConfig(kShipped, shipped);
  ASSERT_TRUE(r.ok()) << config::toString(r.status) << " line " << r.line;
  const config::FlightConfig d;  // the rows' defaults, bit for bit what the parser stores
  EXPECT_EQ(shipped.gains.baseKp, d.gains.baseKp);
  EXPECT_EQ(shipped.gains.baseKd, d.gains.baseKd);
  EXPECT_EQ(shipped.gains.armKp, d.gains.armKp);
  EXPECT_EQ(shipped.gains.armKd, d.gains.armKd);
  EXPECT_EQ(shipped.limits.baseTorque, d.limits.baseTorque);
  EXPECT_EQ(shipped.limits.baseForce, d.limits.baseForce);
  EXPECT_EQ(shipped.limits.jointTorque, d.limits.jointTorque);
  EXPECT_EQ(shipped.limits.jointRateCmd, d.limits.jointRateCmd);
  EXPECT_EQ(shipped.thresholds.position, d.thresholds.position);
  EXPECT_EQ(shipped.thresholds.angle, d.thresholds.angle);
  EXPECT_EQ(shipped.thresholds.hold, d.thresholds.hold);
  EXPECT_EQ(shipped.singularityThreshold, d.singularityThreshold);
  EXPECT_EQ(shipped.navStaleLimitTicks, d.navStaleLimitTicks);
  EXPECT_EQ(shipped.guidanceDeadlineTicks, d.guidanceDeadlineTicks);
  EXPECT_EQ(shipped.clearance.keepOut, d.clearance.keepOut);
  EXPECT_EQ(shipped.rta.enabled, d.rta.enabled);
  EXPECT_EQ(shipped.rta.sigmaMin, d.rta.sigmaMin);
  EXPECT_EQ(shipped.rta.jointMargin, d.rta.jointMargin);
  EXPECT_EQ(shipped.rta.dwellSteps, d.rta.dwellSteps);
  EXPECT_EQ(shipped.rta.returnClearance, d.rta.returnClearance);
  EXPECT_EQ(shipped.rta.returnSigma, d.rta.returnSigma);
  EXPECT_EQ(shipped.rta.returnJoint, d.rta.returnJoint);
  EXPECT_EQ(shipped.rta.growthSteps, d.rta.growthSteps);
  EXPECT_EQ(shipped.rta.growthPosition, d.rta.growthPosition);
  EXPECT_EQ(shipped.rta.growthAngle, d.rta.growthAngle);
  EXPECT_EQ(d.urdfPath[0], '\0');
}

TEST(FlightTableDoc, EveryInCodeDefaultIsTheRowsDefault) {
  using config::FlightKey;
  EXPECT_EQ(syncarm::gnc::kDefaultSingularityThreshold, 0.01);
  EXPECT_EQ(config::defaultTicks(FlightKey::kNavStaleLimit), 3u);
  EXPECT_EQ(config::kEpisodeSteps, 1400);
  EXPECT_EQ(config::kEpisodeS, 420.0);
  // The joint-rate cap: the limit's default, the DLS rate limit and the
  // largest policy action scale are the row's 3 deg/s, converted as the parser does.
  const double cap = 3.0 * (3.141592653589793 / 180.0);
  EXPECT_EQ(syncarm::gnc::ActuatorLimits{}.jointRateCmd, cap);
  EXPECT_EQ(syncarm::gnc::DlsParams{}.rateLimit, cap);
  EXPECT_EQ(syncarm::nn::kMaxActionScale, static_cast<float>(cap));
  EXPECT_EQ(syncarm::gnc::SuccessThresholds{}.angle, 5.0 * (3.141592653589793 / 180.0));
  // Run-time assurance: off by default in this branch; its sigma threshold
  // above the terminating one; its angles converted as the parser does.
  const syncarm::gnc::RtaParams rta;
  EXPECT_FALSE(rta.enabled);
  EXPECT_GT(rta.sigmaMin, syncarm::gnc::kDefaultSingularityThreshold);
  EXPECT_EQ(rta.jointMargin, 2.0 * (3.141592653589793 / 180.0));
  EXPECT_EQ(rta.dwellSteps, 10u);
  EXPECT_EQ(rta.growthSteps, 20u);
}

}  // namespace
