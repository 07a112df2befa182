#include "fsw/tables/table_service.hpp"

namespace syncarm::tables {

TableStatus fromImageStatus(nn::ImageStatus s) noexcept {
  switch (s) {
    case nn::ImageStatus::kOk:
      return TableStatus::kOk;
    case nn::ImageStatus::kTruncated:
      return TableStatus::kImageTruncated;
    case nn::ImageStatus::kBadMagic:
      return TableStatus::kImageBadMagic;
    case nn::ImageStatus::kBadFormatVersion:
      return TableStatus::kImageBadFormatVersion;
    case nn::ImageStatus::kBadHeader:
      return TableStatus::kImageBadHeader;
    case nn::ImageStatus::kSizeMismatch:
      return TableStatus::kImageSizeMismatch;
    case nn::ImageStatus::kBadCrc:
      return TableStatus::kImageBadCrc;
    case nn::ImageStatus::kUnknownKey:
      return TableStatus::kImageUnknownKey;
    case nn::ImageStatus::kBadSignature:
      return TableStatus::kImageBadSignature;
    case nn::ImageStatus::kBadDims:
      return TableStatus::kImageBadDims;
    case nn::ImageStatus::kWrongShape:
      return TableStatus::kImageWrongShape;
    case nn::ImageStatus::kBadActivation:
      return TableStatus::kImageBadActivation;
    case nn::ImageStatus::kBadActionScale:
      return TableStatus::kImageBadActionScale;
    case nn::ImageStatus::kBadValue:
      return TableStatus::kImageBadValue;
    case nn::ImageStatus::kBadVersion:
      return TableStatus::kImageBadVersion;
  }
  return TableStatus::kImageBadHeader;
}

const char* toString(TableStatus s) noexcept {
  static constexpr const char* kNames[] = {"ok",
                                           "not-configured",
                                           "swap-pending",
                                           "bad-upload-size",
                                           "no-upload",
                                           "chunk-bad-length",
                                           "chunk-past-end",
                                           "chunk-overlap",
                                           "chunk-out-of-order",
                                           "chunk-bad-crc",
                                           "incomplete",
                                           "older-version",
                                           "no-previous",
                                           "no-image",
                                           "store-error",
                                           "image-truncated",
                                           "image-bad-magic",
                                           "image-bad-format-version",
                                           "image-bad-header",
                                           "image-size-mismatch",
                                           "image-bad-crc",
                                           "image-unknown-key",
                                           "image-bad-signature",
                                           "image-bad-dims",
                                           "image-wrong-shape",
                                           "image-bad-activation",
                                           "image-bad-action-scale",
                                           "image-bad-value",
                                           "image-bad-version"};
  static_assert(sizeof(kNames) / sizeof(kNames[0]) ==
                static_cast<std::size_t>(TableStatus::kCount_));
  const auto i = static_cast<std::size_t>(s);
  return i < static_cast<std::size_t>(TableStatus::kCount_) ? kNames[i] : "unknown";
}

}  // namespace syncarm::tables
