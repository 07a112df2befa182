// syncarm model eval: output reads back bit for bit, ids and order pass
// through, and bad cases are refused naming the case and the field.

#include "toolchain/cli/model/model_eval.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "fsw/model/urdf_loader.hpp"

namespace syncarm::tools {
namespace {

model::RobotModel servicer() {
  model::RobotModel m;
  EXPECT_TRUE(model::loadUrdfFile("sim/models/servicer.urdf", m).ok());
  return m;
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(ModelEval, ResultsRoundTripExactlyInInputOrder) {
  const model::RobotModel m = servicer();
  model::RobotData d(m);
  const auto cases = readCases("sim/models/demo_cases.json", m);
  ASSERT_EQ(cases.size(), 4u);
  std::vector<EvalResult> results;
  for (const auto& c : cases) results.push_back(evaluate(m, d, c));
  const std::string out = ::testing::TempDir() + "eval_out.json";
  writeResults(out, results);
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j.at("cases").size(), cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto& jc = j.at("cases")[k];
    EXPECT_EQ(jc.at("id"), cases[k].id);
    for (int r = 0; r < m.dof(); ++r) {
      for (int c = 0; c < m.dof(); ++c) EXPECT_EQ(jc.at("H")[r][c].get<double>(), results[k].H(r, c));
      EXPECT_EQ(jc.at("udot")[r].get<double>(), results[k].udot[r]);
      EXPECT_EQ(jc.at("J_ee")[r % 6][r].get<double>(), results[k].Jee(r % 6, r));
    }
  }
}

TEST(ModelEval, BadCasesNameTheCaseAndField) {
  const model::RobotModel m = servicer();
  const std::string ok13 = "[0,0,0,0,0,0,0,0,0,0,0,0,0]";
  auto expectError = [&](const std::string& body, const std::string& mention) {
    const std::string path = writeTemp("bad_cases.json", body);
    try {
      (void)readCases(path, m);
      ADD_FAILURE() << "accepted: " << body;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(mention), std::string::npos) << e.what();
    }
  };
  expectError("{\"cases\": [{\"id\": \"a\", \"r0\": [0,0], \"quat\": [1,0,0,0], \"qm\": [0,0,0,0,0,0,0], \"u\": " + ok13 + ", \"tau\": " + ok13 + "}]}", "case 'a': 'r0'");
  expectError("{\"cases\": [{\"id\": \"b\", \"r0\": [0,0,0], \"quat\": [2,0,0,0], \"qm\": [0,0,0,0,0,0,0], \"u\": " + ok13 + ", \"tau\": " + ok13 + "}]}", "unit quaternion");
  expectError("{\"cases\": [{\"id\": \"c\", \"r0\": [0,0,0], \"quat\": [1,0,0,0], \"qm\": [0,0,0,0,0,0], \"u\": " + ok13 + ", \"tau\": " + ok13 + "}]}", "'qm'");
  expectError("{\"cases\": [{\"id\": \"d\", \"r0\": [0,0,0], \"quat\": [1,0,0,0], \"qm\": [0,0,0,0,0,0,0], \"u\": " + ok13 + "}]}", "missing 'tau'");
  expectError("{\"oops\": 1}", "expected");
  expectError("{", "cases file");
}

}  // namespace
}  // namespace syncarm::tools
