// The image acceptance check: a good image passes with its header decoded;
// each kind of bad image is rejected with its own status. Bad images are
// forged by editing a good one and re-signing it with the trusted key, so
// the check under test is the one that must catch it.
#include "fsw/nn/policy_image.hpp"

#include <gtest/gtest.h>
#include <sodium.h>

#include <cmath>
#include <functional>
#include <limits>

#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace {

using namespace syncarm;
using nn::ImageStatus;
using Bytes = std::vector<std::uint8_t>;

class PolicyImage : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_GE(sodium_init(), 0);
    m_good = test::signedImage(test::smallSpec(11, 5));
  }
  ImageStatus check(const Bytes& img) const {
    nn::ImageLayout l;
    return nn::verifyImage(img.data(), img.size(), m_keys, l);
  }
  // Edit, then fix key id, CRC and signature with the trusted key.
  Bytes forged(const std::function<void(Bytes&)>& edit) const {
    Bytes img = m_good;
    edit(img);
    image::signImage(img, test::testKey());
    return img;
  }
  std::size_t payloadAt(std::size_t floatIndex) const { return nn::kHeaderSize + 4 * floatIndex; }

  nn::TrustedKeys m_keys = test::trustedKeys();
  Bytes m_good;
};

TEST_F(PolicyImage, GoodImageDecodes) {
  nn::ImageLayout l;
  ASSERT_EQ(nn::verifyImage(m_good.data(), m_good.size(), m_keys, l), ImageStatus::kOk);
  EXPECT_EQ(l.totalSize, m_good.size());
  EXPECT_EQ(m_good.size(), 128u + 4u * (64 + 32 * 4 + 4 + 4 * 7 + 7) + 68u);
  EXPECT_EQ(l.imageVersion, 5u);
  EXPECT_STREQ(l.modelId.data(), "test-11");
  EXPECT_EQ(l.layerCount, 2);
  EXPECT_EQ(l.dims[0], 32);
  EXPECT_EQ(l.dims[1], 4);
  EXPECT_EQ(l.dims[2], 7);
  EXPECT_EQ(l.activations[0], nn::Activation::kTanh);
  EXPECT_EQ(l.activations[1], nn::Activation::kIdentity);
  EXPECT_EQ(l.actionScale, nn::kMaxActionScale);
  EXPECT_EQ(l.keyId, nn::keyIdOf(test::testKey().publicKey));
}

TEST_F(PolicyImage, EveryTruncationIsTruncated) {
  for (std::size_t n = 0; n < m_good.size(); ++n) {
    const Bytes img(m_good.begin(), m_good.begin() + static_cast<std::ptrdiff_t>(n));
    ASSERT_EQ(check(img), ImageStatus::kTruncated) << n;
  }
}

TEST_F(PolicyImage, TrailingBytesAreASizeMismatch) {
  Bytes img = m_good;
  img.push_back(0);
  EXPECT_EQ(check(img), ImageStatus::kSizeMismatch);
}

TEST_F(PolicyImage, WrongMagic) {
  EXPECT_EQ(check(forged([](Bytes& b) { b[0] = 'X'; })), ImageStatus::kBadMagic);
}

TEST_F(PolicyImage, WrongFormatVersion) {
  EXPECT_EQ(check(forged([](Bytes& b) { image::putU16(b, nn::off::kFormatVersion, 2); })),
            ImageStatus::kBadFormatVersion);
}

TEST_F(PolicyImage, MalformedHeader) {
  EXPECT_EQ(check(forged([](Bytes& b) { image::putU16(b, nn::off::kHeaderSize, 64); })),
            ImageStatus::kBadHeader);
  EXPECT_EQ(check(forged([](Bytes& b) { b[nn::off::kReserved1 + 3] = 1; })),
            ImageStatus::kBadHeader);
  EXPECT_EQ(check(forged([](Bytes& b) { b[nn::off::kReserved0] = 1; })), ImageStatus::kBadHeader);
  EXPECT_EQ(check(forged([](Bytes& b) { b[nn::off::kModelId] = 0x07; })), ImageStatus::kBadHeader);
  EXPECT_EQ(check(forged([](Bytes& b) { b[nn::off::kModelId] = 0; })), ImageStatus::kBadHeader);
}

TEST_F(PolicyImage, WrongDims) {
  EXPECT_EQ(check(forged([](Bytes& b) { b[nn::off::kLayerCount] = 0; })), ImageStatus::kBadDims);
  EXPECT_EQ(check(forged([](Bytes& b) { b[nn::off::kLayerCount] = 8; })), ImageStatus::kBadDims);
  EXPECT_EQ(check(forged([](Bytes& b) { image::putU16(b, nn::off::kDims + 2, 0); })),
            ImageStatus::kBadDims);
  EXPECT_EQ(check(forged([](Bytes& b) { image::putU16(b, nn::off::kDims + 2, 513); })),
            ImageStatus::kBadDims);
  EXPECT_EQ(check(forged([](Bytes& b) { image::putU16(b, nn::off::kDims + 6, 3); })),
            ImageStatus::kBadDims);  // a dim beyond the layer count
  // 32-512-512-7: within every width, over the parameter capacity.
  EXPECT_EQ(check(forged([](Bytes& b) {
              b[nn::off::kLayerCount] = 3;
              image::putU16(b, nn::off::kDims + 2, 512);
              image::putU16(b, nn::off::kDims + 4, 512);
              image::putU16(b, nn::off::kDims + 6, 7);
              b[nn::off::kActivations + 2] = 0;
            })),
            ImageStatus::kBadDims);
  // Dims that are valid but describe more weights than the image carries.
  EXPECT_EQ(check(forged([](Bytes& b) { image::putU16(b, nn::off::kDims + 2, 5); })),
            ImageStatus::kSizeMismatch);
}

TEST_F(PolicyImage, WrongShape) {
  const Bytes in31 = test::signedImage(test::randomSpec({31, 4, 7}, 3));
  EXPECT_EQ(check(in31), ImageStatus::kWrongShape);
  const Bytes out6 = test::signedImage(test::randomSpec({32, 4, 6}, 3));
  EXPECT_EQ(check(out6), ImageStatus::kWrongShape);
  EXPECT_EQ(check(test::signedImage(test::randomSpec({32, 4, 14}, 3))), ImageStatus::kOk);
  EXPECT_EQ(check(forged([](Bytes& b) { b[nn::off::kMeanCount] = 6; })), ImageStatus::kWrongShape);
}

TEST_F(PolicyImage, BadActivation) {
  EXPECT_EQ(check(forged([](Bytes& b) { b[nn::off::kActivations] = 2; })),
            ImageStatus::kBadActivation);
  EXPECT_EQ(check(forged([](Bytes& b) { b[nn::off::kActivations + 2] = 1; })),
            ImageStatus::kBadActivation);  // on a layer that does not exist
}

TEST_F(PolicyImage, BadActionScale) {
  for (float s : {0.0f, -0.01f, std::nanf(""), std::numeric_limits<float>::infinity(),
                  nn::kMaxActionScale * 1.001f}) {
    EXPECT_EQ(check(forged([s](Bytes& b) { image::putF32(b, nn::off::kActionScale, s); })),
              ImageStatus::kBadActionScale)
        << s;
  }
}

TEST_F(PolicyImage, NonFiniteParameterOrZeroScale) {
  const std::size_t lastBias = 64 + 32 * 4 + 4 + 4 * 7 + 6;
  EXPECT_EQ(check(forged([&](Bytes& b) { image::putF32(b, payloadAt(100), std::nanf("")); })),
            ImageStatus::kBadValue);
  EXPECT_EQ(check(forged([&](Bytes& b) {
              image::putF32(b, payloadAt(lastBias), std::numeric_limits<float>::infinity());
            })),
            ImageStatus::kBadValue);
  EXPECT_EQ(check(forged([&](Bytes& b) { image::putF32(b, payloadAt(40), 0.0f); })),
            ImageStatus::kBadValue);  // an observation scale
}

TEST_F(PolicyImage, ImageVersionZero) {
  EXPECT_EQ(check(forged([](Bytes& b) { image::putU32(b, nn::off::kImageVersion, 0); })),
            ImageStatus::kBadVersion);
}

TEST_F(PolicyImage, BadCrc) {
  Bytes img = m_good;
  img[nn::kHeaderSize + 10] ^= 0x40;  // payload edited, CRC not updated
  EXPECT_EQ(check(img), ImageStatus::kBadCrc);
}

TEST_F(PolicyImage, BadSignature) {
  Bytes img = m_good;
  img.back() ^= 0x01;
  EXPECT_EQ(check(img), ImageStatus::kBadSignature);
  // Signed by an untrusted key but claiming the trusted key's id.
  Bytes imposter = test::signedImage(test::smallSpec(11, 5), test::untrustedKey());
  std::copy_n(test::testKey().publicKey.begin(), nn::kKeyIdSize,
              imposter.begin() + nn::off::kKeyId);
  image::updateCrc(imposter);
  EXPECT_EQ(check(imposter), ImageStatus::kBadSignature);
}

TEST_F(PolicyImage, UnknownKey) {
  EXPECT_EQ(check(test::signedImage(test::smallSpec(11, 5), test::untrustedKey())),
            ImageStatus::kUnknownKey);
  EXPECT_EQ(check(image::packImage(test::smallSpec(11, 5))), ImageStatus::kUnknownKey);  // unsigned
  nn::ImageLayout l;
  EXPECT_EQ(nn::verifyImage(m_good.data(), m_good.size(), nn::TrustedKeys{}, l),
            ImageStatus::kUnknownKey);
}

TEST_F(PolicyImage, StatusNamesAreDistinct) {
  for (int a = 0; a <= static_cast<int>(ImageStatus::kBadVersion); ++a) {
    for (int b = a + 1; b <= static_cast<int>(ImageStatus::kBadVersion); ++b) {
      EXPECT_STRNE(nn::toString(static_cast<ImageStatus>(a)),
                   nn::toString(static_cast<ImageStatus>(b)));
    }
  }
}

}  // namespace
