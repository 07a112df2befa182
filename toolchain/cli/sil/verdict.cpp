#include "toolchain/cli/sil/verdict.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "fsw/canopen/canopen_defs.hpp"
#include "fsw/canopen/codec.hpp"

namespace syncarm::tools {

namespace {

double roundTrip(double v, double countsPerUnit) {
  std::int32_t c = 0;
  (void)canopen::toCounts(v, countsPerUnit, c);  // saturation: as the drives do
  return canopen::fromCounts(c, countsPerUnit);
}

std::string exact(double v) {
  char b[40];
  std::snprintf(b, sizeof(b), "%.17g", v);
  return b;
}

std::string hex(std::uint64_t v) {
  char b[24];
  std::snprintf(b, sizeof(b), "%016llx", static_cast<unsigned long long>(v));
  return b;
}

}  // namespace

sim::JointPathModel canJointQuantization() {
  sim::JointPathModel m;
  m.measure = [](double& q, double& qdot) {
    q = roundTrip(q, canopen::kPositionCountsPerRad);
    qdot = roundTrip(qdot, canopen::kVelocityCountsPerRadPerSec);
  };
  m.actuate = [](double tau) { return roundTrip(tau, canopen::kTorqueCountsPerNm); };
  return m;
}

std::vector<Difference> compareWithReference(const syncarm_msg_EpisodeStatus& s,
                                             const sim::EpisodeResult& ref) {
  std::vector<Difference> d;
  const auto real = [&](const char* field, double sil, double r) {
    // Bit equality: -0.0 and 0.0 differ (== calls them equal), a NaN equals only its own bits.
    if (std::memcmp(&sil, &r, sizeof(double)) != 0) d.push_back({field, exact(sil), exact(r)});
  };
  const auto flag = [&](const char* field, bool sil, bool r) {
    if (sil != r) d.push_back({field, sil ? "yes" : "no", r ? "yes" : "no"});
  };
  if (s.hash != ref.hash) d.push_back({"state hash", hex(s.hash), hex(ref.hash)});
  if (static_cast<std::int64_t>(s.steps) != ref.steps)
    d.push_back({"agent steps", std::to_string(s.steps), std::to_string(ref.steps)});
  flag("success", s.success != 0, ref.success.success);
  flag("entered", s.entered != 0, ref.success.entered);
  real("first entry (s)", s.first_entry, ref.success.firstEntryTime);
  real("longest inside (s)", s.longest_inside, ref.success.longestInside);
  real("total inside (s)", s.total_inside, ref.success.totalInside);
  real("reward sum", s.reward_sum, ref.rewardSum);
  real("min sigma", s.min_sigma, ref.minSigma);
  real("final r~_ax (m)", s.final_r_ax, ref.success.final.rAx);
  real("final r~_tx (m)", s.final_r_tx, ref.success.final.rTx);
  real("final theta~ (rad)", s.final_theta, ref.success.final.theta);
  flag("singular stop", s.singular != 0, ref.terminatedSingular);
  flag("collision stop", s.collision != 0, ref.terminatedCollision);
  real("min clearance (m)", s.min_clearance, ref.clearance.minClearance);
  return d;
}

std::string verdictText(const std::vector<Difference>& d, bool quantized) {
  const char* what = quantized ? "SIL == quantized reference (CAN)" : "SIL == reference (DDS)";
  char line[160];
  std::snprintf(line, sizeof(line), "%-34s %16s\n", what, d.empty() ? "bit-identical" : "differs");
  std::string out = line;
  for (const Difference& x : d) {
    std::snprintf(line, sizeof(line), "  differs: %-22s SIL %s, reference %s\n", x.field.c_str(),
                  x.sil.c_str(), x.reference.c_str());
    out += line;
  }
  return out;
}

}  // namespace syncarm::tools
