// One forced-ISA copy of the engine kernel (fsw/nn/dense_kernel.hpp), built
// several times by tests/unit/fsw/nn/CMakeLists.txt with a different -march
// (and -ffp-contract) each, the name given by SYNCARM_COPY_NAME.
#include "fsw/nn/dense_kernel.hpp"
#include "tests/unit/fsw/nn/mlp_isa_copies.hpp"

namespace syncarm::test::bits {

const float* SYNCARM_COPY_NAME(const nn::MlpModel& model, float* a, float* b) noexcept {
  return nn::kernel::forwardLayers(model, a, b);
}

}  // namespace syncarm::test::bits
