// The kernel's one compiled entry point. On x86-64 the default build makes
// one clone per instruction set (GCC/Clang function multi-versioning) and the
// loader picks the widest the CPU has: one binary runs on any x86-64 and is
// fast on AVX2 and AVX-512 machines. The clones give the same bits
// (dense_kernel.hpp); the choice changes speed only. A build with
// SYNCARM_NN_ARCH set compiles this file for that one -march instead.
#include "fsw/nn/dense_kernel.hpp"

namespace syncarm::nn::kernel {
namespace {

// Internal, so that GCC and Clang agree on the dispatcher's symbol: only the
// plain wrapper below is seen from other files.
#if defined(__x86_64__) && !defined(SYNCARM_NN_SINGLE_ISA)
#define SYNCARM_NN_CLONES __attribute__((target_clones("default", "avx2", "avx512f")))
#else
#define SYNCARM_NN_CLONES
#endif

SYNCARM_NN_CLONES const float* runLayersForThisCpu(const MlpModel& model, float* a,
                                                   float* b) noexcept {
  return forwardLayers(model, a, b);
}

}  // namespace

const float* runLayers(const MlpModel& model, float* a, float* b) noexcept {
  return runLayersForThisCpu(model, a, b);
}

}  // namespace syncarm::nn::kernel
