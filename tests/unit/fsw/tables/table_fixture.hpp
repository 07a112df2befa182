#pragma once
// Shared fixture of the table-service tests: a configured service in a
// fresh temporary folder, upload helpers, and the fixed observation whose
// action must stay bit-identical through every rejection.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <vector>

#include "fsw/nn/crc32c.hpp"
#include "fsw/tables/table_service.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace syncarm::test {

using tables::TableStatus;
using Bytes = std::vector<std::uint8_t>;
using Action = std::array<float, nn::kActionDim>;

class TableFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/syncarm_tables_XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    m_dir = tmpl;
    m_path = (m_dir / "policy.img").string();
    m_svc = makeService();
    std::mt19937 rng(77);
    m_obs = randomObservation(rng);
  }
  void TearDown() override { std::filesystem::remove_all(m_dir); }

  std::unique_ptr<tables::TableService> makeService() {
    auto svc = std::make_unique<tables::TableService>();
    tables::TableService::Config cfg;
    cfg.keys = trustedKeys();
    cfg.persistPath = m_path.c_str();
    cfg.events = &m_events;
    EXPECT_EQ(svc->configure(cfg), TableStatus::kOk);
    return svc;
  }

  // Whole image in chunks of `chunk` bytes; first non-ok status, or kOk.
  TableStatus upload(const Bytes& img, std::size_t chunk = 1000) {
    if (TableStatus s = m_svc->beginUpload(static_cast<std::uint32_t>(img.size()));
        s != TableStatus::kOk) {
      return s;
    }
    for (std::size_t at = 0; at < img.size(); at += chunk) {
      const std::size_t n = std::min(chunk, img.size() - at);
      const TableStatus s = sendChunk(img, at, n);
      if (s != TableStatus::kOk) return s;
    }
    return TableStatus::kOk;
  }
  TableStatus sendChunk(const Bytes& img, std::size_t at, std::size_t n) {
    return m_svc->writeChunk(static_cast<std::uint32_t>(at), img.data() + at,
                             static_cast<std::uint32_t>(n), nn::crc32c(img.data() + at, n));
  }
  TableStatus uploadAndCommit(const Bytes& img) {
    const TableStatus s = upload(img);
    return s != TableStatus::kOk ? s : m_svc->commit();
  }
  // Makes `img` active (commit + release); asserts it worked.
  void activate(const Bytes& img) {
    ASSERT_EQ(uploadAndCommit(img), TableStatus::kOk);
    m_svc->onGuidanceRelease();
  }
  // The active policy's action on the fixed observation.
  Action activeAction() {
    Action a{};
    const nn::MlpModel* m = m_svc->activeModel();
    EXPECT_NE(m, nullptr);
    if (m != nullptr) {
      EXPECT_EQ(nn::evaluate(*m, m_data, m_obs, a), nn::EvalStatus::kOk);
    }
    return a;
  }
  static bool sameBits(const Action& a, const Action& b) {
    return std::memcmp(a.data(), b.data(), sizeof(a)) == 0;
  }

  std::filesystem::path m_dir;
  std::string m_path;
  tables::CountingEventSink m_events;
  std::unique_ptr<tables::TableService> m_svc;
  nn::MlpData m_data;
  std::array<float, nn::kObsDim> m_obs{};
};

}  // namespace syncarm::test
