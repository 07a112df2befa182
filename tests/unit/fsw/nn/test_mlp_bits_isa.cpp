// The kernel compiled by the test itself for each x86-64 ISA level
// (mlp_isa_copies.hpp) meets the golden hashes of test_nn_mlp_bits, whatever
// clone the loader would pick; and the old flags (-ffp-contract=fast with
// FMA) do not: the hash tells a fused build apart.
//
// A copy runs on this CPU when it has the copy's features. Otherwise the
// test runs itself again under an emulator that has them, if one is
// installed (qemu-x86_64 -cpu Haswell: AVX2 and FMA). Otherwise it reports
// "[cpu] not run: needs <feature>" and skips: a fact of the hardware, which
// toolchain/test_summary.py lists per label without failing the run. QEMU's
// TCG has no AVX-512, so the v4 copy runs only on a CPU that has it.
#include <gtest/gtest.h>
#include <sodium.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/unit/fsw/nn/mlp_bits_cases.hpp"
#include "tests/unit/fsw/nn/mlp_isa_copies.hpp"

namespace {

using namespace syncarm;
using Forward = const float* (*)(const nn::MlpModel&, float*, float*) noexcept;

// The case's hash through one copy: normalization as nn::evaluate does it.
std::uint64_t caseHash(const test::bits::Case& c, Forward forward) {
  const auto model = test::bits::loadSpec(test::bits::caseSpec(c));
  if (model == nullptr) return 0;
  nn::MlpData data;
  std::uint64_t hash = test::bits::kFnvBasis;
  for (int n = 0; n < test::bits::kObservations; ++n) {
    const auto obs = test::bits::caseObservation(c, n);
    for (std::size_t i = 0; i < nn::kObsDim; ++i) {
      data.a[i] = (obs[i] - model->obsOffset[i]) * model->obsScale[i];
    }
    hash = test::bits::fnv1a(hash, forward(*model, data.a.data(), data.b.data()), nn::kActionDim);
  }
  return hash;
}

// QEMU's Haswell less the system features its TCG lacks (it warns of each on
// stderr otherwise): AVX2, FMA, no AVX-512. The haswell preset uses the same.
constexpr const char* kHaswell = "Haswell-noTSX,-pcid,-x2apic,-tsc-deadline,-invpcid";

// What a copy's -march needs of the CPU, and an emulated CPU that has it.
struct Isa {
  const char* feature;       // the one reported when missing ("avx2", "avx512f")
  bool (*present)();         // this CPU has every feature the copy may use
  const char* emulatorCpu;   // a qemu-x86_64 -cpu model that has them, or nullptr
};
const Isa kV3{"avx2", [] { return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"); },
              kHaswell};
const Isa kV4{"avx512f", [] { return kV3.present() && __builtin_cpu_supports("avx512f"); }, nullptr};

constexpr const char* kEmulator = "/usr/bin/qemu-x86_64";  // Debian's qemu-user
constexpr const char* kEmulatedEnv = "SYNCARM_ISA_EMULATED";

// Runs the current test again in this binary under qemu-x86_64 -cpu MODEL;
// true when it ran there and passed (not skipped).
testing::AssertionResult passesEmulated(const char* model) {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  std::array<char, 4096> self{};
  const ssize_t n = readlink("/proc/self/exe", self.data(), self.size() - 1);
  if (n <= 0) return testing::AssertionFailure() << "readlink /proc/self/exe failed";
  const std::string cmd = std::string(kEmulatedEnv) + "=1 " + kEmulator + " -cpu " + model + " '" +
                          self.data() + "' --gtest_filter=" + info->test_suite_name() + "." +
                          info->name() + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return testing::AssertionFailure() << "cannot start: " << cmd;
  std::string out;
  std::array<char, 512> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe) != nullptr) out += buf.data();
  const int rc = pclose(pipe);
  const bool passed = rc == 0 && out.find("[  PASSED  ] 1 test") != std::string::npos &&
                      out.find("[  SKIPPED ]") == std::string::npos;
  if (!passed) return testing::AssertionFailure() << cmd << " (status " << rc << "):\n" << out;
  std::printf("ran under %s -cpu %s: passed\n", kEmulator, model);
  return testing::AssertionSuccess();
}

// Where a copy's bits are checked: here; under the emulator (done, in a child
// process, by the time this returns); or nowhere, reported as not run.
enum class Where { kHere, kEmulated, kNotRun };
Where whereToCheck(const Isa& isa) {
  if (isa.present()) return Where::kHere;
  if (isa.emulatorCpu != nullptr && std::getenv(kEmulatedEnv) == nullptr &&
      access(kEmulator, X_OK) == 0) {
    EXPECT_TRUE(passesEmulated(isa.emulatorCpu));
    return Where::kEmulated;
  }
  std::printf("[cpu] not run: needs %s\n", isa.feature);
  return Where::kNotRun;
}

void expectGolden(const char* isa, Forward forward) {
  for (const test::bits::Case& c : test::bits::cases()) {
    EXPECT_EQ(caseHash(c, forward), c.golden) << isa << " " << c.name;
  }
}

class MlpBitsIsa : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_GE(sodium_init(), 0); }
};

TEST_F(MlpBitsIsa, BaselineMeetsTheGolden) {
  expectGolden("x86-64", test::bits::forwardX8664);  // every x86-64 CPU has SSE2
}

TEST_F(MlpBitsIsa, V3MeetsTheGolden) {
  const Where where = whereToCheck(kV3);
  if (where == Where::kNotRun) GTEST_SKIP() << "needs " << kV3.feature;
  if (where == Where::kHere) expectGolden("x86-64-v3", test::bits::forwardV3);
}

TEST_F(MlpBitsIsa, V4MeetsTheGolden) {
  const Where where = whereToCheck(kV4);
  if (where == Where::kNotRun) GTEST_SKIP() << "needs " << kV4.feature;
  if (where == Where::kHere) expectGolden("x86-64-v4", test::bits::forwardV4);
}

TEST_F(MlpBitsIsa, TheFusedBuildDoesNot) {
  const Where where = whereToCheck(kV3);
  if (where == Where::kNotRun) GTEST_SKIP() << "needs " << kV3.feature;
  if (where != Where::kHere) return;
  for (const test::bits::Case& c : test::bits::cases()) {
    EXPECT_NE(caseHash(c, test::bits::forwardV3Fused), c.golden) << c.name;
  }
}

}  // namespace
