# tests/cross: the same bits on every build and CPU (issue 16), label cross.
# The x86-64 host's default build compares its binaries with two other trees
# of this checkout, built by fixtures (build/native: every target
# -march=native; build/aarch64: the cross build). The fixtures run alone
# (RUN_SERIAL): they are builds, and the SIL tests beside them keep time.
if(CMAKE_CROSSCOMPILING OR SYNCARM_SANITIZE OR NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  return()
endif()
set(_here ${CMAKE_CURRENT_SOURCE_DIR})
set(SYNCARM_CROSS_AARCH64_TARGETS syncarm-mc syncarm-fsw test_fsw_core_golden test_nn_mlp_bits)

# This tree's side of the comparisons.
syncarm_tests_need(LABELS cross TARGETS syncarm-mc syncarm-sim syncarm-bridge syncarm-sil
                   test_fsw_core_golden test_nn_mlp_bits)
add_test(NAME cross.build.native COMMAND ${_here}/build_variant.sh native syncarm-mc)
add_test(NAME cross.build.aarch64
         COMMAND ${_here}/build_variant.sh aarch64 ${SYNCARM_CROSS_AARCH64_TARGETS})
set_tests_properties(cross.build.native PROPERTIES FIXTURES_SETUP cross_native)
set_tests_properties(cross.build.aarch64 PROPERTIES FIXTURES_SETUP cross_aarch64)
set_tests_properties(cross.build.native cross.build.aarch64 PROPERTIES
                     LABELS cross RUN_SERIAL TRUE TIMEOUT 3000)

# The hash table: 2 campaigns x 3 episodes of 420 s on five builds and CPUs.
add_test(NAME cross.hash_table
         COMMAND /usr/bin/python3 ${_here}/hash_table.py --build ${CMAKE_BINARY_DIR}
                 --out ${CMAKE_CURRENT_BINARY_DIR}/hash_table)
# COST (here and at the other long tests: seconds of a CI run): ctest starts
# the costliest first, so a fresh tree, which has no timing history yet, does
# not end on one long test alone.
set_tests_properties(cross.hash_table PROPERTIES LABELS cross TIMEOUT 2400 COST 180
                     FIXTURES_REQUIRED "cross_native;cross_aarch64"
                     RESOURCE_LOCK vcan_kernel_cache)

# The flight binary in the SIL: the aarch64 syncarm-fsw under qemu-user against
# the x86-64 sim and bridge, 50 agent steps over DDS and over CAN; both FSWs
# bit-identical to the reference runner and to each other.
add_test(NAME cross.sil_aarch64
         COMMAND ${_here}/sil_aarch64.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR}/build/aarch64/bin/syncarm-fsw 50 "dds can")
set_tests_properties(cross.sil_aarch64 PROPERTIES LABELS cross TIMEOUT 300
                     FIXTURES_REQUIRED cross_aarch64)

# The golden hashes of the math functions and the NN engine (computed on this
# host) on a CPU without FMA or AVX and on aarch64 (NEON kernel).
set(_goldens --gtest_filter=DetMathGolden.*:DetMathSpecial.*:MlpBits.*)
add_test(NAME cross.golden.nehalem
         COMMAND sh -c "for t in \"$@\"; do qemu-x86_64 -cpu Nehalem \"$t\" ${_goldens} || exit 1; done" sh
                 $<TARGET_FILE:test_fsw_core_golden> $<TARGET_FILE:test_nn_mlp_bits>)
add_test(NAME cross.golden.aarch64
         COMMAND sh -c "for t in \"$@\"; do qemu-aarch64 -L / \"$t\" ${_goldens} || exit 1; done" sh
                 ${PROJECT_SOURCE_DIR}/build/aarch64/bin/test_fsw_core_golden
                 ${PROJECT_SOURCE_DIR}/build/aarch64/bin/test_nn_mlp_bits)
set_tests_properties(cross.golden.nehalem cross.golden.aarch64 PROPERTIES LABELS cross TIMEOUT 300)
set_tests_properties(cross.golden.aarch64 PROPERTIES FIXTURES_REQUIRED cross_aarch64)

# What the compilers emitted: no fused multiply-add in any object of fsw/ and
# sim/, in each of the three trees; and the check sees a planted one.
set(_no_fma ${_here}/check_no_fma.sh)
add_test(NAME cross.no_fma.default COMMAND ${_no_fma} ${CMAKE_BINARY_DIR})
add_test(NAME cross.no_fma.native COMMAND ${_no_fma} ${PROJECT_SOURCE_DIR}/build/native)
add_test(NAME cross.no_fma.aarch64
         COMMAND ${_no_fma} ${PROJECT_SOURCE_DIR}/build/aarch64 aarch64-linux-gnu-objdump)
add_test(NAME cross.no_fma.planted
         COMMAND sh -c "d=$(mktemp -d) && mkdir $d/fsw && echo 'double f(double a, double b, double c) { return a * b + c; }' > $d/f.c && cc -O2 -mfma -c $d/f.c -o $d/fsw/f.o && ! $0 $d; rc=$?; rm -rf $d; exit $rc"
                 ${_no_fma})
set_tests_properties(cross.no_fma.default cross.no_fma.native cross.no_fma.aarch64
                     cross.no_fma.planted PROPERTIES LABELS cross TIMEOUT 300)
set_tests_properties(cross.no_fma.native PROPERTIES FIXTURES_REQUIRED cross_native)
set_tests_properties(cross.no_fma.aarch64 PROPERTIES FIXTURES_REQUIRED cross_aarch64)
