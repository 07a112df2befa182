#pragma once
// The clearance monitor's parameters and capacities (issue 28 item 3): the
// keep-out margin and the geometry it assumes for the servicer's arm, tool,
// base and the target (SPEC §3). Defaults: the flight table's rows
// (fsw/config/flight_keys.hpp, clearance_keep_out_m ...). The geometry
// contract is written once in fsw/gnc/README.md ("Clearance monitor").

#include <array>
#include <cstddef>
#include <cstdint>

#include "fsw/config/flight_keys.hpp"
#include "fsw/model/config.hpp"

namespace syncarm::gnc {

/// Two arm links, 1-based.
struct LinkPair {
  std::uint8_t a = 0;
  std::uint8_t b = 0;
};

/// Most self pairs the contract may allow.
inline constexpr std::size_t kMaxAllowedSelfPairs = 4;

/// The monitor's geometry and margin, SI (m). Every shape is a solid:
/// cylinders (arm links, tool, target body) and boxes (base, panels).
struct ClearanceGeometry {
  /// Keep-out margin: a clearance below it is a violation.
  double keepOut = config::defaultSi(config::FlightKey::kClearanceKeepOut);
  /// Arm link i: a cylinder of this radius from joint i to joint i+1 (the
  /// last link: to the EE tip).
  double linkRadius = config::defaultSi(config::FlightKey::kLinkRadius);
  /// Tool: a cylinder on the last link, axis x_EE, ending at the EE tip.
  double toolRadius = config::defaultSi(config::FlightKey::kToolRadius);
  double toolLength = config::defaultSi(config::FlightKey::kToolLength);
  /// Servicer base: a box centred on the base CoM, axes B, these full sides.
  double baseX = config::defaultSi(config::FlightKey::kBaseSizeX);
  double baseY = config::defaultSi(config::FlightKey::kBaseSizeY);
  double baseZ = config::defaultSi(config::FlightKey::kBaseSizeZ);
  /// Target body: a cylinder, axis z_T, centred on the target CoM.
  double targetRadius = config::defaultSi(config::FlightKey::kTargetRadius);
  double targetHeight = config::defaultSi(config::FlightKey::kTargetHeight);
  /// Solar panels: boxes x_T in [-w/2, w/2], |y_T| in [inner, outer],
  /// z_T in [-t/2, t/2].
  double panelWidth = config::defaultSi(config::FlightKey::kPanelWidth);
  double panelInner = config::defaultSi(config::FlightKey::kPanelInner);
  double panelOuter = config::defaultSi(config::FlightKey::kPanelOuter);
  double panelThickness = config::defaultSi(config::FlightKey::kPanelThickness);
  /// Self pairs left out because their solids meet by construction (MoveIt's
  /// "disabled collisions"). The SPEC arm's elbow: link 5 starts 0.2 m from
  /// link 3's end, so the two 0.06 m cylinders overlap whenever joint 4
  /// folds link 4 back within 37 deg of link 3 (0.2 sin 37 = 0.12 m), Eq.
  /// 15's tent (30 deg) included. A property of the arm, not of a mission.
  std::array<LinkPair, kMaxAllowedSelfPairs> allowedSelf{{{3, 5}}};
  std::size_t allowedSelfCount = 1;
};

/// Most arm links the monitor takes (the model's capacity).
inline constexpr int kMaxClearanceLinks = model::kMaxJoints;

/// What a pair's second member is. The first member is always an arm part:
/// link 1..n, or the tool (index n + 1).
enum class Obstacle : std::uint8_t {
  kLink,         ///< another arm part (self-collision)
  kBase,         ///< the servicer base box
  kTargetBody,   ///< the target body cylinder
  kPanelPlus,    ///< the +y_T solar panel
  kPanelMinus,   ///< the -y_T solar panel
};

/// Most pairs: each arm part (links and the tool) against the 3 target
/// shapes and the base, and every unordered pair of arm parts.
inline constexpr std::size_t kMaxClearancePairs =
    static_cast<std::size_t>(kMaxClearanceLinks + 1) * 4 +
    static_cast<std::size_t>(kMaxClearanceLinks + 1) * kMaxClearanceLinks / 2;

}  // namespace syncarm::gnc
