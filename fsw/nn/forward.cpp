// The kernel's one compiled entry point. On x86-64 the default build compiles
// it three times, each for one instruction set and its vector width
// (baseline SSE2: 4 lanes, AVX2: 8, AVX-512: 16), and runs the widest the
// CPU has: one binary runs on any x86-64 and is fast on AVX2 and AVX-512
// machines. The versions give the same bits (dense_kernel.hpp); the choice
// changes speed only. A build with SYNCARM_NN_ARCH set compiles this file for
// that one -march instead.
#include "fsw/nn/dense_kernel.hpp"

namespace syncarm::nn::kernel {

#if defined(__x86_64__) && !defined(SYNCARM_NN_SINGLE_ISA)
namespace {

// Named versions and a test per call, not function multiversioning: Clang 14
// rejects the multiversioned set in an anonymous namespace (unused), and a
// vector width must go with each ISA, which target_clones cannot give.
__attribute__((target("avx512f"))) const float* runAvx512(const MlpModel& model, float* a,
                                                          float* b) noexcept {
  return forwardLayers<16>(model, a, b);
}
__attribute__((target("avx2"))) const float* runAvx2(const MlpModel& model, float* a,
                                                     float* b) noexcept {
  return forwardLayers<8>(model, a, b);
}

}  // namespace

const float* runLayers(const MlpModel& model, float* a, float* b) noexcept {
  // __builtin_cpu_supports reads a word the runtime fills before main (CPUID
  // and the OS's register support): a load and a test.
  if (__builtin_cpu_supports("avx512f")) return runAvx512(model, a, b);
  if (__builtin_cpu_supports("avx2")) return runAvx2(model, a, b);
  return forwardLayers<4>(model, a, b);
}
#else
const float* runLayers(const MlpModel& model, float* a, float* b) noexcept {
  return forwardLayers(model, a, b);
}
#endif

}  // namespace syncarm::nn::kernel
