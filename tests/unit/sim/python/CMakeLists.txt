# The pybind11 training environment against the C++ runner (tests/CMakeLists.txt).
syncarm_python_test(sim_python_env ${CMAKE_CURRENT_SOURCE_DIR}/test_env.py)
# BatchEnv in C++: results independent of the thread count, the thread limit,
# no allocation in step() (its own binary: the allocation counter replaces
# the process's allocator).
syncarm_add_gtest(test_sim_batch_env
  SOURCES test_batch_env.cpp
  LIBS syncarm_batch_env syncarm_alloc_counter
  LABELS "unit;threads")
