// BatchEnv (sim/python/batch_env.hpp) in C++, against itself:
// - 1, 2 and (where the machine has the cores) 3 threads give the same bits
//   for obs, reward, terminated, truncated, final obs and the DLS expert over
//   300 agent steps of 5 envs (uneven slices);
// - the thread limit min(cores, n) is enforced and named in the message;
// - step() allocates nothing and creates no thread after construction;
// - a contact ends a training episode as terminated (issue 28 item 5), and
//   the env's clearance is the flight monitor's bound at the true state.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/python/batch_env.hpp"
#include "tests/support/alloc_counter.hpp"

namespace syncarm::sim {
namespace {

constexpr const char* kConfig = "sim/models/scenario.json";

/// Everything a run of the env writes, step after step.
struct Rollout {
  std::vector<float> obs, reward, finalObs, expert;
  std::vector<unsigned char> terminated, truncated;
};

Rollout roll(int n, int threads, int steps) {
  BatchEnv env(kConfig, "spin-error", n, threads, 1);
  std::vector<float> obs(static_cast<std::size_t>(n * BatchEnv::kObs));
  std::vector<float> fin(obs.size());
  std::vector<float> act(static_cast<std::size_t>(n * BatchEnv::kAct));
  std::vector<float> rew(static_cast<std::size_t>(n));
  std::unique_ptr<bool[]> te(new bool[static_cast<std::size_t>(n)]);
  std::unique_ptr<bool[]> tr(new bool[static_cast<std::size_t>(n)]);
  std::mt19937 gen(3);
  std::uniform_real_distribution<float> U(-1.2f, 1.2f);  // beyond +-1: the clip acts too
  Rollout r;
  env.reset(11, obs.data());
  r.obs = obs;
  for (int k = 0; k < steps; ++k) {
    for (float& a : act) a = U(gen);
    env.step(act.data(), obs.data(), rew.data(), te.get(), tr.get(), fin.data());
    r.obs.insert(r.obs.end(), obs.begin(), obs.end());
    r.finalObs.insert(r.finalObs.end(), fin.begin(), fin.end());
    r.reward.insert(r.reward.end(), rew.begin(), rew.end());
    for (int i = 0; i < n; ++i) {
      r.terminated.push_back(te[static_cast<std::size_t>(i)] ? 1 : 0);
      r.truncated.push_back(tr[static_cast<std::size_t>(i)] ? 1 : 0);
    }
    if (k % 50 == 49) {
      env.expertActions(act.data());
      r.expert.insert(r.expert.end(), act.begin(), act.end());
    }
  }
  return r;
}

/// Same bytes (so -0 vs +0 or a NaN pattern would count as a difference).
template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(BatchEnv, ResultsDoNotDependOnTheThreadCount) {
  constexpr int kN = 5;
  constexpr int kSteps = 300;
  const Rollout one = roll(kN, 1, kSteps);
  std::vector<int> counts = {2};
  if (BatchEnv::maxThreads(kN) >= 3) counts.push_back(3);
  for (int threads : counts) {
    if (threads > BatchEnv::maxThreads(kN)) continue;  // a 1-core machine: nothing to compare
    const Rollout r = roll(kN, threads, kSteps);
    EXPECT_TRUE(sameBits(one.obs, r.obs)) << threads << " threads";
    EXPECT_TRUE(sameBits(one.finalObs, r.finalObs)) << threads << " threads";
    EXPECT_TRUE(sameBits(one.reward, r.reward)) << threads << " threads";
    EXPECT_TRUE(sameBits(one.terminated, r.terminated)) << threads << " threads";
    EXPECT_TRUE(sameBits(one.truncated, r.truncated)) << threads << " threads";
    EXPECT_TRUE(sameBits(one.expert, r.expert)) << threads << " threads";
  }
  // Not trivially equal: the arm moved and earned rewards.
  bool moved = false;
  for (std::size_t k = 0; k < static_cast<std::size_t>(kN * BatchEnv::kObs); ++k) {
    moved = moved || one.obs[k] != one.obs[one.obs.size() - 1 - k];
  }
  EXPECT_TRUE(moved);
  bool rewarded = false;
  for (float x : one.reward) rewarded = rewarded || x != 0.0f;
  EXPECT_TRUE(rewarded);
}

TEST(BatchEnv, RefusesThreadsBeyondCoresOrEnvs) {
  const int most = BatchEnv::maxThreads(4);
  EXPECT_GE(most, 1);
  EXPECT_LE(most, 4);
  for (int bad : {0, -1, most + 1}) {
    try {
      BatchEnv env(kConfig, "nominal", 4, bad, 1);
      ADD_FAILURE() << bad << " threads accepted";
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("between 1 and " + std::to_string(most)), std::string::npos) << msg;
      EXPECT_NE(msg.find("cores"), std::string::npos) << msg;
    }
  }
  // More threads than envs: a batch of one takes one thread.
  EXPECT_EQ(BatchEnv::maxThreads(1), 1);
  EXPECT_THROW(BatchEnv(kConfig, "nominal", 1, 2, 1), std::invalid_argument);
  EXPECT_NO_THROW(BatchEnv(kConfig, "nominal", 4, most, 1));
}

TEST(BatchEnv, StepAllocatesNothing) {
  constexpr int kN = 4;
  BatchEnv env(kConfig, "nominal", kN, BatchEnv::maxThreads(kN), 1);
  std::vector<float> obs(kN * BatchEnv::kObs), fin(obs.size()), rew(kN);
  std::vector<float> act(kN * BatchEnv::kAct, 0.3f);
  bool te[kN], tr[kN];
  env.reset(2, obs.data());
  env.step(act.data(), obs.data(), rew.data(), te, tr, fin.data());  // warm
  ASSERT_TRUE(syncarm::test::allocCounterIsLive());
  syncarm::test::AllocationScope scope;
  for (int k = 0; k < 20; ++k) env.step(act.data(), obs.data(), rew.data(), te, tr, fin.data());
  env.expertActions(act.data());
  EXPECT_EQ(scope.count(), 0u);  // a std::thread per step would allocate its state
}

/// The shipped scenario with the target's body `height` m tall, in a file of its own.
std::string scenarioWithTargetHeight(double height) {
  nlohmann::json j;
  std::ifstream(kConfig) >> j;
  j["target"]["body"]["height_m"] = height;
  j["flight_config"] = std::filesystem::absolute("fsw/config/flight.cfg").string();
  const std::string path =
      (std::filesystem::temp_directory_path() / ("syncarm_batch_env_h" + std::to_string(height) + ".json")).string();
  std::ofstream(path) << j.dump();
  return path;
}

TEST(BatchEnv, AContactEndsTheTrainingEpisodeAsTerminated) {
  constexpr int kN = 2;
  std::vector<float> obs(kN * BatchEnv::kObs), fin(obs.size()), rew(kN);
  std::vector<float> act(kN * BatchEnv::kAct, 0.0f);
  bool te[kN], tr[kN];
  // A 9.6 m body reaches z_T = -4.8 m: through the arm and the base 5 m away.
  const std::string tall = scenarioWithTargetHeight(9.6);
  BatchEnv env(tall, "nominal", kN, 1, 1);
  env.reset(5, obs.data());
  env.step(act.data(), obs.data(), rew.data(), te, tr, fin.data());
  for (int i = 0; i < kN; ++i) {
    EXPECT_TRUE(te[i]) << i;
    EXPECT_FALSE(tr[i]) << i;
    EXPECT_TRUE(env.ends()[static_cast<std::size_t>(i)].collision) << i;
    EXPECT_FALSE(env.ends()[static_cast<std::size_t>(i)].singular) << i;
    EXPECT_LE(env.ends()[static_cast<std::size_t>(i)].minClearance, 0.0) << i;
    EXPECT_EQ(env.ends()[static_cast<std::size_t>(i)].length, 1) << i;
  }
  std::filesystem::remove(tall);
  // The shipped target: clear, the step not terminated; the clearance is a
  // positive distance below the 5 m separation.
  BatchEnv ok(kConfig, "nominal", kN, 1, 1);
  ok.reset(5, obs.data());
  ok.step(act.data(), obs.data(), rew.data(), te, tr, fin.data());
  for (int i = 0; i < kN; ++i) {
    EXPECT_FALSE(te[i]) << i;
    EXPECT_GT(ok.clearance()[static_cast<std::size_t>(i)], 0.0) << i;
    EXPECT_LT(ok.clearance()[static_cast<std::size_t>(i)], 5.0) << i;
  }
}

}  // namespace
}  // namespace syncarm::sim
