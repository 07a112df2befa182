#pragma once
// Shared helpers for the closed-loop tests: the shipped scenario + servicer
// as an EpisodeConfig, and the DLS baseline.

#include <gtest/gtest.h>

#include "fsw/gnc/dls_guidance.hpp"
#include "fsw/model/urdf_loader.hpp"
#include "sim/mc/campaign.hpp"

namespace syncarm::sim::test {

/// The shipped scenario file (tests run from the repository root).
inline const ScenarioConfig& scenario() {
  static const ScenarioConfig cfg = loadScenarioConfig("sim/models/scenario.json");
  return cfg;
}

inline EpisodeConfig episodeConfig(Campaign c = Campaign::kNominal) {
  model::RobotModel m;
  const model::LoadResult r = model::loadUrdfFile(scenario().urdfPath.c_str(), m);
  EXPECT_TRUE(r.ok()) << r.message.data();
  return makeEpisodeConfig(scenario(), m, c);
}

inline std::unique_ptr<gnc::GuidanceLaw> makeDls(const EpisodeConfig& ec) {
  auto g = std::make_unique<gnc::DlsGuidance>();
  EXPECT_EQ(g->configure(ec.model, gnc::DlsParams{}), gnc::Status::kOk);
  return g;
}

}  // namespace syncarm::sim::test
