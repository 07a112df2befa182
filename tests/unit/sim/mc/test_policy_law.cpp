// The flight NN engine behind the GuidanceLaw interface: the command equals
// nn::evaluate on the float observation, stays within the action scale, and
// a policy closes the in-process loop deterministically.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sim/mc/policy_law.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"
#include "tests/unit/sim/mc/mc_fixtures.hpp"

namespace syncarm::sim {
namespace {

std::string writeImage(const std::vector<std::uint8_t>& bytes) {
  const std::string path =
      (std::filesystem::temp_directory_path() /
       ("syncarm_test_policy-" + std::to_string(getpid()) + ".img"))
          .string();  // per process: ctest -j runs the tests side by side
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  return path;
}

TEST(PolicyLaw, MatchesTheEngineAndClosesTheLoop) {
  const std::string path = writeImage(syncarm::test::signedImage(syncarm::test::defaultSpec(5)));
  const auto net = loadPolicy(path, nullptr);
  const EpisodeConfig ec = test::episodeConfig();
  EpisodeRunner runner(ec);
  const ScenarioSample s = sampleEpisode(test::scenario(), Campaign::kNominal, 1, 0);
  const StepRecord& rec = runner.reset(s);
  const auto g = makePolicyLaw(net);
  gnc::ArmVector cmd;
  const gnc::GuidanceInput in{rec.observation, runner.measuredState(), runner.desiredEe(),
                              runner.measuredEe(), 0.0};
  ASSERT_EQ(g->step(in, cmd), gnc::Status::kOk);
  std::array<float, nn::kObsDim> obs{};
  for (std::size_t i = 0; i < obs.size(); ++i)
    obs[i] = static_cast<float>(rec.observation(static_cast<int>(i)));
  nn::MlpData data;
  std::array<float, nn::kActionDim> action{};
  ASSERT_EQ(nn::evaluate(*net, data, obs, action), nn::EvalStatus::kOk);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(cmd(i), static_cast<double>(action[static_cast<std::size_t>(i)]));
    EXPECT_LE(std::abs(cmd(i)), net->actionScale + 1e-9);
  }
  EpisodeConfig shortEc = ec;
  shortEc.stepsPerEpisode = 40;
  EpisodeRunner a(shortEc), b(shortEc);
  const auto ga = makePolicyLaw(net), gb = makePolicyLaw(net);
  EXPECT_EQ(a.run(s, *ga).hash, b.run(s, *gb).hash);
  // The full acceptance check with the trusted test key, and a rejection.
  const nn::TrustedKeys keys = syncarm::test::trustedKeys();
  EXPECT_NE(loadPolicy(path, &keys), nullptr);
  const std::string bad = writeImage(
      syncarm::test::signedImage(syncarm::test::defaultSpec(5), syncarm::test::untrustedKey()));
  EXPECT_THROW(loadPolicy(bad, &keys), std::runtime_error);
}

}  // namespace
}  // namespace syncarm::sim
