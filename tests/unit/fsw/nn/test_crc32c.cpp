// CRC-32C against the published check value and the RFC 3720 §B.4 vectors,
// and against a bit-at-a-time reference on random data.
#include "fsw/nn/crc32c.hpp"

#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

namespace {

using syncarm::nn::crc32c;

// Bitwise CRC-32C straight from the definition (no table).
std::uint32_t bitwise(const std::vector<std::uint8_t>& d) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::uint8_t b : d) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0x82F63B78u & (0u - (c & 1u)));
  }
  return ~c;
}

TEST(Crc32c, CheckValue) {
  const std::array<std::uint8_t, 9> s = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc32c(s.data(), s.size()), 0xE3069283u);
}

TEST(Crc32c, Rfc3720Vectors) {
  std::array<std::uint8_t, 32> b{};
  EXPECT_EQ(crc32c(b.data(), b.size()), 0x8A9136AAu);
  b.fill(0xFF);
  EXPECT_EQ(crc32c(b.data(), b.size()), 0x62A8AB43u);
  for (int i = 0; i < 32; ++i) b[i] = static_cast<std::uint8_t>(i);
  EXPECT_EQ(crc32c(b.data(), b.size()), 0x46DD794Eu);
  for (int i = 0; i < 32; ++i) b[i] = static_cast<std::uint8_t>(31 - i);
  EXPECT_EQ(crc32c(b.data(), b.size()), 0x113FDB5Cu);
}

TEST(Crc32c, MatchesBitwiseReferenceAndChains) {
  std::mt19937 rng(7);
  for (int n : {0, 1, 3, 64, 1000, 4097}) {
    std::vector<std::uint8_t> d(n);
    for (auto& x : d) x = static_cast<std::uint8_t>(rng());
    EXPECT_EQ(crc32c(d.data(), d.size()), bitwise(d)) << n;
    const std::size_t half = d.size() / 2;
    EXPECT_EQ(crc32c(d.data() + half, d.size() - half, crc32c(d.data(), half)), bitwise(d)) << n;
  }
}

}  // namespace
