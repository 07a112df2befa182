# Checks of the source tree itself: the size limits (toolchain/checks/check_sizes.py)
# with planted violations proving the checker catches them.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME checks_sizes COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_sizes.py)
set_tests_properties(checks_sizes PROPERTIES LABELS unit)
