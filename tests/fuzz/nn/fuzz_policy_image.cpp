// libFuzzer target: the policy-image parser. Any input must give a status,
// never a crash or sanitizer report. Three paths per input:
//   1. parseLayout (structure only) and, when it accepts, loadModel + one
//      evaluation: every structurally valid image must pack and run;
//   2. verifyImage as uploaded (the fuzzer rarely passes the CRC);
//   3. verifyImage after fixing the CRC, so the key and signature checks
//      see mutated headers too.
#include <sodium.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "fsw/nn/crc32c.hpp"
#include "fsw/nn/mlp.hpp"
#include "fsw/nn/policy_image.hpp"
#include "tests/unit/fsw/nn/policy_fixtures.hpp"

namespace {

syncarm::nn::TrustedKeys g_keys;
syncarm::nn::MlpModel g_model;  // static storage, as in flight
syncarm::nn::MlpData g_data;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (sodium_init() < 0) std::abort();
  g_keys = syncarm::test::trustedKeys();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace syncarm::nn;
  ImageLayout layout;
  if (parseLayout(data, size, layout) == ImageStatus::kOk) {
    loadModel(data, layout, g_model);
    std::array<float, kObsDim> obs{};
    std::array<float, kActionDim> action{};
    const EvalStatus s = evaluate(g_model, g_data, obs, action);
    for (float a : action) {
      if (!(std::fabs(a) <= layout.actionScale)) std::abort();  // never beyond the limit
    }
    if (s != EvalStatus::kOk && s != EvalStatus::kNonFiniteOutput) std::abort();
  }
  (void)verifyImage(data, size, g_keys, layout);  // any status is fine; no crash is the test
  if (size >= kHeaderSize + kTrailerSize && size <= kMaxImageSize) {
    std::vector<std::uint8_t> fixed(data, data + size);
    const std::size_t at = size - kTrailerSize;
    const std::uint32_t crc = crc32c(fixed.data(), at);
    for (int i = 0; i < 4; ++i) fixed[at + i] = static_cast<std::uint8_t>(crc >> (8 * i));
    if (verifyImage(fixed.data(), size, g_keys, layout) == ImageStatus::kBadCrc) std::abort();
  }
  return 0;
}
