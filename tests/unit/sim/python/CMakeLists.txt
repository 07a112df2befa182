find_package(Python 3.11 EXACT COMPONENTS Interpreter)
if(NOT TARGET syncarm_env OR NOT Python_FOUND)
  syncarm_unrunnable_test(sim_python_env
    "needs Python 3.11 and the syncarm_env module (python3-dev, pybind11-dev: toolchain/bootstrap --python, then re-configure)"
    "unit;python")
  return()
endif()
# SYNCARM_PYTHON: /usr/bin/python3 (Debian's torch, numpy), set in sim/python.
set(_syncarm_py ${Python_EXECUTABLE})
if(SYNCARM_PYTHON)
  set(_syncarm_py ${SYNCARM_PYTHON})
endif()
add_test(NAME sim_python_env
         COMMAND ${_syncarm_py} ${CMAKE_CURRENT_SOURCE_DIR}/test_env.py --build-dir ${CMAKE_BINARY_DIR})
set_tests_properties(sim_python_env PROPERTIES LABELS "unit;python" TIMEOUT 300)
