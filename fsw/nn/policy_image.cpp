#include "fsw/nn/policy_image.hpp"

#include <sodium.h>

#include <bit>
#include <cmath>
#include <cstring>

#include "fsw/nn/crc32c.hpp"

namespace syncarm::nn {
namespace {

bool allZero(const std::uint8_t* p, std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    if (p[i] != 0) return false;
  }
  return true;
}

// Magic, format version, header size and total size: enough to know where
// the trailer is. Shared by parseLayout and verifyImage.
ImageStatus checkPrefix(const std::uint8_t* image, std::size_t size) noexcept {
  if (image == nullptr || size < kHeaderSize + kTrailerSize) return ImageStatus::kTruncated;
  if (std::memcmp(image + off::kMagic, kImageMagic.data(), kImageMagic.size()) != 0) {
    return ImageStatus::kBadMagic;
  }
  if (readU16(image + off::kFormatVersion) != kImageFormatVersion) {
    return ImageStatus::kBadFormatVersion;
  }
  if (readU16(image + off::kHeaderSize) != kHeaderSize) return ImageStatus::kBadHeader;
  const std::uint32_t total = readU32(image + off::kTotalSize);
  if (total > size) return ImageStatus::kTruncated;
  if (total != size || total > kMaxImageSize) return ImageStatus::kSizeMismatch;
  return ImageStatus::kOk;
}

// Model id: printable ASCII, NUL-padded, at least one character.
bool modelIdValid(const std::uint8_t* id) noexcept {
  std::size_t n = 0;
  while (n < kModelIdSize && id[n] != 0) {
    if (id[n] < 0x20 || id[n] > 0x7E) return false;
    ++n;
  }
  return n > 0 && allZero(id + n, kModelIdSize - n);
}

ImageStatus decodeDims(const std::uint8_t* image, ImageLayout& l) noexcept {
  l.layerCount = image[off::kLayerCount];
  l.meanCount = image[off::kMeanCount];
  if (l.layerCount == 0 || l.layerCount > kMaxLayers) return ImageStatus::kBadDims;
  for (std::size_t i = 0; i <= kMaxLayers; ++i) {
    l.dims[i] = readU16(image + off::kDims + 2 * i);
    const bool used = i <= l.layerCount;
    if (used && (l.dims[i] == 0 || l.dims[i] > kMaxWidth)) return ImageStatus::kBadDims;
    if (!used && l.dims[i] != 0) return ImageStatus::kBadDims;
  }
  std::size_t params = 0;
  for (std::size_t i = 0; i < l.layerCount; ++i) {
    params += std::size_t{l.dims[i]} * l.dims[i + 1] + l.dims[i + 1];
  }
  if (params > kMaxParams) return ImageStatus::kBadDims;
  l.paramCount = static_cast<std::uint32_t>(params);
  // The engine's panel-padded store must hold it too (last layer: mean rows only).
  std::size_t packed = 0;
  for (std::size_t i = 0; i < l.layerCount; ++i) {
    const std::size_t rows = i + 1 == l.layerCount ? kActionDim : l.dims[i + 1];
    packed += (std::size_t{l.dims[i]} + 1) * paddedOut(rows);
  }
  if (packed > kMaxPackedParams) return ImageStatus::kBadDims;
  if (l.dims[0] != kObsDim || l.dims[l.layerCount] < kActionDim || l.meanCount != kActionDim) {
    return ImageStatus::kWrongShape;
  }
  return ImageStatus::kOk;
}

ImageStatus decodeActivations(const std::uint8_t* image, ImageLayout& l) noexcept {
  for (std::size_t i = 0; i < kMaxLayers; ++i) {
    const std::uint8_t code = image[off::kActivations + i];
    if (i >= l.layerCount) {
      if (code != 0) return ImageStatus::kBadActivation;
      continue;
    }
    if (code > static_cast<std::uint8_t>(Activation::kTanh)) return ImageStatus::kBadActivation;
    l.activations[i] = static_cast<Activation>(code);
  }
  if (image[off::kActivations + kMaxLayers] != 0) return ImageStatus::kBadActivation;
  return ImageStatus::kOk;
}

// Every payload float finite and within kMaxParamMagnitude; observation
// scales non-zero.
ImageStatus checkPayload(const std::uint8_t* image, const ImageLayout& l) noexcept {
  const std::uint8_t* p = image + kHeaderSize;
  const std::size_t n = 2 * std::size_t{l.dims[0]} + l.paramCount;
  for (std::size_t i = 0; i < n; ++i) {
    const float v = readF32(p + 4 * i);
    if (!std::isfinite(v) || std::fabs(v) > kMaxParamMagnitude) return ImageStatus::kBadValue;
    if (i >= l.dims[0] && i < 2 * std::size_t{l.dims[0]} && v == 0.0f)
      return ImageStatus::kBadValue;
  }
  return ImageStatus::kOk;
}

ImageStatus decodeHeader(const std::uint8_t* image, ImageLayout& l) noexcept {
  if (image[off::kReserved0] != 0 || image[off::kReserved0 + 1] != 0 ||
      !allZero(image + off::kReserved1, kHeaderSize - off::kReserved1) ||
      !modelIdValid(image + off::kModelId)) {
    return ImageStatus::kBadHeader;
  }
  l.totalSize = readU32(image + off::kTotalSize);
  l.imageVersion = readU32(image + off::kImageVersion);
  std::memcpy(l.modelId.data(), image + off::kModelId, kModelIdSize);
  l.modelId[kModelIdSize] = '\0';
  std::memcpy(l.keyId.data(), image + off::kKeyId, kKeyIdSize);
  if (l.imageVersion == 0) return ImageStatus::kBadVersion;
  if (const ImageStatus s = decodeDims(image, l); s != ImageStatus::kOk) return s;
  if (const ImageStatus s = decodeActivations(image, l); s != ImageStatus::kOk) return s;
  l.actionScale = readF32(image + off::kActionScale);
  if (!std::isfinite(l.actionScale) || l.actionScale <= 0.0f || l.actionScale > kMaxActionScale) {
    return ImageStatus::kBadActionScale;
  }
  return ImageStatus::kOk;
}

}  // namespace

std::uint16_t readU16(const std::uint8_t* p) noexcept {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

std::uint32_t readU32(const std::uint8_t* p) noexcept {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) |
         (std::uint32_t{p[3]} << 24);
}

float readF32(const std::uint8_t* p) noexcept {
  return std::bit_cast<float>(readU32(p));
}

std::size_t imageSizeFor(const ImageLayout& l) noexcept {
  return kHeaderSize + 4 * (2 * std::size_t{l.dims[0]} + l.paramCount) + kTrailerSize;
}

std::array<std::uint8_t, kKeyIdSize> keyIdOf(
    const std::array<std::uint8_t, kPublicKeySize>& pk) noexcept {
  std::array<std::uint8_t, kKeyIdSize> id{};
  std::memcpy(id.data(), pk.data(), kKeyIdSize);
  return id;
}

ImageStatus parseLayout(const std::uint8_t* image, std::size_t size, ImageLayout& layout) noexcept {
  layout = ImageLayout{};
  if (const ImageStatus s = checkPrefix(image, size); s != ImageStatus::kOk) return s;
  ImageLayout l{};
  if (const ImageStatus s = decodeHeader(image, l); s != ImageStatus::kOk) return s;
  if (imageSizeFor(l) != l.totalSize) return ImageStatus::kSizeMismatch;
  if (const ImageStatus s = checkPayload(image, l); s != ImageStatus::kOk) return s;
  layout = l;
  return ImageStatus::kOk;
}

ImageStatus verifyImage(const std::uint8_t* image, std::size_t size, const TrustedKeys& keys,
                        ImageLayout& layout) noexcept {
  layout = ImageLayout{};
  if (const ImageStatus s = checkPrefix(image, size); s != ImageStatus::kOk) return s;
  const std::size_t crcAt = size - kTrailerSize;
  if (crc32c(image, crcAt) != readU32(image + crcAt)) return ImageStatus::kBadCrc;
  const std::array<std::uint8_t, kPublicKeySize>* key = nullptr;
  for (std::size_t i = 0; i < keys.count && i < TrustedKeys::kCapacity; ++i) {
    if (std::memcmp(keys.keys[i].data(), image + off::kKeyId, kKeyIdSize) == 0) key = &keys.keys[i];
  }
  if (key == nullptr) return ImageStatus::kUnknownKey;
  const std::size_t sigAt = size - kSignatureSize;
  if (crypto_sign_verify_detached(image + sigAt, image, sigAt, key->data()) != 0) {
    return ImageStatus::kBadSignature;
  }
  return parseLayout(image, size, layout);
}

const char* toString(ImageStatus s) noexcept {
  switch (s) {
    case ImageStatus::kOk:
      return "ok";
    case ImageStatus::kTruncated:
      return "truncated";
    case ImageStatus::kBadMagic:
      return "bad-magic";
    case ImageStatus::kBadFormatVersion:
      return "bad-format-version";
    case ImageStatus::kBadHeader:
      return "bad-header";
    case ImageStatus::kSizeMismatch:
      return "size-mismatch";
    case ImageStatus::kBadCrc:
      return "bad-crc";
    case ImageStatus::kUnknownKey:
      return "unknown-key";
    case ImageStatus::kBadSignature:
      return "bad-signature";
    case ImageStatus::kBadDims:
      return "bad-dims";
    case ImageStatus::kWrongShape:
      return "wrong-shape";
    case ImageStatus::kBadActivation:
      return "bad-activation";
    case ImageStatus::kBadActionScale:
      return "bad-action-scale";
    case ImageStatus::kBadValue:
      return "bad-value";
    case ImageStatus::kBadVersion:
      return "bad-version";
  }
  return "unknown";
}

}  // namespace syncarm::nn
