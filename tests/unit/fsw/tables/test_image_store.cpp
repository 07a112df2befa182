// Persistence by write-temp + fsync + rename: round trip, replacement,
// missing file, oversize file, unusable paths.
#include "fsw/tables/image_store.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using syncarm::tables::ImageStore;
using syncarm::tables::StoreStatus;

class Store : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/syncarm_store_XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    m_dir = tmpl;
    m_path = (m_dir / "img").string();
    ASSERT_TRUE(m_store.configure(m_path.c_str()));
  }
  void TearDown() override { std::filesystem::remove_all(m_dir); }
  std::filesystem::path m_dir;
  std::string m_path;
  ImageStore m_store;
};

TEST_F(Store, RoundTripAndReplace) {
  std::vector<std::uint8_t> a(5000), b(300), got(6000);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = static_cast<std::uint8_t>(i * 7);
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>(i * 3 + 1);
  ASSERT_EQ(m_store.save(a.data(), a.size()), StoreStatus::kOk);
  std::size_t n = 0;
  ASSERT_EQ(m_store.load(got.data(), got.size(), n), StoreStatus::kOk);
  EXPECT_EQ(std::vector<std::uint8_t>(got.begin(), got.begin() + n), a);
  ASSERT_EQ(m_store.save(b.data(), b.size()), StoreStatus::kOk);
  ASSERT_EQ(m_store.load(got.data(), got.size(), n), StoreStatus::kOk);
  EXPECT_EQ(std::vector<std::uint8_t>(got.begin(), got.begin() + n), b);
  EXPECT_FALSE(std::filesystem::exists(m_path + ".tmp"));
}

TEST_F(Store, MissingTooLargeAndBadPaths) {
  std::vector<std::uint8_t> buf(100);
  std::size_t n = 1;
  EXPECT_EQ(m_store.load(buf.data(), buf.size(), n), StoreStatus::kMissing);
  EXPECT_EQ(n, 0u);
  std::vector<std::uint8_t> big(101, 1);
  ASSERT_EQ(m_store.save(big.data(), big.size()), StoreStatus::kOk);
  EXPECT_EQ(m_store.load(buf.data(), buf.size(), n), StoreStatus::kTooLarge);
  ImageStore unset;
  EXPECT_EQ(unset.save(big.data(), big.size()), StoreStatus::kNoPath);
  EXPECT_FALSE(unset.configure(std::string(300, 'a').c_str()));
  ImageStore nowhere;
  ASSERT_TRUE(nowhere.configure((m_dir / "no" / "such" / "img").string().c_str()));
  EXPECT_EQ(nowhere.save(big.data(), big.size()), StoreStatus::kIoError);
  EXPECT_NE(nowhere.lastErrno(), 0);
}

}  // namespace
