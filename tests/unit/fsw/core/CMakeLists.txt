# fsw/core: the deterministic maths (issue 16).
# The bits: hashes of 10^5 outputs per function and Annex F special values.
# Cheap; the binary the cross runs (qemu-aarch64, qemu-x86_64 -cpu Nehalem) use.
syncarm_add_gtest(test_fsw_core_golden
  SOURCES test_det_math_golden.cpp test_det_math_special.cpp
  LIBS syncarm_core
  LABELS unit)
# The error bounds: 10^7 arguments per function against x87 long double and
# __float128 (libquadmath), so x86-64 only. Other CPUs are covered by the
# golden hashes: the same bits have the same errors.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  syncarm_add_gtest(test_fsw_core_accuracy
    SOURCES test_det_math_accuracy.cpp
    LIBS syncarm_core quadmath
    LABELS unit)
endif()
# The constants of det_math_constants.hpp are what the generator computes.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME det_math_constants
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/fsw/core/gen_det_math_constants.py
                 --check ${PROJECT_SOURCE_DIR}/fsw/core/det_math_constants.hpp)
set_tests_properties(det_math_constants PROPERTIES LABELS unit)
