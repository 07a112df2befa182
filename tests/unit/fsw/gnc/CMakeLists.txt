syncarm_add_gtest(test_fsw_gnc
  SOURCES test_controller.cpp test_guidance_support.cpp test_dls_guidance.cpp
  LIBS syncarm_gnc
  LABELS unit)
# GCC 12 warns that Eigen's scalar code (EIGEN_DONT_VECTORIZE, every
# architecture) may read a dynamic-size object (capacity 18) before it is
# written, e.g. in maxCoeff: a false positive inside Eigen.
set_property(SOURCE test_controller.cpp APPEND PROPERTY COMPILE_OPTIONS -Wno-maybe-uninitialized)
# Its own binary: the allocation counter replaces the process's allocator.
syncarm_add_gtest(test_fsw_gnc_no_allocation
  SOURCES test_no_allocation.cpp
  LIBS syncarm_gnc syncarm_alloc_counter
  LABELS unit)
# The clearance monitor's primitives and pair table (analytic cases).
syncarm_add_gtest(test_fsw_gnc_clearance
  SOURCES test_clearance.cpp
  LIBS syncarm_gnc
  LABELS unit)
# The clearance monitor against FCL (the independent truth, linked into this
# test only). Without libfcl-dev the test is registered as failing, naming
# the package (toolchain/bootstrap installs it).
find_package(fcl QUIET)
if(fcl_FOUND)
  syncarm_add_gtest(test_fsw_gnc_clearance_fcl
    SOURCES test_clearance_fcl.cpp
    LIBS syncarm_gnc fcl
    LABELS unit)
else()
  syncarm_unrunnable_test(test_fsw_gnc_clearance_fcl
    "FCL not found: install libfcl-dev (toolchain/bootstrap)" unit)
endif()
# Run-time assurance: the envelope against predictions and monitors of its
# own, the guard's switching in a kinematic rig (rta_fixtures.hpp).
syncarm_add_gtest(test_fsw_gnc_rta
  SOURCES test_rta_envelope.cpp test_rta_guidance.cpp test_rta_nominal.cpp
  LIBS syncarm_gnc
  LABELS unit)
