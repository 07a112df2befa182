#pragma once
// Shared helpers for the model tests: the servicer, small URDF chains for
// analytic cases, random states, and a reference RK4 integrator.

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

#include "fsw/model/algorithms.hpp"
#include "fsw/model/urdf_loader.hpp"

namespace syncarm::model::test {

inline constexpr const char* kServicerUrdf = "sim/models/servicer.urdf";

/// Loads the servicer (tests run from the repository root).
inline RobotModel loadServicer() {
  RobotModel m;
  const LoadResult r = loadUrdfFile(kServicerUrdf, m);
  EXPECT_TRUE(r.ok()) << r.message.data();
  return m;
}

/// Loads URDF text, failing the test on error.
inline RobotModel loadText(const std::string& xml) {
  RobotModel m;
  const LoadResult r = loadUrdfString(xml.c_str(), m);
  EXPECT_TRUE(r.ok()) << r.message.data();
  return m;
}

/// One rod link along x on a revolute joint (a URDF <joint> + <link> pair).
inline std::string rodLink(const std::string& parent, const std::string& name, double jointX,
                           const std::string& axis, double mass, double length, double izz) {
  const std::string lc = std::to_string(length / 2);
  return "<joint name=\"j_" + name + "\" type=\"revolute\"><parent link=\"" + parent +
         "\"/><child link=\"" + name + "\"/><origin xyz=\"" + std::to_string(jointX) +
         " 0 0\"/><axis xyz=\"" + axis + "\"/></joint><link name=\"" + name +
         "\"><inertial><origin xyz=\"" + lc + " 0 0\"/><mass value=\"" + std::to_string(mass) +
         "\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"" + std::to_string(izz) +
         "\" iyz=\"0\" izz=\"" + std::to_string(izz) + "\"/></inertial></link>";
}

/// A robot with a base of the given mass and the given links.
inline std::string robotXml(const std::string& links, double baseMass = 100.0) {
  return "<robot name=\"t\"><link name=\"base\"><inertial><mass value=\"" +
         std::to_string(baseMass) +
         "\"/><inertia ixx=\"10\" ixy=\"0\" ixz=\"0\" iyy=\"12\" iyz=\"0\" izz=\"14\"/>"
         "</inertial></link>" +
         links + "</robot>";
}

/// Deterministic random generator for test states (fixed seed per test).
struct Rng {
  explicit Rng(std::uint64_t seed) : gen(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(gen() >> 11) * 0x1.0p-53);
  }
  std::mt19937_64 gen;
};

inline Configuration randomConfiguration(const RobotModel& m, Rng& rng) {
  Configuration q = Configuration::zero(m);
  q.r0 = Eigen::Vector3d(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
  q.q0 = Eigen::Quaterniond(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1),
                            rng.uniform(-1, 1))
             .normalized();
  for (int i = 0; i < m.n; ++i) q.qm[i] = rng.uniform(-3.1, 3.1);
  return q;
}

inline VectorU randomVector(const RobotModel& m, Rng& rng, double scale) {
  VectorU v(m.dof());
  for (int i = 0; i < m.dof(); ++i) v[i] = rng.uniform(-scale, scale);
  return v;
}

/// Configuration moved along u for a time h (exact for constant u).
inline Configuration advance(const Configuration& q, const VectorU& u, double h) {
  Configuration out = q;
  out.r0 += h * u.segment<3>(3);
  const Eigen::Vector3d w = u.head<3>();
  if (w.norm() > 0) out.q0 = q.q0 * Eigen::Quaterniond(Eigen::AngleAxisd(h * w.norm(), w.normalized()));
  out.qm += h * u.tail(q.qm.size());
  return out;
}

/// Free-flying state for the reference integrator.
struct State {
  Configuration q;
  VectorU u;
};

/// One classical RK4 step of the free-flying robot under constant tau.
inline State stepRk4(const RobotModel& m, RobotData& d, const State& s, const VectorU& tau,
                     double dt) {
  struct Deriv {
    Eigen::Vector3d r0dot;
    Eigen::Vector4d q0dot;
    VectorJ qmdot;
    VectorU udot;
  };
  auto deriv = [&](const State& x) {
    Deriv k;
    k.r0dot = x.u.segment<3>(3);
    const Eigen::Vector3d w = x.u.head<3>();
    k.q0dot = 0.5 * (x.q.q0 * Eigen::Quaterniond(0, w.x(), w.y(), w.z())).coeffs();
    k.qmdot = x.u.tail(m.n);
    k.udot = aba(m, d, x.q, x.u, tau);
    return k;
  };
  auto at = [&](const Deriv& k, double h) {
    State x = s;
    x.q.r0 += h * k.r0dot;
    x.q.q0.coeffs() += h * k.q0dot;
    x.q.qm += h * k.qmdot;
    x.u += h * k.udot;
    return x;
  };
  const Deriv k1 = deriv(s);
  const Deriv k2 = deriv(at(k1, dt / 2));
  const Deriv k3 = deriv(at(k2, dt / 2));
  const Deriv k4 = deriv(at(k3, dt));
  Deriv sum;
  sum.r0dot = (k1.r0dot + 2 * k2.r0dot + 2 * k3.r0dot + k4.r0dot) / 6;
  sum.q0dot = (k1.q0dot + 2 * k2.q0dot + 2 * k3.q0dot + k4.q0dot) / 6;
  sum.qmdot = (k1.qmdot + 2 * k2.qmdot + 2 * k3.qmdot + k4.qmdot) / 6;
  sum.udot = (k1.udot + 2 * k2.udot + 2 * k3.udot + k4.udot) / 6;
  State out = at(sum, dt);
  out.q.q0.normalize();
  return out;
}

}  // namespace syncarm::model::test
