// Bad values inside a well-signed image (issue 15 item 6): NaN, +Inf, -Inf
// and magnitudes above nn::kMaxParamMagnitude in each part of the payload
// (observation offsets, observation scales, weights and biases of the first
// and the last layer) are refused by the acceptance check (kBadValue) and,
// through the table service, at commit (image-bad-value, event
// kCommitRejected, the active policy untouched). The bound itself is
// accepted, and so are the shipped images. Every image is re-signed with the
// trusted key after the edit: the signature is good, the values are not.
#include <gtest/gtest.h>
#include <sodium.h>

#include <cmath>
#include <limits>

#include "fsw/nn/policy_image.hpp"
#include "tests/unit/fsw/tables/table_fixture.hpp"

namespace {

using namespace syncarm;
using nn::ImageStatus;
using tables::EventId;
using tables::TableStatus;
using test::Bytes;

/// Float index in the payload of the small image (32-4-7), with its name.
struct Where {
  const char* name;
  std::size_t index;
};
// Payload: offsets [0, 32), scales [32, 64), W0 (4 x 32), b0 (4), W1 (7 x 4), b1 (7).
constexpr Where kWhere[] = {
    {"obs offset 0", 0},     {"obs scale 5", 32 + 5},     {"W0[0][0]", 64},
    {"b0[3]", 64 + 128 + 3}, {"W1[6][3]", 64 + 132 + 27}, {"b1[6]", 64 + 132 + 28 + 6},
};

constexpr float kInf = std::numeric_limits<float>::infinity();
const float kBad[] = {std::nanf(""),
                      kInf,
                      -kInf,
                      std::nextafter(nn::kMaxParamMagnitude, kInf),
                      -std::nextafter(nn::kMaxParamMagnitude, kInf),
                      1e30f,
                      std::numeric_limits<float>::max()};

class ImageValues : public test::TableFixture {
 protected:
  void SetUp() override {
    ASSERT_GE(sodium_init(), 0);
    TableFixture::SetUp();
    activate(test::signedImage(test::smallSpec(1, 10)));
    m_before = activeAction();
  }
  /// The version-11 image with payload float `index` set to `v`, re-signed.
  static Bytes withValue(std::size_t index, float v) {
    Bytes img = test::signedImage(test::smallSpec(2, 11));
    image::putF32(img, nn::kHeaderSize + 4 * index, v);
    image::signImage(img, test::testKey());
    return img;
  }
  static ImageStatus verify(const Bytes& img) {
    nn::ImageLayout l;
    return nn::verifyImage(img.data(), img.size(), test::trustedKeys(), l);
  }
  test::Action m_before{};
};

TEST_F(ImageValues, EachBadValueInEachPartIsRefusedAtVerify) {
  for (const Where& w : kWhere) {
    for (const float v : kBad) {
      EXPECT_EQ(verify(withValue(w.index, v)), ImageStatus::kBadValue) << w.name << " = " << v;
    }
  }
}

TEST_F(ImageValues, EachBadValueIsRefusedAtCommitWithAnEventAndChangesNothing) {
  for (const Where& w : kWhere) {
    for (const float v : kBad) {
      const std::uint32_t rejectedBefore = m_svc->count(TableStatus::kImageBadValue);
      EXPECT_EQ(uploadAndCommit(withValue(w.index, v)), TableStatus::kImageBadValue)
          << w.name << " = " << v;
      EXPECT_EQ(m_events.last().id, EventId::kCommitRejected);
      EXPECT_EQ(m_events.last().arg0, static_cast<std::uint32_t>(TableStatus::kImageBadValue));
      EXPECT_EQ(m_svc->count(TableStatus::kImageBadValue), rejectedBefore + 1);
      m_svc->onGuidanceRelease();
      EXPECT_EQ(m_svc->activeVersion(), 10u);
      EXPECT_TRUE(sameBits(activeAction(), m_before));
    }
  }
}

TEST_F(ImageValues, TheBoundItselfIsAccepted) {
  for (const Where& w : kWhere) {
    for (const float v : {nn::kMaxParamMagnitude, -nn::kMaxParamMagnitude}) {
      EXPECT_EQ(verify(withValue(w.index, v)), ImageStatus::kOk) << w.name << " = " << v;
    }
  }
}

TEST_F(ImageValues, TheShippedImagesAreWithinTheBound) {
  for (const char* name : {"ppo-s1.img", "ppo-bc-s1.img"}) {
    const Bytes img = image::readFile(std::string(SYNCARM_IMAGES_DIR "/") + name);
    EXPECT_EQ(verify(img), ImageStatus::kOk) << name;
  }
}

}  // namespace
