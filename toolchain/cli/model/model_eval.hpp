#pragma once
// `syncarm model eval`: evaluates the model on a list of cases from a JSON
// file and writes H, C u, udot, the EE pose and J_ee for each (format in
// docs/model-eval-format.md). Ground tool: throws std::runtime_error with the
// offending case and field on bad input.

#include <string>
#include <vector>

#include "fsw/model/algorithms.hpp"

namespace syncarm::tools {

/// One input case (SPEC §2 conventions).
struct EvalCase {
  std::string id;
  model::Configuration q;
  model::VectorU u;
  model::VectorU tau;
};

/// What the tool computes for a case.
struct EvalResult {
  std::string id;
  model::MatrixU H;
  model::VectorU Cu;
  model::VectorU udot;
  Eigen::Vector3d eePosition;
  Eigen::Matrix3d eeRotation;
  model::Jacobian6U Jee;
};

/// Parses the cases file; the model fixes the sizes expected.
std::vector<EvalCase> readCases(const std::string& path, const model::RobotModel& model);

/// Runs the model on one case.
EvalResult evaluate(const model::RobotModel& model, model::RobotData& data, const EvalCase& c);

/// Writes {"cases": [...]} with every number as %.17g.
void writeResults(const std::string& path, const std::vector<EvalResult>& results);

}  // namespace syncarm::tools
