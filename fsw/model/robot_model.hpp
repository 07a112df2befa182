#pragma once
// The free-flying serial-chain robot: constant description, built once at
// init by the URDF loader and read-only afterwards (model/data split, STYLE §3).
//
// Bodies: 0 is the floating base, whose frame B sits at the base's centre of
// mass (SPART); body i (1..n) is the link moved by revolute joint i, its frame
// the joint frame rotated by qm(i-1). Links attached by fixed joints are
// lumped into the body they hang from. The EE frame is the last such link.

#include <array>
#include <cstdint>

#include "fsw/model/config.hpp"
#include "fsw/model/spatial.hpp"

namespace syncarm::model {

/// A name kept in fixed storage, NUL-terminated.
using Name = std::array<char, kMaxNameLength>;

/// Joint limits from URDF <limit>; +/-inf where the URDF gives none.
struct JointLimits {
  double lower = -1e300;     ///< rad
  double upper = 1e300;      ///< rad
  double velocity = 1e300;   ///< rad/s
  double effort = 1e300;     ///< N m
};

/// How the algorithms treat a revolute joint (fsw/model/joint_axis.hpp), as
/// Pinocchio's JointModelRX/RY/RZ vs JointModelRevoluteUnaligned:
/// kAxisX/Y/Z when the axis is exactly +-e_x/y/z and the joint placement has
/// no rotation (R == I), so S = [+-e_k; 0] is a signed unit column and liMi.R
/// a rotation about e_k; the passes then pick elements instead of
/// multiplying, with the same results to the bit as kGeneric.
enum class JointKind : std::uint8_t { kGeneric, kAxisX, kAxisY, kAxisZ };

/// A URDF <collision> geometry kind (mesh is not supported: it is skipped).
enum class ShapeKind : std::uint8_t { kBox, kCylinder, kSphere };

/// One collision solid of a body, from URDF <collision>: its geometry and
/// its frame in the body's frame (a cylinder's axis is the frame's z, as in
/// URDF; every shape is centred on its frame's origin).
struct CollisionShape {
  ShapeKind kind = ShapeKind::kSphere;
  /// m: box: full sides x, y, z; cylinder: (radius, length, 0); sphere: (radius, 0, 0).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Transform origin{};  ///< shape frame in the body frame
  Name name{};         ///< the <collision name> attribute ("" when absent)
};

/// A body's collision solids, a fixed-capacity list (links on fixed joints
/// add theirs to the body they are lumped into).
struct CollisionList {
  std::array<CollisionShape, kMaxCollisionShapes> shape{};
  int count = 0;
};

struct RobotModel {
  /// Number of revolute joints n; generalized size is 6 + n.
  int n = 0;
  /// Inertia of each body about its frame's origin, in its frame
  /// ([0]: the base about its centre of mass, so its h is zero).
  std::array<Inertia, kMaxBodies> inertia{};
  /// For body i >= 1: joint i's frame in body i-1's frame (at qm = 0).
  std::array<Transform, kMaxBodies> jointPlacement{};
  /// For body i >= 1: unit joint axis in joint i's frame.
  std::array<Eigen::Vector3d, kMaxBodies> axis{};
  /// For body i >= 1: joint i's kind and, for kAxis*, the axis' sign (+-1):
  /// axis[i] = axisSign[i] e_k. All kGeneric until specializeJoints().
  std::array<JointKind, kMaxBodies> jointKind{};
  std::array<double, kMaxBodies> axisSign{};
  /// For body i >= 1: limits of joint i.
  std::array<JointLimits, kMaxBodies> limits{};
  /// The EE frame in body n's frame.
  Transform eePlacement{};
  /// Body 0's frame B in the URDF root link's frame (a pure translation to the CoM).
  Transform baseInRootLink{};
  /// URDF names: bodyName[i] is the link of body i, jointName[i] its joint.
  std::array<Name, kMaxBodies> bodyName{};
  std::array<Name, kMaxBodies> jointName{};
  Name eeName{};
  /// For body i (0: the base): its collision solids (empty when the URDF
  /// has no <collision> elements; the dynamics never read them).
  std::array<CollisionList, kMaxBodies> collision{};

  /// Generalized size 6 + n.
  int dof() const { return 6 + n; }
  /// Total mass, kg.
  double totalMass() const {
    double m = 0.0;
    for (int i = 0; i <= n; ++i) m += inertia[i].m;
    return m;
  }
};

/// Sets each joint's kind from its axis and placement (the URDF loader calls
/// it with enable = true); enable = false makes every joint kGeneric, the
/// reference path (tests and tests/bench compare the two). Init time only.
void specializeJoints(RobotModel& model, bool enable = true);

/// Generalized positions (SPEC §2): base CoM position r0 in I, base attitude
/// q0 = q_IB (Hamilton, unit), joint angles qm (n entries, rad).
struct Configuration {
  Eigen::Vector3d r0 = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();
  VectorJ qm;

  /// The zero configuration of a model: base at the origin, unrotated.
  static Configuration zero(const RobotModel& model) {
    Configuration q;
    q.qm = VectorJ::Zero(model.n);
    return q;
  }
};

}  // namespace syncarm::model
