#pragma once
// Trusted public keys from files (SPEC §9): the flight side of the key file
// format the ground tool writes (toolchain/cli/image: one line of hex, 64
// digits for an Ed25519 public key; trailing spaces / CR ignored, later
// lines ignored). Init time: POSIX read into a stack buffer, no heap, no
// exceptions, every byte checked.

#include <array>
#include <cstdint>

#include "fsw/exec/event_sink.hpp"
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

/// A key pair committed to this repository (tests/data/keys): its secret half
/// is public, so a signature by it proves nothing (docs/key-custody.md).
struct CommittedTestKey {
  const char* name;  ///< the file's stem in tests/data/keys
  std::array<std::uint8_t, kPublicKeySize> publicKey;
};
/// The public halves, byte for byte as in tests/data/keys/*.pub (the unit
/// test reads the files and compares): the one definition of "a test key".
inline constexpr std::array<CommittedTestKey, 2> kCommittedTestKeys = {{
    {"policy_test", {0x49, 0x1e, 0xbc, 0x4d, 0x62, 0x76, 0x25, 0x0c, 0xb6, 0x0e, 0x64,
                     0x79, 0x4b, 0x09, 0xa0, 0x25, 0xef, 0x12, 0x9b, 0x5d, 0x3c, 0x34,
                     0x4d, 0xbe, 0x78, 0x76, 0x0c, 0x62, 0xcc, 0x40, 0x88, 0xce}},
    {"untrusted_test", {0x0c, 0x08, 0x26, 0xee, 0x3a, 0x52, 0x7a, 0x90, 0xaf, 0x73, 0xd5,
                        0x0a, 0x48, 0xdf, 0x5f, 0x87, 0x48, 0xa1, 0xf1, 0xdf, 0x5d, 0xe3,
                        0x66, 0x30, 0x7a, 0x9b, 0xd6, 0x86, 0x49, 0x10, 0x1e, 0x5f}},
}};

/// The committed test key `key` is (an element of kCommittedTestKeys), or
/// nullptr when it is none of them.
const CommittedTestKey* findCommittedTestKey(
    const std::array<std::uint8_t, kPublicKeySize>& key) noexcept;

/// The key id of `key` (keyIdOf: what an image names) as 16 lowercase hex
/// digits and a NUL, e.g. "491ebc4d6276250c".
std::array<char, 2 * kKeyIdSize + 1> keyIdHex(
    const std::array<std::uint8_t, kPublicKeySize>& key) noexcept;

/// Event (range kNn): a trusted key is a committed test key (WARNING_HI).
/// a0 = index of the key in the trusted set, a1 = index in kCommittedTestKeys.
inline constexpr exec::EventId kTestKeyTrusted = exec::event_range::kNn + 0x01;

}  // namespace syncarm::nn
