// CollisionTruth in a build without FCL (SYNCARM_COLLISION_TRUTH OFF: the
// aarch64 cross build, where Debian's arm64 FCL cannot be installed beside
// the host's). Everything links; configure() refuses, naming the option, so
// a campaign there must say --no-collision-truth (tests/cross). No truth is
// faked: nothing past configure() can be reached.
#include <stdexcept>

#include "fsw/core/assert.hpp"
#include "sim/collision/collision_truth.hpp"

namespace syncarm::sim {

struct TruthSolid {};

CollisionTruth::CollisionTruth() = default;
CollisionTruth::~CollisionTruth() = default;
CollisionTruth::CollisionTruth(CollisionTruth&&) noexcept = default;
CollisionTruth& CollisionTruth::operator=(CollisionTruth&&) noexcept = default;

void CollisionTruth::configure(const model::RobotModel&, const TargetGeometry&, const gnc::ClearanceGeometry&,
                               TruthSearch) {
  throw std::runtime_error(
      "collision truth: this build has none (SYNCARM_COLLISION_TRUTH=OFF, no FCL); "
      "run with --no-collision-truth");
}

TruthClearance CollisionTruth::check(const model::RobotModel&, const model::RobotData&, const model::Transform&) {
  SYNCARM_ASSERT(false);  // configure() always throws in this build
  return {};
}

std::string CollisionTruth::partName(int) const { return "?"; }
std::string CollisionTruth::obstacleName(const gnc::ClearancePair&) const { return "?"; }

}  // namespace syncarm::sim
