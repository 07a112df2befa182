#pragma once
// Compile-time capacities of the flight NN engine (STYLE §5). Every image
// dimension is checked against these before anything is copied.

#include <cstddef>
#include <cstdint>

#include "fsw/config/flight_keys.hpp"

namespace syncarm::nn {

/// Observation length the guidance expects (SPEC §6): qm, qmdot, r~, DCM~, v~, w~.
inline constexpr std::size_t kObsDim = 32;
/// Mean outputs the engine computes: one desired rate per joint (SPEC §6).
inline constexpr std::size_t kActionDim = 7;
/// Most linear layers an image may declare (default network: 4).
inline constexpr std::size_t kMaxLayers = 7;
/// Widest layer (inputs or outputs) an image may declare.
inline constexpr std::size_t kMaxWidth = 512;
/// Panel width, in floats, of the engine's packed weight layout for wide
/// layers: 5 AVX-512, 10 AVX2 or 20 NEON accumulators, enough independent
/// add chains to cover the latency (64 measured 12% slower with AVX2, when
/// the kernel still fused), and 300 outputs pad to 320 only.
inline constexpr std::size_t kPanelWide = 80;
/// Panel width for narrow layers (out <= kPanelNarrow), e.g. the 7-output head.
inline constexpr std::size_t kPanelNarrow = 16;
/// Most float parameters an image may carry (weights + biases, 1 MiB).
inline constexpr std::size_t kMaxParams = 262144;
/// Most floats of the engine's packed (panel-padded) parameter store.
inline constexpr std::size_t kMaxPackedParams = 294912;
/// Largest activation vector after padding to whole wide panels.
inline constexpr std::size_t kMaxWidthPadded =
    (kMaxWidth + kPanelWide - 1) / kPanelWide * kPanelWide;

/// Joint-rate command limit (SPEC §3): 3 deg/s in rad/s, the bound of the
/// flight table's joint_rate_cmd_max_deg_s row. An image's action scale may
/// not exceed it.
inline constexpr float kMaxActionScale =
    static_cast<float>(config::maxSi(config::FlightKey::kJointRateCmdMax));

/// Panel width the engine uses for a layer computing `out` rows.
constexpr std::size_t panelFor(std::size_t out) noexcept {
  return out <= kPanelNarrow ? kPanelNarrow : kPanelWide;
}
/// `out` rounded up to whole panels.
constexpr std::size_t paddedOut(std::size_t out) noexcept {
  return (out + panelFor(out) - 1) / panelFor(out) * panelFor(out);
}

static_assert(kObsDim <= kMaxWidth && kActionDim <= kMaxWidth);
static_assert(kPanelWide % kPanelNarrow == 0);
static_assert(kMaxPackedParams >= kMaxParams);

}  // namespace syncarm::nn
