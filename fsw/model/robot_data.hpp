#pragma once
// Workspace of the model algorithms: everything they write, sized at compile
// time so that no algorithm ever allocates (STYLE §3, §4). One RobotData per
// thread; results are returned as const references into it.

#include <array>

#include "fsw/model/config.hpp"
#include "fsw/model/spatial.hpp"

namespace syncarm::model {

struct RobotModel;

struct RobotData {
  /// Resets the output sizes for a model; call once at init.
  explicit RobotData(const RobotModel& model);

  // Kinematics (forwardKinematics).
  std::array<Transform, kMaxBodies> liMi{};  ///< body i in body i-1
  std::array<Transform, kMaxBodies> oMi{};   ///< body i in I
  Transform oMee{};                          ///< EE frame in I

  // Body-frame spatial quantities of the recursive passes.
  std::array<Vector6, kMaxBodies> v{};  ///< twist of body i, in body i
  std::array<Vector6, kMaxBodies> a{};  ///< spatial acceleration / bias
  std::array<Vector6, kMaxBodies> f{};  ///< force transmitted to body i
  std::array<Vector6, kMaxBodies> S{};  ///< joint motion subspace [axis; 0]
  std::array<Inertia, kMaxBodies> Ycrb{};  ///< composite inertia (CRBA)
  /// Articulated inertia IA and bias force pA (ABA); for i >= 1, after the
  /// backward pass, what body i passes to its parent: Ia = IA - U D^-1 U',
  /// pa = pA + Ia c + U D^-1 u (RBDA Table 7.1).
  std::array<Matrix6, kMaxBodies> IA{};
  std::array<Vector6, kMaxBodies> pA{};
  std::array<Vector6, kMaxBodies> U{};     ///< IA S (ABA)
  std::array<double, kMaxBodies> Dinv{};   ///< 1 / (S' IA S) (ABA)
  std::array<double, kMaxBodies> uu{};     ///< tau - S' pA (ABA)

  // Outputs, in SPART's generalized coordinates (SPEC §2).
  MatrixU H;          ///< generalized inertia matrix (crba)
  MatrixU C;          ///< convective inertia matrix (coriolisMatrix)
  VectorU tau;        ///< generalized force (rnea)
  VectorU udot;       ///< generalized acceleration (aba)
  Jacobian6U Jee;     ///< EE Jacobian, twist [w; v] in I (eeJacobian)
  // Scratch for the Coriolis matrix: one body's Jacobian and its derivative.
  Jacobian6U Jbody;
  Jacobian6U JbodyDot;
};

}  // namespace syncarm::model
