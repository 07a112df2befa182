# The pybind11 training environment against the C++ runner (tests/CMakeLists.txt).
syncarm_python_test(sim_python_env ${CMAKE_CURRENT_SOURCE_DIR}/test_env.py)
