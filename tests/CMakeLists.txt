find_package(GTest REQUIRED)
include(GoogleTest)

# The labels (tests/README.md). Each has a target, syncarm_tests_<label>,
# that builds what its tests run and no more: a preset builds the targets of
# the labels it runs (CMakePresets.json), so a target no test of a label runs
# is not built for it.
set(SYNCARM_TEST_LABELS unit python threads sil vcan netem timing fuzz cross cluster browser slow soak)

# syncarm_tests_need(LABELS label... TARGETS target...): tests of these labels
# run these targets (test binaries, tools a script starts). syncarm_add_gtest
# says so for its own binary; a script test says so beside its add_test.
function(syncarm_tests_need)
  cmake_parse_arguments(ARG "" "" "LABELS;TARGETS" ${ARGN})
  foreach(label IN LISTS ARG_LABELS)
    if(NOT label IN_LIST SYNCARM_TEST_LABELS)
      message(FATAL_ERROR "syncarm_tests_need: '${label}' is not a label (SYNCARM_TEST_LABELS)")
    endif()
    set_property(GLOBAL APPEND PROPERTY syncarm_tests_need_${label} ${ARG_TARGETS})
  endforeach()
endfunction()

# syncarm_add_gtest(name SOURCES ... LIBS ... LABELS ...): one gtest binary,
# its tests discovered into ctest with the given labels.
function(syncarm_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main syncarm_warnings)
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}"
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  list(LENGTH ARG_LABELS n)
  if(n GREATER 1)
    # CMake 3.25's discovery writes a list property unquoted, so only the
    # first label would stick: a file of our own, read by ctest after the
    # discovered tests, sets them all.
    set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    file(WRITE ${labels_file} "if(DEFINED ${name}_TESTS)\n"
         "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\n"
         "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
  endif()
  syncarm_tests_need(LABELS ${ARG_LABELS} TARGETS ${name})
endfunction()

# syncarm_target_runner(var target): the command by which a test script runs
# an executable target given as an argument. Natively its path; under an
# emulator (a cross build, or preset haswell: another x86-64 CPU) a wrapper
# (build/emulated/<target>) that runs it under CMAKE_CROSSCOMPILING_EMULATOR:
# ctest adds the emulator only to a test whose COMMAND is the target itself,
# and there is no binfmt_misc to do it.
function(syncarm_target_runner var target)
  if(NOT CMAKE_CROSSCOMPILING_EMULATOR)
    set(${var} $<TARGET_FILE:${target}> PARENT_SCOPE)
    return()
  endif()
  set(wrapper ${CMAKE_BINARY_DIR}/emulated/${target})
  get_property(done GLOBAL PROPERTY syncarm_runner_${target})
  if(NOT done)
    list(JOIN CMAKE_CROSSCOMPILING_EMULATOR "' '" emu)
    file(GENERATE OUTPUT ${wrapper}
         CONTENT "#!/bin/sh\nexec '${emu}' '$<TARGET_FILE:${target}>' \"$@\"\n"
         FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                          WORLD_READ WORLD_EXECUTE)
    set_property(GLOBAL PROPERTY syncarm_runner_${target} TRUE)
  endif()
  set(${var} ${wrapper} PARENT_SCOPE)
endfunction()

# syncarm_unrunnable_test(name why labels): registers `name` as a test that
# fails, printing why it cannot run (a missing package and how to get it).
# Tests never skip in silence: a prerequisite that is missing fails loudly.
function(syncarm_unrunnable_test name why labels)
  add_test(NAME ${name} COMMAND sh -c "echo \"$0 cannot run: $1\" >&2; exit 1" ${name} "${why}")
  set_tests_properties(${name} PROPERTIES LABELS "${labels}")
endfunction()

# syncarm_python_test(name script [args...]): a Python test of the training
# side, run by Debian's /usr/bin/python3 (SYNCARM_PYTHON, set in sim/python)
# with --build-dir and args; labels unit and python. Without the syncarm_env module it is
# registered as a failing test that names what to install.
function(syncarm_python_test name script)
  find_package(Python 3.11 EXACT COMPONENTS Interpreter)
  if(NOT TARGET syncarm_env OR NOT Python_FOUND)
    set(why "needs Python 3.11, pybind11 and torch for the syncarm_env module (python3-dev, pybind11-dev, python3-torch: toolchain/bootstrap --python, then re-configure)")
    if(SYNCARM_SANITIZE AND NOT SYNCARM_SANITIZE STREQUAL "OFF")
      set(why "syncarm_env is not built in a sanitizer build (an instrumented module cannot load into /usr/bin/python3): run it in the default preset")
    endif()
    if(CMAKE_CROSSCOMPILING)
      set(why "syncarm_env is not built in a cross build (it would be for the target's Python): run it in the default preset")
    endif()
    syncarm_unrunnable_test(${name} "${why}" "unit;python")
    return()
  endif()
  set(py ${Python_EXECUTABLE})
  if(SYNCARM_PYTHON)
    set(py ${SYNCARM_PYTHON})
  endif()
  add_test(NAME ${name} COMMAND ${py} ${script} --build-dir ${CMAKE_BINARY_DIR} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "unit;python" TIMEOUT 300)
  syncarm_tests_need(LABELS unit python TARGETS syncarm_env syncarm-image syncarm-policy-check)
endfunction()

add_subdirectory(support)
foreach(sub unit sil timing fuzz soak cross cluster browser)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
add_subdirectory(bench EXCLUDE_FROM_ALL)  # no test runs them (bench/CMakeLists.txt)

# One target per label: what its tests run (syncarm_tests_need). A target
# that this configuration does not define (a sanitizer build has no Python
# module) is left out; its tests are registered as failing ones instead.
foreach(label IN LISTS SYNCARM_TEST_LABELS)
  add_custom_target(syncarm_tests_${label})
  get_property(targets GLOBAL PROPERTY syncarm_tests_need_${label})
  list(REMOVE_DUPLICATES targets)
  foreach(target IN LISTS targets)
    if(TARGET ${target})
      add_dependencies(syncarm_tests_${label} ${target})
    endif()
  endforeach()
endforeach()
