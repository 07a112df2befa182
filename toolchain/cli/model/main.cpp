// syncarm-model: ground tool for the robot model.
//   syncarm model eval --urdf FILE --cases IN.json --out OUT.json [--summary]

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "fsw/model/urdf_loader.hpp"
#include "toolchain/cli/model/model_eval.hpp"

namespace {

void printSummary(const std::vector<syncarm::tools::EvalResult>& results) {
  std::printf("%-16s %28s %22s %12s %12s\n", "case", "EE position in I [m]", "EE approach x_EE",
              "|Cu|", "|udot|");
  for (const auto& r : results) {
    const Eigen::Vector3d x = r.eeRotation.col(0);
    std::printf("%-16s [%7.4f %7.4f %7.4f] [%6.3f %6.3f %6.3f] %12.4e %12.4e\n", r.id.c_str(),
                r.eePosition.x(), r.eePosition.y(), r.eePosition.z(), x.x(), x.y(), x.z(),
                r.Cu.norm(), r.udot.norm());
  }
}

int runEval(const std::string& urdf, const std::string& casesPath, const std::string& out,
            bool summary) {
  syncarm::model::RobotModel model;
  const syncarm::model::LoadResult r = syncarm::model::loadUrdfFile(urdf.c_str(), model);
  if (!r.ok()) {
    std::fprintf(stderr, "syncarm model eval: %s [%s]\n", r.message.data(), syncarm::model::toString(r.status));
    return 1;
  }
  const auto cases = syncarm::tools::readCases(casesPath, model);
  syncarm::model::RobotData data(model);
  std::vector<syncarm::tools::EvalResult> results;
  for (const auto& c : cases) results.push_back(syncarm::tools::evaluate(model, data, c));
  syncarm::tools::writeResults(out, results);
  if (summary) printSummary(results);
  std::fprintf(stderr, "syncarm model eval: %zu cases -> %s\n", results.size(), out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"syncarm model: the free-flying robot model (fsw/model) as a ground tool"};
  app.require_subcommand(1);
  CLI::App* eval = app.add_subcommand("eval", "H, C u, udot, EE pose and J_ee for each case");
  std::string urdf, cases, out;
  bool summary = false;
  eval->add_option("--urdf", urdf, "robot URDF")->required();
  eval->add_option("--cases", cases, "input cases JSON (docs/model-eval-format.md)")->required();
  eval->add_option("--out", out, "output JSON")->required();
  eval->add_flag("--summary", summary, "print a table of the results");
  CLI11_PARSE(app, argc, argv);
  try {
    return runEval(urdf, cases, out, summary);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "syncarm model eval: %s\n", e.what());
    return 1;
  }
}
