#pragma once
// FNV-1a 64 (Fowler, Noll, Vo; IETF draft-eastlake-fnv), the one definition:
// the trajectory hash of every layer (sim/plant/state_hash.hpp), the
// campaign digest (sim/mc), the SIL telemetry hash and the bit tests. A
// digest of "same bits", not of integrity (the image signature is that, fsw/nn).

#include <cstddef>
#include <cstdint>

namespace syncarm::core {

/// FNV-1a 64 offset basis: the hash of no bytes.
inline constexpr std::uint64_t kFnvBasis = 0xCBF29CE484222325ULL;
/// FNV-1a 64 prime, 2^40 + 2^8 + 0xB3.
inline constexpr std::uint64_t kFnvPrime = 0x100000001B3ULL;

/// h folded with the n bytes at p, in memory order: h = (h xor byte) x prime
/// per byte. Any thread, no allocation.
inline std::uint64_t fnv1a(std::uint64_t h, const void* p, std::size_t n) noexcept {
  const auto* b = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * kFnvPrime;
  return h;
}

/// h folded with the low `bytes` (0..8) bytes of w, least significant first:
/// the same digest on every host, whatever its byte order. Any thread.
constexpr std::uint64_t fnv1aLe(std::uint64_t h, std::uint64_t w, int bytes) noexcept {
  for (int i = 0; i < bytes; ++i) h = (h ^ ((w >> (8 * i)) & 0xFFU)) * kFnvPrime;
  return h;
}

}  // namespace syncarm::core
