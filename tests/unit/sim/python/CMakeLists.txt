find_package(Python 3.11 EXACT COMPONENTS Interpreter)
if(NOT TARGET syncarm_env OR NOT Python_FOUND)
  return()
endif()
add_test(NAME sim_python_env
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_env.py --build-dir ${CMAKE_BINARY_DIR})
set_tests_properties(sim_python_env PROPERTIES LABELS unit TIMEOUT 300)
