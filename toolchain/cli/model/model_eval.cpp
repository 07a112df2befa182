#include "toolchain/cli/model/model_eval.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace syncarm::tools {
namespace {

using nlohmann::json;

std::runtime_error caseError(const std::string& id, const std::string& what) {
  return std::runtime_error("case '" + id + "': " + what);
}

/// A JSON array of exactly n finite numbers.
std::vector<double> numbers(const json& c, const char* key, std::size_t n, const std::string& id) {
  if (!c.contains(key)) throw caseError(id, std::string("missing '") + key + "'");
  const json& a = c.at(key);
  if (!a.is_array() || a.size() != n) {
    throw caseError(id, std::string("'") + key + "' must be an array of " + std::to_string(n) + " numbers");
  }
  std::vector<double> out;
  for (const json& v : a) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      throw caseError(id, std::string("'") + key + "' has a value that is not a finite number");
    }
    out.push_back(v.get<double>());
  }
  return out;
}

model::VectorU toVectorU(const std::vector<double>& v) {
  return model::VectorU::Map(v.data(), static_cast<Eigen::Index>(v.size()));
}

class Writer {
 public:
  explicit Writer(const std::string& path) : m_file(std::fopen(path.c_str(), "w"), &std::fclose) {
    if (!m_file) throw std::runtime_error("cannot write '" + path + "'");
  }
  std::FILE* get() const { return m_file.get(); }
  void number(double v) { std::fprintf(get(), "%.17g", v); }
  template <typename Vec>
  void vector(const Vec& v) {
    std::fputc('[', get());
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (i) std::fputs(", ", get());
      number(v[i]);
    }
    std::fputc(']', get());
  }
  template <typename Mat>
  void matrix(const Mat& m) {
    std::fputc('[', get());
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      if (r) std::fputs(",\n      ", get());
      vector(m.row(r));
    }
    std::fputc(']', get());
  }

 private:
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> m_file;
};

}  // namespace

std::vector<EvalCase> readCases(const std::string& path, const model::RobotModel& model) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open cases file '" + path + "'");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw std::runtime_error("cases file '" + path + "': " + e.what());
  }
  if (!j.is_object() || !j.contains("cases") || !j.at("cases").is_array()) {
    throw std::runtime_error("cases file '" + path + "': expected {\"cases\": [...]}");
  }
  const std::size_t n = static_cast<std::size_t>(model.n);
  std::vector<EvalCase> cases;
  for (const json& c : j.at("cases")) {
    EvalCase e;
    // Appended, not "#" + ...: GCC 12 at -O3 raises a false -Wrestrict on the operator+.
    std::string fallback = "#";
    fallback += std::to_string(cases.size());
    e.id = c.contains("id") && c.at("id").is_string() ? c.at("id").get<std::string>()
           : c.contains("id") ? c.at("id").dump() : fallback;
    const std::vector<double> r0 = numbers(c, "r0", 3, e.id);
    const std::vector<double> quat = numbers(c, "quat", 4, e.id);
    const std::vector<double> qm = numbers(c, "qm", n, e.id);
    e.q.r0 = Eigen::Vector3d(r0[0], r0[1], r0[2]);
    e.q.q0 = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]);  // [w, x, y, z]
    if (std::abs(e.q.q0.norm() - 1.0) > 1e-6) {
      throw caseError(e.id, "'quat' is not a unit quaternion (norm " + std::to_string(e.q.q0.norm()) + ")");
    }
    e.q.q0.normalize();
    e.q.qm = model::VectorJ::Map(qm.data(), static_cast<Eigen::Index>(n));
    e.u = toVectorU(numbers(c, "u", 6 + n, e.id));
    e.tau = toVectorU(numbers(c, "tau", 6 + n, e.id));
    cases.push_back(std::move(e));
  }
  return cases;
}

EvalResult evaluate(const model::RobotModel& model, model::RobotData& data, const EvalCase& c) {
  EvalResult r;
  r.id = c.id;
  r.H = model::crba(model, data, c.q);
  r.Cu = model::nonlinearEffects(model, data, c.q, c.u);
  r.udot = model::aba(model, data, c.q, c.u, c.tau);
  r.Jee = model::eeJacobian(model, data, c.q);
  r.eePosition = data.oMee.p;
  r.eeRotation = data.oMee.R;
  return r;
}

void writeResults(const std::string& path, const std::vector<EvalResult>& results) {
  Writer w(path);
  std::FILE* f = w.get();
  std::fputs("{\"cases\": [\n", f);
  for (std::size_t k = 0; k < results.size(); ++k) {
    const EvalResult& r = results[k];
    std::fprintf(f, "  {\"id\": %s,\n", json(r.id).dump().c_str());
    std::fputs("   \"H\": ", f), w.matrix(r.H);
    std::fputs(",\n   \"Cu\": ", f), w.vector(r.Cu);
    std::fputs(",\n   \"udot\": ", f), w.vector(r.udot);
    std::fputs(",\n   \"ee_position\": ", f), w.vector(r.eePosition);
    std::fputs(",\n   \"ee_rotation\": ", f), w.matrix(r.eeRotation);
    std::fputs(",\n   \"J_ee\": ", f), w.matrix(r.Jee);
    std::fputs(k + 1 < results.size() ? "},\n" : "}\n", f);
  }
  std::fputs("]}\n", f);
}

}  // namespace syncarm::tools
