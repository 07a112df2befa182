#pragma once
// The simulator's collision truth (issue 28 item 2): the minimum distance
// between the servicer's arm (its links' and the tool's URDF <collision>
// solids) and the target (body cylinder, panels: the scenario file), the
// servicer base and the arm's own non-adjacent links, by FCL (sim only,
// never fsw/). FCL costs microseconds a pair, so the flight clearance
// monitor (fsw/gnc/clearance.hpp, a certified lower bound per pair, ~1 us
// for all) orders an exact branch and bound: per group, FCL runs on the
// pairs in increasing bound order until the next bound is above the best
// FCL value. The minimum, its pair and every contact are FCL's on every
// pair's, at a few FCL calls per group. See README.md.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fsw/gnc/clearance.hpp"
#include "fsw/model/robot_data.hpp"
#include "fsw/model/robot_model.hpp"
#include "sim/config/scenario_config.hpp"

namespace syncarm::sim {

/// How a check finds the minimum.
enum class TruthSearch : std::uint8_t {
  kBranchAndBound,  ///< exact: FCL in the monitor's bound order (default)
  kEveryPair,       ///< exact: FCL on every pair (the reference)
  /// the flight monitor's certified lower bounds only, no FCL: never more
  /// than the truth, contact when a bound is <= 0 (conservative), exact for
  /// the tool over the target's face; allocates nothing (the training env)
  kMonitor,
};

/// What one truth check found.
struct TruthClearance {
  /// m: the smallest distance over the pairs (<= 0: contact), FCL's (but
  /// kMonitor: the monitor's bound).
  double distance = 1e300;
  /// The pair it came from (the monitor's pair table), and its index.
  gnc::ClearancePair pair{};
  std::size_t pairIndex = 0;
  bool contact = false;  ///< distance <= 0
  int fclCalls = 0;      ///< FCL distance queries this check made
};

/// One solid for FCL (opaque here; collision_truth.cpp).
struct TruthSolid;

class CollisionTruth {
 public:
  CollisionTruth();
  ~CollisionTruth();
  CollisionTruth(CollisionTruth&&) noexcept;
  CollisionTruth& operator=(CollisionTruth&&) noexcept;

  /// Builds the solids: arm parts from `model.collision` (body i's shapes are
  /// link i's, the shape named "tool" on the last body the tool's), the base
  /// from body 0's, the target from `target` (body cylinder, panels: +y_T is
  /// kPanelPlus); pairs: the monitor's table for `belief` (the flight
  /// table's geometry). The monitor's bounds are used (kBranchAndBound,
  /// kMonitor) only when the URDF's and the scenario's solids are the
  /// monitor's contract (`bounded()` tells): otherwise they would not bound
  /// these solids, and FCL runs on every pair, as with kEveryPair. Throws
  /// std::invalid_argument for an arm without collision solids.
  void configure(const model::RobotModel& model, const TargetGeometry& target,
                 const gnc::ClearanceGeometry& belief, TruthSearch search = TruthSearch::kBranchAndBound);

  /// One check of every pair: `data` after forwardKinematics of the true
  /// state on `model` (oMi, oMee), oMt the target frame in I.
  TruthClearance check(const model::RobotModel& model, const model::RobotData& data,
                       const model::Transform& oMt);

  /// The last check's value per pair (indexed like monitor().pairs()), m:
  /// FCL's where it ran, else the monitor's lower bound (then above its
  /// group's minimum).
  double pairDistance(std::size_t k) const { return m_pairDistance[k]; }
  /// Whether the last check ran FCL on pair k.
  bool pairRefined(std::size_t k) const { return m_pairFcl[k]; }

  bool bounded() const { return m_search != TruthSearch::kEveryPair; }
  TruthSearch search() const { return m_search; }
  const gnc::ClearanceMonitor& monitor() const { return m_monitor; }
  /// "link3", "tool" (arm part p of the pair table).
  std::string partName(int part) const;
  /// "target_body", "panel+", "panel-", "base", or the other part's name.
  std::string obstacleName(const gnc::ClearancePair& p) const;

 private:
  void place(const model::RobotData& data, const model::Transform& oMt);
  double fclPair(const gnc::ClearancePair& p, int& calls) const;
  void searchGroup(const model::RobotModel& model, const model::RobotData& data, const model::Transform& oMt,
                   gnc::PairGroup group, TruthClearance& out);
  void keepSmaller(TruthClearance& out, std::size_t k, double v) const;

  gnc::ClearanceMonitor m_monitor;
  TruthSearch m_search = TruthSearch::kEveryPair;
  int m_n = 0;
  std::vector<std::string> m_partNames;
  /// Per arm part (0..n-1 links, n the tool): its solids.
  std::vector<std::vector<TruthSolid>> m_parts;
  std::vector<TruthSolid> m_base, m_body, m_plus, m_minus;
  std::array<double, gnc::kMaxClearancePairs> m_pairDistance{};
  std::array<bool, gnc::kMaxClearancePairs> m_pairFcl{};
  std::array<std::size_t, gnc::kMaxClearancePairs> m_order{};  ///< a group's pairs by bound
};

/// True when the model's and the target's solids are the monitor's contract
/// for `g` (fsw/gnc/README.md), to 1e-9 m: one link cylinder per body from
/// its joint to the next (the last: to the EE tip), the tool on the last
/// body, the base box on the CoM, the target's body and two panels.
bool matchesContract(const model::RobotModel& model, const TargetGeometry& target,
                     const gnc::ClearanceGeometry& g);

/// Whether shape s of body `body` is the tool: the shape named "tool" on the
/// last body (fsw/model/README.md, <collision>).
bool isToolShape(const model::RobotModel& model, int body, const model::CollisionShape& s);

}  // namespace syncarm::sim
