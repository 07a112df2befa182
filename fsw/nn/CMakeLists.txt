# fsw/nn: policy image parser/verifier and the inference-only MLP engine.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)

# Instruction set for the engine kernel. Default on x86-64 hosts: "native"
# (the build machine's ISA; on this project's AMD EPYC that is AVX-512, 25%
# faster than AVX2 here). Set "x86-64-v3" for binaries that must run on any
# AVX2 machine, or empty for the compiler default (e.g. when cross-compiling).
# The result bits do not depend on the choice, as long as FMA is available:
# the kernel accumulates every output in input order whatever the vector width.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT CMAKE_CROSSCOMPILING)
  set(SYNCARM_NN_ARCH "native" CACHE STRING "-march for fsw/nn (empty: compiler default)")
else()
  set(SYNCARM_NN_ARCH "" CACHE STRING "-march for fsw/nn (empty: compiler default)")
endif()

add_library(syncarm_nn STATIC crc32c.cpp policy_image.cpp mlp.cpp key_file.cpp)
target_link_libraries(syncarm_nn PUBLIC syncarm_core PkgConfig::SODIUM PRIVATE syncarm_warnings)
# The kernel needs -O3 (full unrolling of the panel loop), FMA contraction,
# and -fno-trapping-math (so the selects of the tanh loop if-convert and
# vectorize; the engine never relies on FP exceptions). None reassociates:
# the evaluation order is fixed by the source, results are deterministic.
# Only the kernel gets them, and the instruction set: the image parser, the
# CRC and the key reader run at boot and on upload, on whatever CPU runs the
# flight process (the vcan test's emulated CPU has no AVX-512).
set_source_files_properties(mlp.cpp PROPERTIES COMPILE_OPTIONS
                            "-O3;-ffp-contract=fast;-fno-trapping-math")
if(SYNCARM_NN_ARCH)
  set_property(SOURCE mlp.cpp APPEND PROPERTY COMPILE_OPTIONS -march=${SYNCARM_NN_ARCH})
endif()
