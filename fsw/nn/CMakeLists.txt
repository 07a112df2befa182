# fsw/nn: policy image parser/verifier and the inference-only MLP engine.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)

# Instruction set of the engine kernel (forward.cpp): speed only, never
# results (docs/determinism.md, "NN engine bits"). Empty, the default: the
# kernel is built at the target's baseline and, on x86-64, also as AVX2 and
# AVX-512 versions picked at run time, so one binary runs on any x86-64 and is
# fast on this project's AVX-512 EPYC. Set (e.g. "native", "x86-64-v3") to
# build the kernel for that one -march only, no other version; the binary then
# needs that ISA to run.
# Caches made before issue 16 hold the old default "native" under the old help
# string: reset that one to the new default (an explicit -D keeps its value).
get_property(_nn_arch_help CACHE SYNCARM_NN_ARCH PROPERTY HELPSTRING)
if(_nn_arch_help STREQUAL "-march for fsw/nn (empty: compiler default)" AND
   SYNCARM_NN_ARCH STREQUAL "native")
  unset(SYNCARM_NN_ARCH CACHE)
endif()
set(SYNCARM_NN_ARCH "" CACHE STRING
    "-march for the fsw/nn kernel, speed only (empty: baseline + run-time AVX2/AVX-512 clones)")

add_library(syncarm_nn STATIC crc32c.cpp policy_image.cpp mlp.cpp forward.cpp key_file.cpp)
target_link_libraries(syncarm_nn PUBLIC syncarm_core PkgConfig::SODIUM PRIVATE syncarm_warnings)
# The kernel needs -O3 (full unrolling of the panel loop) and
# -fno-trapping-math (so the selects of the tanh loop if-convert and
# vectorize; the engine never relies on FP exceptions). -ffp-contract=off is
# repeated here because the kernel's bits depend on it: a multiply and an add
# are never fused into an FMA (GCC fuses by default for aarch64 and for any
# -march with FMA, NEON intrinsics included). Nothing reassociates: the
# evaluation order is fixed by the source.
set(_nn_kernel_flags -O3 -ffp-contract=off -fno-trapping-math)
if(SYNCARM_NN_ARCH)
  list(APPEND _nn_kernel_flags -march=${SYNCARM_NN_ARCH})
  set_property(SOURCE forward.cpp APPEND PROPERTY COMPILE_DEFINITIONS SYNCARM_NN_SINGLE_ISA)
elseif(SYNCARM_SANITIZE STREQUAL "thread")
  # The TSan build keeps one baseline kernel: the target_clones ifunc resolver
  # of issue 16 crashed there (it ran before the TSan runtime was up). The pick
  # is a plain run-time test now; the one kernel stays until a TSan run checks.
  set_property(SOURCE forward.cpp APPEND PROPERTY COMPILE_DEFINITIONS SYNCARM_NN_SINGLE_ISA)
endif()
set_property(SOURCE forward.cpp APPEND PROPERTY COMPILE_OPTIONS ${_nn_kernel_flags})
