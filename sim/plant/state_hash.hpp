#pragma once
// The trajectory hash every layer must reproduce (in-process runner, executive
// mission, DDS SIL): FNV-1a over the bytes of the plant state's doubles, in a
// fixed order. One definition, so the layers cannot drift apart.

#include <cstdint>
#include <cstring>

#include "sim/plant/plant.hpp"

namespace syncarm::sim {

/// FNV-1a offset basis: the hash of an episode before its first step.
inline constexpr std::uint64_t kStateHashSeed = 0xCBF29CE484222325ULL;

/// Folds n doubles' bytes into h (FNV-1a, prime 0x100000001B3).
inline void hashDoubles(std::uint64_t& h, const double* v, int n) {
  for (int i = 0; i < n; ++i) {
    unsigned char b[sizeof(double)];
    std::memcpy(b, &v[i], sizeof(double));
    for (unsigned char c : b) {
      h ^= c;
      h *= 0x100000001B3ULL;
    }
  }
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
