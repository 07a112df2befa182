# Checks of the source tree itself: the size limits (toolchain/checks/check_sizes.py)
# with planted violations proving the checker catches them.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME checks_sizes COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_sizes.py)
set_tests_properties(checks_sizes PROPERTIES LABELS unit)

# Flight stands alone (issue 13): the includes of fsw/ (toolchain/checks/check_layering.py)
# on the tree, the checker proven on planted violations in a copy of fsw/, and
# the configure-time link rule (toolchain/checks/layering.cmake) on a tiny project.
add_test(NAME checks_layering
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/toolchain/checks/check_layering.py
                 ${PROJECT_SOURCE_DIR}/fsw)
add_test(NAME checks_layering_planted
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_layering.py)
add_test(NAME checks_layering_links
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_layering_links.py
                 ${CMAKE_COMMAND})
set_tests_properties(checks_layering checks_layering_planted checks_layering_links
                     PROPERTIES LABELS unit)

# No libm transcendental or Eigen AngleAxis on the trajectory paths (issue 16):
# toolchain/checks/check_det_math.py on the tree, and on planted calls.
add_test(NAME checks_det_math
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/toolchain/checks/check_det_math.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME checks_det_math_planted
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_det_math.py)
set_tests_properties(checks_det_math checks_det_math_planted PROPERTIES LABELS unit)

# The simulator builds on the flight maths, not the flight app (issue 27):
# toolchain/checks/check_sim_deps.py on the tree and on a planted include.
add_test(NAME checks_sim_deps
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/toolchain/checks/check_sim_deps.py
                 ${PROJECT_SOURCE_DIR}/sim)
add_test(NAME checks_sim_deps_planted
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_sim_deps.py)
set_tests_properties(checks_sim_deps checks_sim_deps_planted PROPERTIES LABELS unit)

# The agent step has one source (issue 27): toolchain/checks/check_periods.py
# on the tree, and on a planted duplicate in a copy of it.
add_test(NAME checks_periods
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/toolchain/checks/check_periods.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME checks_periods_planted
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_periods.py)
set_tests_properties(checks_periods checks_periods_planted PROPERTIES LABELS unit)
