// Every single-byte corruption of a small signed image (each position, each
// of the 255 wrong values) is rejected, and with the status the image
// region predicts: the header prefix fields by their own checks, the
// signature by Ed25519, everything else by the CRC.
#include <gtest/gtest.h>
#include <sodium.h>

#include "fsw/nn/policy_image.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace {

using namespace syncarm;
using nn::ImageStatus;

// What a corruption at `pos` must give, from the layout alone.
ImageStatus expectedFor(std::size_t pos, const std::vector<std::uint8_t>& bad, std::size_t size) {
  if (pos < nn::off::kFormatVersion) return ImageStatus::kBadMagic;
  if (pos < nn::off::kHeaderSize) return ImageStatus::kBadFormatVersion;
  if (pos < nn::off::kTotalSize) return ImageStatus::kBadHeader;
  if (pos < nn::off::kModelId) {
    return nn::readU32(bad.data() + nn::off::kTotalSize) > size ? ImageStatus::kTruncated
                                                                : ImageStatus::kSizeMismatch;
  }
  if (pos >= size - nn::kSignatureSize) return ImageStatus::kBadSignature;
  return ImageStatus::kBadCrc;
}

TEST(ImageCorruption, EverySingleByteCorruptionIsRejected) {
  ASSERT_GE(sodium_init(), 0);
  const nn::TrustedKeys keys = test::trustedKeys();
  const std::vector<std::uint8_t> good = test::signedImage(test::smallSpec(21));
  nn::ImageLayout l;
  ASSERT_EQ(nn::verifyImage(good.data(), good.size(), keys, l), ImageStatus::kOk);
  std::vector<std::uint8_t> bad = good;
  std::size_t cases = 0;
  for (std::size_t pos = 0; pos < good.size(); ++pos) {
    for (unsigned mask = 1; mask < 256; ++mask) {
      bad[pos] = static_cast<std::uint8_t>(good[pos] ^ mask);
      const ImageStatus s = nn::verifyImage(bad.data(), bad.size(), keys, l);
      ASSERT_EQ(s, expectedFor(pos, bad, bad.size()))
          << "byte " << pos << " ^ " << mask << " gave " << nn::toString(s);
      ++cases;
    }
    bad[pos] = good[pos];
  }
  EXPECT_EQ(cases, good.size() * 255);
  EXPECT_EQ(good.size(), 1120u);
}

}  // namespace
