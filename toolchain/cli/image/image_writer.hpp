#pragma once
// Ground side of the policy image (SPEC §9): build, sign and read images and
// keys. May allocate and throws std::runtime_error on bad input (STYLE §7:
// caught at main). The flight side only reads images: fsw/nn/policy_image.hpp.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "fsw/nn/policy_image.hpp"

namespace syncarm::image {

/// Everything an image carries, in training-side units and layouts.
struct PolicySpec {
  std::string modelId;                      ///< printable ASCII, 1..32 chars
  std::uint32_t imageVersion = 1;           ///< >= 1, increasing per upload
  std::vector<std::uint16_t> dims;          ///< dims[0] inputs, dims[l+1] layer l outputs
  std::vector<nn::Activation> activations;  ///< one per layer
  float actionScale = 0.0f;                 ///< rad/s (<= 3 deg/s)
  std::vector<float> obsOffset, obsScale;   ///< x = (obs - offset) * scale, dims[0] each
  std::vector<float> params;                ///< per layer: W (out x in row-major), then b
};

struct KeyPair {
  std::array<std::uint8_t, nn::kPublicKeySize> publicKey{};
  std::array<std::uint8_t, 64> secretKey{};  ///< libsodium layout: seed || public key
};

/// Number of floats `params` must hold for these dims.
std::size_t paramCountFor(const std::vector<std::uint16_t>& dims);

/// Unsigned image: key id and signature zero, CRC valid. Throws on a spec
/// whose sizes disagree (the flight checks are not repeated here on purpose:
/// the tool must be able to build bad images for tests).
std::vector<std::uint8_t> packImage(const PolicySpec& spec);

/// Recomputes the CRC (after an edit of the bytes before it).
void updateCrc(std::vector<std::uint8_t>& image);

/// Writes the key id, recomputes the CRC, then the Ed25519 signature.
void signImage(std::vector<std::uint8_t>& image, const KeyPair& key);

/// A fresh Ed25519 key pair (libsodium; calls sodium_init).
KeyPair generateKeyPair();

/// Key files: one line of lowercase hex (public 64 chars, secret 128 chars).
void writeKeyPair(const KeyPair& key, const std::filesystem::path& secretPath,
                  const std::filesystem::path& publicPath);
KeyPair readSecretKey(const std::filesystem::path& path);
/// The flight's reader (nn::readPublicKeyFile) with its status as an exception.
std::array<std::uint8_t, nn::kPublicKeySize> readPublicKey(const std::filesystem::path& path);

/// The neutral weights file: JSON manifest + raw little-endian float32 blob
/// (format in docs/icd/policy-image.md §Weights manifest).
PolicySpec readManifest(const std::filesystem::path& manifest);

std::vector<std::uint8_t> readFile(const std::filesystem::path& path);
void writeFile(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes);
std::string toHex(const std::uint8_t* data, std::size_t size);

/// Little-endian writers used by the packer (exposed for tests that forge headers).
void putU16(std::vector<std::uint8_t>& b, std::size_t at, std::uint16_t v);
void putU32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v);
void putF32(std::vector<std::uint8_t>& b, std::size_t at, float v);

}  // namespace syncarm::image
