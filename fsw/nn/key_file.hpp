#pragma once
// Trusted public keys from files (SPEC §9): the flight side of the key file
// format the ground tool writes (toolchain/cli/image: one line of hex, 64
// digits for an Ed25519 public key; trailing spaces / CR ignored, later
// lines ignored). Init time: POSIX read into a stack buffer, no heap, no
// exceptions, every byte checked.

#include <array>
#include <cstdint>

#include "fsw/nn/policy_image.hpp"

namespace syncarm::nn {

/// Why a key file was refused; one value per reason (STYLE §8).
enum class [[nodiscard]] KeyFileStatus : std::uint8_t{
    kOk = 0,
    kBadArgument,  ///< null or empty path
    kCannotOpen,   ///< the file does not open
    kReadError,    ///< read() failed
    kBadLength,    ///< the first line is not exactly 2 x kPublicKeySize hex digits
    kBadHex,       ///< a character of the first line is not a hex digit
};

/// Short stable name of a status, e.g. "bad-length". Never null.
const char* toString(KeyFileStatus s) noexcept;

/// Reads the public key at `path` into `key`. `key` is zeroed first and on
/// any failure. Returns every KeyFileStatus. Any thread; init time.
KeyFileStatus readPublicKeyFile(const char* path,
                                std::array<std::uint8_t, kPublicKeySize>& key) noexcept;

}  // namespace syncarm::nn
