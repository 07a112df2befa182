#pragma once
// CRC-32C (Castagnoli, reflected polynomial 0x82F63B78, init and final XOR
// 0xFFFFFFFF), as in RFC 3720 §B.4 and iSCSI. Check value: crc32c("123456789")
// = 0xE3069283. Used for the policy image and for every upload chunk.

#include <cstddef>
#include <cstdint>

namespace syncarm::nn {

/// CRC-32C of `size` bytes at `data` (may be null when size is 0). Pure,
/// reentrant, no allocation. To continue a running CRC pass the previous
/// result as `crc` (start: 0).
[[nodiscard]] std::uint32_t crc32c(const std::uint8_t* data, std::size_t size,
                                   std::uint32_t crc = 0) noexcept;

}  // namespace syncarm::nn
