#pragma once
// Compile-time capacities of the robot model (STYLE §5). A URDF with more
// revolute joints than kMaxJoints is rejected at load with a clear status.

#include <Eigen/Core>

namespace syncarm::model {

/// Most revolute joints a chain may have.
inline constexpr int kMaxJoints = 12;
/// Most bodies: the floating base plus one per revolute joint.
inline constexpr int kMaxBodies = kMaxJoints + 1;
/// Most generalized velocities: 6 for the base plus one per joint.
inline constexpr int kMaxDof = 6 + kMaxJoints;
/// Longest link or joint name kept (longer names are truncated).
inline constexpr int kMaxNameLength = 48;
/// Most URDF <collision> solids per body (its own and its fixed links').
inline constexpr int kMaxCollisionShapes = 4;

/// Joint-space vector (n entries), storage inline: never allocates.
using VectorJ = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
/// Generalized vector (6 + n entries, ordered like u or tau; SPEC §2).
using VectorU = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1>;
/// Generalized matrix ((6 + n) x (6 + n)), e.g. H or C.
using MatrixU = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof>;
/// A 6 x (6 + n) Jacobian mapping u to a twist [w; v].
using Jacobian6U = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDof>;

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

}  // namespace syncarm::model
