// The bits of det_math (issue 16): FNV-1a 64 hashes of the outputs for a
// fixed seeded set of 10^5 arguments per function, against constants taken
// once on x86-64. The same binary must pass under qemu-aarch64 and
// `qemu-x86_64 -cpu Nehalem` (no FMA, no AVX): that is the claim of
// fsw/core/det_math.hpp. The arguments come from det_math_cases.hpp, which
// uses only IEEE arithmetic and exact library calls, so they are the same
// bits everywhere. Cheap (well under a second natively).
#include <gtest/gtest.h>

#include <bit>
#include <cinttypes>
#include <cstdint>
#include <cstdio>

#include "fsw/core/det_math.hpp"
#include "fsw/core/fnv1a.hpp"
#include "tests/unit/fsw/core/det_math_cases.hpp"

namespace syncarm::det::test {
namespace {

constexpr int kArgs = 100'000;

/// FNV-1a 64 over the 8 bytes of each double's bits, least significant first.
class Fnv1a {
 public:
  void add(double v) { m_h = core::fnv1aLe(m_h, std::bit_cast<std::uint64_t>(v), 8); }
  std::uint64_t value() const { return m_h; }

 private:
  std::uint64_t m_h = core::kFnvBasis;
};

template <class Gen, class F>
std::uint64_t hashUnary(std::uint64_t seed, Gen gen, F f) {
  SplitMix g(seed);
  Fnv1a h;
  for (int i = 0; i < kArgs; ++i) h.add(f(gen(g)));
  return h.value();
}

void expectHash(const char* name, std::uint64_t got, std::uint64_t want) {
  std::printf("%s: 0x%016" PRIX64 "ULL\n", name, got);
  EXPECT_EQ(got, want) << name << " bits differ from x86-64's: 0x" << std::hex << got;
}

TEST(DetMathGolden, Sin) {
  expectHash("sin", hashUnary(0x901D5, trigArgument, [](double x) { return det::sin(x); }),
             0x2AF1D1941FAD52D7ULL);
}

TEST(DetMathGolden, Cos) {
  expectHash("cos", hashUnary(0x901DC, trigArgument, [](double x) { return det::cos(x); }),
             0xA1729CDCB8F663B3ULL);
}

TEST(DetMathGolden, SinCos) {
  SplitMix g(0x901D5C);
  Fnv1a h;
  for (int i = 0; i < kArgs; ++i) {
    double s = 0.0;
    double c = 0.0;
    det::sincos(trigArgument(g), s, c);
    h.add(s);
    h.add(c);
  }
  expectHash("sincos", h.value(), 0xF79AA11AF0AE415EULL);
}

TEST(DetMathGolden, Atan) {
  expectHash("atan", hashUnary(0x901DA, atanArgument, [](double x) { return det::atan(x); }),
             0xD459670B8500A213ULL);
}

TEST(DetMathGolden, Atan2) {
  SplitMix g(0x901DA2);
  Fnv1a h;
  for (int i = 0; i < kArgs; ++i) {
    double y = 0.0;
    double x = 0.0;
    atan2Point(g, y, x);
    h.add(det::atan2(y, x));
  }
  expectHash("atan2", h.value(), 0xCBE6C869A8CF337CULL);
}

TEST(DetMathGolden, Log) {
  expectHash("log", hashUnary(0x901D1, logArgument, [](double x) { return det::log(x); }),
             0xC034A0F86D7946D2ULL);
}

}  // namespace
}  // namespace syncarm::det::test
