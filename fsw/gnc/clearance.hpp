#pragma once
// The clearance monitor (issue 28 item 3; fsw/gnc/README.md, "Clearance
// monitor"): the smallest gap between the servicer's arm (link cylinders and
// the tool) and the target (body cylinder, two panels), the servicer base box
// and the arm's own non-adjacent links. Pure and allocation-free: the pair
// table is built at configure(), check() reads the model's kinematics
// (RobotData after forwardKinematics) and the target pose.
//
// Guarantee: each pair's value is a lower bound of the exact distance between
// the true solids (never more clearance than there is); the minimum is within
// the README's stated bound of the exact one (tested against FCL on 100 000
// random configurations, tests/unit/fsw/gnc/test_clearance_fcl.cpp).

#include <array>
#include <cstddef>
#include <cstdint>

#include "fsw/gnc/clearance_config.hpp"
#include "fsw/gnc/gnc_config.hpp"
#include "fsw/model/robot_data.hpp"
#include "fsw/model/robot_model.hpp"

namespace syncarm::gnc {

/// One pair the monitor checks: arm part `part` (0..n-1: link part + 1;
/// n: the tool) against `obstacle` (for kLink: arm part `other`).
struct ClearancePair {
  std::uint8_t part = 0;
  Obstacle obstacle = Obstacle::kTargetBody;
  std::uint8_t other = 0;
};

/// Groups of pairs, a bit each; check() takes a mask of them.
enum PairGroup : unsigned {
  kGroupTarget = 1u,  ///< arm parts vs the target body and panels
  kGroupBase = 2u,    ///< arm parts vs the servicer base box
  kGroupSelf = 4u,    ///< arm parts vs each other (non-adjacent)
  kGroupAll = 7u,
};

/// What one check found.
struct ClearanceResult {
  /// m: the smallest clearance over the checked pairs (<= 0: touching or
  /// overlapping possible); +inf when no pair was checked.
  double clearance = 0.0;
  /// Index into ClearanceMonitor::pairs() of the pair it came from.
  std::size_t pairIndex = 0;
  /// clearance < the keep-out margin.
  bool violated = true;
  /// Per pair (indexed like pairs()), m: a lower bound of its distance, and
  /// whether it was refined (within the stated bound of exact) or only
  /// bounded (cheaply shown to be at least the minimum, so not refined).
  std::array<double, kMaxClearancePairs> distance{};
  std::array<bool, kMaxClearancePairs> refined{};
};

/// The monitor: construct, configure once at init, then check at any rate.
class ClearanceMonitor {
 public:
  /// Builds the pair table for a chain of `nLinks` links (1..kMaxClearanceLinks)
  /// and keeps the geometry. Returns kOk, or kBadArgument for a link count out
  /// of range, a non-finite or non-positive size, a panel inner edge not
  /// below its outer edge, or a negative margin (then stays unconfigured).
  [[nodiscard]] Status configure(int nLinks, const ClearanceGeometry& geometry);

  /// One check over the pairs of the groups in `groups` (PairGroup bits).
  /// Reads data.oMi[0..n] (body frames, body 0 the base B) and data.oMee (EE,
  /// x_EE the tool axis) in I, as forwardKinematics leaves them; oMt is the
  /// target frame T in I (R_IT, target CoM). Returns kOk; kNotConfigured
  /// before configure(); kBadArgument when model.n is not the configured
  /// count or a pose is non-finite. On failure `out` holds clearance 0,
  /// violated = true (the safe value).
  [[nodiscard]] Status check(const model::RobotModel& model, const model::RobotData& data,
                             const model::Transform& oMt, ClearanceResult& out,
                             unsigned groups = kGroupAll) const;

  /// The pairs, in check order; pairCount() of them.
  const std::array<ClearancePair, kMaxClearancePairs>& pairs() const { return m_pairs; }
  std::size_t pairCount() const { return m_pairCount; }
  /// Which group a pair is in.
  static PairGroup groupOf(const ClearancePair& p);
  const ClearanceGeometry& geometry() const { return m_geometry; }
  int links() const { return m_links; }

 private:
  ClearanceGeometry m_geometry{};
  std::array<ClearancePair, kMaxClearancePairs> m_pairs{};
  std::size_t m_pairCount = 0;
  int m_links = 0;
};

}  // namespace syncarm::gnc
