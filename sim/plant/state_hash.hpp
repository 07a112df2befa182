#pragma once
// The trajectory hash every layer must reproduce (in-process runner, executive
// mission, DDS SIL): FNV-1a over the bytes of the plant state's doubles, in a
// fixed order. One definition, so the layers cannot drift apart.

#include <cstddef>
#include <cstdint>

#include "fsw/core/fnv1a.hpp"
#include "sim/plant/plant.hpp"

namespace syncarm::sim {

/// FNV-1a offset basis: the hash of an episode before its first step.
inline constexpr std::uint64_t kStateHashSeed = core::kFnvBasis;

/// Folds n doubles' bytes, in memory order, into h (FNV-1a, fsw/core/fnv1a.hpp).
inline void hashDoubles(std::uint64_t& h, const double* v, int n) {
  h = core::fnv1a(h, v, static_cast<std::size_t>(n) * sizeof(double));
}

/// Folds a plant state into h: r0, q0 (x y z w), qm, u, target q (x y z w), target w.
inline void hashState(std::uint64_t& h, const PlantState& s) {
  hashDoubles(h, s.q.r0.data(), 3);
  hashDoubles(h, s.q.q0.coeffs().data(), 4);
  hashDoubles(h, s.q.qm.data(), static_cast<int>(s.q.qm.size()));
  hashDoubles(h, s.u.data(), static_cast<int>(s.u.size()));
  hashDoubles(h, s.target.q.coeffs().data(), 4);
  hashDoubles(h, s.target.w.data(), 3);
}

}  // namespace syncarm::sim
