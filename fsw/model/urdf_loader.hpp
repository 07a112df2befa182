#pragma once
// Builds a RobotModel from a URDF file at init (tinyxml2). Any serial chain
// of revolute (or continuous) joints on a floating base, with fixed joints
// anywhere; links on fixed joints are lumped into the body they hang from and
// the chain's last link is the EE frame (SPEC §2). <collision> solids (box,
// cylinder, sphere; <mesh> is skipped) go into RobotModel::collision, per
// body, in the body's frame. Never throws: every defect
// is a status with a message naming the URDF element. Init-time only.

#include <array>

#include "fsw/model/robot_model.hpp"

namespace syncarm::model {

/// Why a URDF was rejected.
enum class LoadStatus {
  kOk,
  kFileError,          ///< file missing or unreadable
  kXmlError,           ///< not well-formed XML
  kNotUrdf,            ///< root element is not <robot>
  kMissingAttribute,   ///< a required element or attribute is absent
  kBadNumber,          ///< a numeric attribute does not parse or is not finite
  kDuplicateName,      ///< two links or two joints share a name
  kUnknownJointType,   ///< joint type other than revolute, continuous, fixed
  kMissingParent,      ///< a joint's parent link does not exist
  kMissingChild,       ///< a joint's child link does not exist
  kBadMass,            ///< mass <= 0, or a moving body with no mass at all
  kBadInertia,         ///< inertia tensor not positive definite
  kZeroAxis,           ///< joint axis of zero length
  kBranch,             ///< a link with more than one child joint
  kLoop,               ///< a link with more than one parent joint, or no root
  kSeveralRoots,       ///< more than one link without a parent (disconnected)
  kNoJoints,           ///< no revolute joint at all
  kTooManyJoints,      ///< more revolute joints than kMaxJoints, or too many links
  kBadGeometry,        ///< a <collision> with no geometry, or a size not positive
  kTooManyShapes,      ///< more than kMaxCollisionShapes <collision> solids on one body
};

/// Outcome of a load: a status and a human-readable message.
struct LoadResult {
  LoadStatus status = LoadStatus::kOk;
  std::array<char, 256> message{};
  bool ok() const { return status == LoadStatus::kOk; }
};

/// Name of a status, e.g. "kBadMass" -> "bad-mass".
const char* toString(LoadStatus status);

/// Loads the URDF at `path` into `model`. On failure `model` is left empty (n = 0).
[[nodiscard]] LoadResult loadUrdfFile(const char* path, RobotModel& model);

/// Same, from URDF text held in memory (tests, uploads).
[[nodiscard]] LoadResult loadUrdfString(const char* xml, RobotModel& model);

}  // namespace syncarm::model
