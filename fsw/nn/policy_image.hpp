#pragma once
// The policy image (SPEC §9): a little-endian binary carrying the frozen
// guidance network. Byte-by-byte layout: docs/icd/policy-image.md.
//
//   [0, 128)             header (magic, versions, dims, activations, scale)
//   [128, 128 + 4 P)     payload, P float32: obs offsets, obs scales, then per
//                        layer W (out x in, row-major) and b (out)
//   [.., +4)             CRC-32C of every byte before it
//   [.., +64)            Ed25519 signature of every byte before it
//
// Pure functions: no allocation, no I/O, no events (the table service turns
// a rejecting status into an event).

#include <array>
#include <cstddef>
#include <cstdint>

#include "fsw/nn/nn_config.hpp"

namespace syncarm::nn {

inline constexpr std::array<std::uint8_t, 8> kImageMagic = {'S', 'Y', 'N', 'C', 'P', 'I', 'M', 'G'};
inline constexpr std::uint16_t kImageFormatVersion = 1;
inline constexpr std::size_t kHeaderSize = 128;
inline constexpr std::size_t kCrcSize = 4;
inline constexpr std::size_t kSignatureSize = 64;
inline constexpr std::size_t kTrailerSize = kCrcSize + kSignatureSize;
inline constexpr std::size_t kPublicKeySize = 32;
inline constexpr std::size_t kKeyIdSize = 8;
inline constexpr std::size_t kModelIdSize = 32;
/// Largest magnitude of any payload float (observation offsets and scales,
/// weights, biases). The trainer's std floor of 1e-3 (policy/train/nets.py)
/// caps an observation scale at 1e3; the shipped images' largest value is
/// 200.03 (docs/icd/policy-image.md § Values). A signed image beyond it is
/// refused (kBadValue): a good signature does not make an absurd network safe.
inline constexpr float kMaxParamMagnitude = 1.0e4f;
/// Largest image the flight side accepts (capacity-bound header + payload + trailer).
inline constexpr std::size_t kMaxImageSize =
    kHeaderSize + 4 * (2 * kMaxWidth + kMaxParams) + kTrailerSize;

/// Header field offsets (bytes from the image start), see the ICD.
namespace off {
inline constexpr std::size_t kMagic = 0;
inline constexpr std::size_t kFormatVersion = 8;
inline constexpr std::size_t kHeaderSize = 10;
inline constexpr std::size_t kTotalSize = 12;
inline constexpr std::size_t kModelId = 16;
inline constexpr std::size_t kImageVersion = 48;
inline constexpr std::size_t kKeyId = 52;
inline constexpr std::size_t kLayerCount = 60;
inline constexpr std::size_t kMeanCount = 61;
inline constexpr std::size_t kReserved0 = 62;
inline constexpr std::size_t kDims = 64;         // 8 x u16
inline constexpr std::size_t kActivations = 80;  // 8 x u8
inline constexpr std::size_t kActionScale = 88;
inline constexpr std::size_t kReserved1 = 92;  // 36 bytes, zero
}  // namespace off

/// Per-layer activation codes as stored in the image.
enum class Activation : std::uint8_t { kIdentity = 0, kTanh = 1 };

/// Why an image was rejected; one value per reason (STYLE §8).
enum class [[nodiscard]] ImageStatus : std::uint8_t{
    kOk = 0,
    kTruncated,         ///< fewer bytes than a header + trailer, or than total_size says
    kBadMagic,          ///< first 8 bytes are not "SYNCPIMG"
    kBadFormatVersion,  ///< format version is not kImageFormatVersion
    kBadHeader,         ///< header_size, reserved bytes or model id malformed
    kSizeMismatch,      ///< total_size, buffer length and dims disagree
    kBadCrc,            ///< CRC-32C mismatch
    kUnknownKey,        ///< key id names no trusted key
    kBadSignature,      ///< Ed25519 signature does not verify with the trusted key
    kBadDims,           ///< layer count or a dim is zero or over capacity
    kWrongShape,        ///< not 32 inputs, fewer than 7 outputs, or mean count != 7
    kBadActivation,     ///< unknown activation code, or one set for an unused layer
    kBadActionScale,    ///< action scale not finite, <= 0 or above 3 deg/s
    kBadValue,          ///< a parameter non-finite or above kMaxParamMagnitude, or a zero obs scale
    kBadVersion,        ///< image version 0
};

/// Short stable name of a status, for events and ground printouts.
const char* toString(ImageStatus s) noexcept;

/// Ed25519 public keys the FSW trusts, set at init (never from the uplink).
struct TrustedKeys {
  static constexpr std::size_t kCapacity = 4;
  std::array<std::array<std::uint8_t, kPublicKeySize>, kCapacity> keys{};
  std::size_t count = 0;
};

/// The header, decoded and checked (valid only after kOk).
struct ImageLayout {
  std::uint32_t totalSize = 0;
  std::uint32_t imageVersion = 0;
  std::array<char, kModelIdSize + 1> modelId{};
  std::array<std::uint8_t, kKeyIdSize> keyId{};
  std::uint8_t layerCount = 0;
  std::uint8_t meanCount = 0;
  std::array<std::uint16_t, kMaxLayers + 1> dims{};  ///< dims[0] in, dims[l+1] layer l out
  std::array<Activation, kMaxLayers> activations{};
  float actionScale = 0.0f;      ///< rad/s per unit of clipped mean
  std::uint32_t paramCount = 0;  ///< floats of W and b, all layers
};

/// Structure only: magic, format version, header fields, dims, shape,
/// activations, action scale, sizes and every float of the payload. Does not
/// check the CRC or the signature. Fills `layout` on kOk, zeroes it otherwise.
ImageStatus parseLayout(const std::uint8_t* image, std::size_t size, ImageLayout& layout) noexcept;

/// Full acceptance check of an image: structure prefix (magic, version,
/// sizes), CRC-32C, key id, Ed25519 signature, then parseLayout. Needs
/// sodium_init() to have run (TableService::configure does it).
ImageStatus verifyImage(const std::uint8_t* image, std::size_t size, const TrustedKeys& keys,
                        ImageLayout& layout) noexcept;

/// Image size implied by a header's dims (0 when the dims overflow capacity).
std::size_t imageSizeFor(const ImageLayout& layout) noexcept;

/// First 8 bytes of a public key: how an image names the key that signed it.
std::array<std::uint8_t, kKeyIdSize> keyIdOf(
    const std::array<std::uint8_t, kPublicKeySize>& pk) noexcept;

/// Little-endian field readers (byte-wise, so any host and any alignment).
std::uint16_t readU16(const std::uint8_t* p) noexcept;
std::uint32_t readU32(const std::uint8_t* p) noexcept;
float readF32(const std::uint8_t* p) noexcept;

}  // namespace syncarm::nn
