#pragma once
// Compile-time sizes of the table service (STYLE §5).

#include <cstddef>
#include <cstdint>

#include "fsw/nn/policy_image.hpp"

namespace syncarm::tables {

/// Active + standby.
inline constexpr std::size_t kSlotCount = 2;
/// Largest upload chunk (bytes of image data in one telecommand).
inline constexpr std::size_t kMaxChunkSize = 4096;
/// Longest persistence path, with its terminating NUL and a ".tmp" suffix.
inline constexpr std::size_t kPathCapacity = 256;
/// Events per status reported in full before throttling; after that one in
/// kEventThrottlePeriod (the counters always count).
inline constexpr std::uint32_t kEventThrottleBurst = 8;
inline constexpr std::uint32_t kEventThrottlePeriod = 1024;

static_assert(kSlotCount == 2, "the swap logic assumes exactly active + standby");
static_assert(kMaxChunkSize <= nn::kMaxImageSize);

}  // namespace syncarm::tables
