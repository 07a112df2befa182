// Public key files on the flight side (fsw/nn/key_file.hpp): the shipped test
// key reads to the same bytes as the ground tool's writer produced, every
// refusal has its status, and reading allocates nothing.
#include "fsw/nn/key_file.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/alloc_counter.hpp"
#include "toolchain/cli/image/image_writer.hpp"
#include "tests/support/test_names.hpp"

namespace {

namespace nn = syncarm::nn;
using nn::KeyFileStatus;
using Key = std::array<std::uint8_t, nn::kPublicKeySize>;

constexpr const char* kTestKey = "tests/data/keys/policy_test.pub";  // source root

std::string write(const char* name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(KeyFile, ReadsTheShippedKeyLikeTheGroundTool) {
  Key k{};
  ASSERT_EQ(nn::readPublicKeyFile(kTestKey, k), KeyFileStatus::kOk);
  EXPECT_EQ(k, syncarm::image::readPublicKey(kTestKey));
  EXPECT_NE(k, Key{});
}

TEST(KeyFile, AcceptsUpperCaseTrailingSpacesCrAndLaterLines) {
  const std::string hex(64, 'A');
  Key k{};
  ASSERT_EQ(nn::readPublicKeyFile(write("key_a.pub", hex + "  \r\nsecond line\n").c_str(), k),
            KeyFileStatus::kOk);
  EXPECT_EQ(k[0], 0xAA);
  EXPECT_EQ(k[31], 0xAA);
  ASSERT_EQ(nn::readPublicKeyFile(write("key_b.pub", hex).c_str(), k), KeyFileStatus::kOk);
}

TEST(KeyFile, EveryRefusalHasItsStatusAndZeroesTheKey) {
  struct Case {
    const char* what;
    std::string text;
    KeyFileStatus status;
  };
  const Case cases[] = {
      {"empty", "", KeyFileStatus::kBadLength},
      {"short", std::string(62, '0') + "\n", KeyFileStatus::kBadLength},
      {"long", std::string(66, '0') + "\n", KeyFileStatus::kBadLength},
      {"very long", std::string(4096, '0'), KeyFileStatus::kBadLength},
      {"secret key", std::string(128, '0') + "\n", KeyFileStatus::kBadLength},
      {"leading space", syncarm::test::prefixed(" ", std::string(63, '0') + "\n"), KeyFileStatus::kBadHex},
      {"not hex", std::string(63, '0') + "g\n", KeyFileStatus::kBadHex},
      {"tab inside", std::string(32, '0') + "\t" + std::string(31, '0'), KeyFileStatus::kBadHex},
  };
  for (const Case& c : cases) {
    Key k{};
    k.fill(0x5A);
    EXPECT_EQ(nn::readPublicKeyFile(write("key_bad.pub", c.text).c_str(), k), c.status) << c.what;
    EXPECT_EQ(k, Key{}) << c.what;
  }
  Key k{};
  EXPECT_EQ(nn::readPublicKeyFile(nullptr, k), KeyFileStatus::kBadArgument);
  EXPECT_EQ(nn::readPublicKeyFile("", k), KeyFileStatus::kBadArgument);
  EXPECT_EQ(nn::readPublicKeyFile("/nonexistent/key.pub", k), KeyFileStatus::kCannotOpen);
  EXPECT_EQ(nn::readPublicKeyFile(::testing::TempDir().c_str(), k), KeyFileStatus::kReadError);
  std::remove((::testing::TempDir() + "key_bad.pub").c_str());
}

TEST(KeyFile, ReadingAllocatesNothing) {
  ASSERT_TRUE(syncarm::test::allocCounterIsLive());
  Key k{};
  const syncarm::test::AllocationScope scope;
  EXPECT_EQ(nn::readPublicKeyFile(kTestKey, k), KeyFileStatus::kOk);
  EXPECT_EQ(scope.count(), 0u);
}

TEST(CommittedTestKeys, AreExactlyThePublicKeysInTestsDataKeys) {
  // The one definition in code against the files themselves: each *.pub of
  // tests/data/keys is listed, under its stem, with its bytes.
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator("tests/data/keys")) {
    if (e.path().extension() != ".pub") continue;
    ++files;
    Key k{};
    ASSERT_EQ(nn::readPublicKeyFile(e.path().c_str(), k), KeyFileStatus::kOk) << e.path();
    const nn::CommittedTestKey* t = nn::findCommittedTestKey(k);
    ASSERT_NE(t, nullptr) << e.path() << " is not in kCommittedTestKeys";
    EXPECT_EQ(e.path().stem().string(), t->name);
  }
  EXPECT_EQ(files, nn::kCommittedTestKeys.size());
}

TEST(CommittedTestKeys, AFreshKeyIsNoneOfThemAndIsNamedByItsKeyId) {
  const syncarm::image::KeyPair fresh = syncarm::image::generateKeyPair();
  EXPECT_EQ(nn::findCommittedTestKey(fresh.publicKey), nullptr);
  Key k{};
  ASSERT_EQ(nn::readPublicKeyFile(kTestKey, k), KeyFileStatus::kOk);
  // The first 16 hex digits of the file: the key id an image names (keyIdOf).
  std::ifstream f(kTestKey);
  std::string hex;
  f >> hex;
  EXPECT_EQ(std::string(nn::keyIdHex(k).data()), hex.substr(0, 16));
}

TEST(KeyFile, StatusNamesAreDistinct) {
  EXPECT_STREQ(nn::toString(KeyFileStatus::kBadLength), "bad-length");
  EXPECT_STREQ(nn::toString(KeyFileStatus::kBadHex), "bad-hex");
  EXPECT_STREQ(nn::toString(static_cast<KeyFileStatus>(99)), "unknown");
}

}  // namespace
