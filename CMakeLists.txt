cmake_minimum_required(VERSION 3.25)
project(syncarm VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every executable of the project lands in one folder of the build tree.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# address (ASan + UBSan; ON means the same) or thread (TSan); empty: none.
set(SYNCARM_SANITIZE "" CACHE STRING "Sanitizer build: address, thread or empty")
option(SYNCARM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
# OFF only where FCL cannot be had: the aarch64 cross build (Debian's arm64
# liboctomap-dev, which libfcl-dev needs, does not co-install with the host's).
option(SYNCARM_COLLISION_TRUTH "The simulator's collision truth (FCL, sim/collision)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Same bits on every CPU (docs/determinism.md). One contraction policy on
# every target and architecture: no fused multiply-add unless the source
# says so (GCC's default for aarch64 and for -march with FMA is to fuse).
# Eigen's SIMD kernels sum in an order set by the packet width and fuse on
# NEON (vfmaq): it runs its scalar code everywhere, so -march changes speed
# only. The transcendental functions come from fsw/core/det_math, not libm.
add_compile_options(-ffp-contract=off)
add_compile_definitions(EIGEN_DONT_VECTORIZE)
# The instruction set: a build option for speed only (the tests/cross hash
# table shows the same bits for native, x86-64 and aarch64 builds).
set(SYNCARM_ARCH "" CACHE STRING "-march for every target (empty: the compiler's default)")
# With an ISA that has FMA, GCC 12's SLP vectorizer fuses a*b - c and a*b + d
# pairs into vfmaddsub/vfmsubadd even under -ffp-contract=off (seen in
# Eigen's Quaternion::toRotationMatrix at -march=native): no SLP then.
# tests/cross/check_no_fma.sh scans the objects for fused instructions.
if(SYNCARM_ARCH)
  add_compile_options(-march=${SYNCARM_ARCH} -fno-tree-slp-vectorize)
endif()

# Warnings are errors on our own targets only (not on generated or third-party code).
add_library(syncarm_warnings INTERFACE)
target_compile_options(syncarm_warnings INTERFACE -Wall -Wextra -Werror)

if(SYNCARM_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(SYNCARM_SANITIZE STREQUAL "address" OR SYNCARM_SANITIZE STREQUAL "ON")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
elseif(SYNCARM_SANITIZE AND NOT SYNCARM_SANITIZE STREQUAL "OFF")
  message(FATAL_ERROR "SYNCARM_SANITIZE='${SYNCARM_SANITIZE}': use address, thread or nothing")
endif()

# Debug sections compressed at link time: the trees' binaries take a quarter
# of the disk (CI holds four trees at once), gdb and the sanitizers' symbolizer
# read them as they are, and the compiler cache's keys stay the same.
add_link_options(-Wl,--compress-debug-sections=zlib)

include(CTest)

add_subdirectory(fsw)
# Every folder but fsw/ sees the repo root ("sim/...", "hil/...", "fsw/...");
# fsw/ sees only itself (fsw/CMakeLists.txt). After add_subdirectory(fsw) on
# purpose: fsw/ must not inherit it.
include_directories(${PROJECT_SOURCE_DIR})
add_subdirectory(sim)
add_subdirectory(toolchain/cli)
# Ground side of the network (issue 6): the flight-engine golden checker.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/policy/CMakeLists.txt)
  add_subdirectory(policy)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/hil/CMakeLists.txt)
  add_subdirectory(hil)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
