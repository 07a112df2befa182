#pragma once
// The collision truth over an episode (issue 28): after every control tick,
// sim::CollisionTruth on the true plant state (FK of the nominal model's
// kinematics, the target's attitude); keeps the step's and the episode's
// minimum clearance, where and when it happened, and whether a contact
// (distance <= 0) occurred. Read-only on the plant: the episode's bits and
// hash do not depend on it. Used by EpisodeRunner and EpisodeTruth alike.
#include <array>
#include <cstdint>
#include <optional>

#include "fsw/model/robot_data.hpp"
#include "sim/collision/collision_truth.hpp"
#include "sim/plant/plant.hpp"

namespace syncarm::sim {

/// A short name kept inline ("link3", "tool", "target_body", "panel+", ...).
using PlaceName = std::array<char, 16>;

/// The episode's closest approach.
struct ClearanceSummary {
  double minClearance = 1e300;  ///< m, FCL's
  double t = 0.0;               ///< s, when it happened (first tick at the minimum)
  PlaceName part{};             ///< the arm part: a link's URDF name or "tool"
  PlaceName body{};             ///< what it approached: target_body, panel+, panel-, base or a link
  /// Per group (0 target, 1 base, 2 self; gnc::PairGroup order), m.
  std::array<double, 3> groupMin{1e300, 1e300, 1e300};
  bool contact = false;         ///< a pair of a terminating group had distance <= 0
  double contactT = -1.0;       ///< s, the first such tick (-1: none)
  bool selfContact = false;     ///< some self pair had distance <= 0 (terminating or not)
  std::uint64_t fclCalls = 0;   ///< FCL distance queries over the episode
};

class ClearanceTracker {
 public:
  /// Builds the truth for the model's solids and the world's target; the
  /// pairs and the bounds that order the search come from `belief`, the
  /// flight table's geometry; `search`: how (sim/collision/README.md).
  /// `terminate`: the gnc::PairGroup bits whose contact ends the episode.
  /// `model` must outlive the tracker (the episode's config holds it).
  void configure(const model::RobotModel& model, const TargetGeometry& target,
                 const gnc::ClearanceGeometry& belief, TruthSearch search,
                 unsigned terminate = gnc::kGroupAll);
  bool configured() const { return m_model != nullptr; }
  /// Start of an episode.
  void reset();
  /// Start of an agent step: the step minimum restarts.
  void beginStep() { m_stepMin = 1e300; m_stepTicks = 0; }
  /// The plant state s at time t (s): one truth check.
  void tick(const PlantState& s, double t);
  double stepMin() const { return m_stepMin; }
  /// The last tick's check: its smallest distance (m; 1e300 before any).
  double lastDistance() const { return m_last.distance; }
  /// Where the last tick's smallest distance was: the arm part and what it
  /// approached (summary().part / body's names).
  void lastPlace(PlaceName& part, PlaceName& body) const;
  int stepTicks() const { return m_stepTicks; }
  const ClearanceSummary& summary() const { return m_summary; }
  CollisionTruth& truth() { return m_truth; }

 private:
  const model::RobotModel* m_model = nullptr;
  std::optional<model::RobotData> m_data;
  CollisionTruth m_truth;
  ClearanceSummary m_summary;
  TruthClearance m_last;
  double m_stepMin = 1e300;
  int m_stepTicks = 0;
  unsigned m_terminate = gnc::kGroupAll;
};

}  // namespace syncarm::sim
