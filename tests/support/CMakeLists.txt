# Counts every heap allocation of the process (operator new and malloc), so a
# test can prove a code path allocates nothing. Link it into a test binary.
add_library(syncarm_alloc_counter STATIC alloc_counter.cpp)
target_include_directories(syncarm_alloc_counter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(syncarm_alloc_counter PRIVATE syncarm_warnings)

# Per-thread allocation counts and call stacks on top of it (alloc_trace.hpp):
# the allocation-counting build of syncarm-fsw (tests/soak).
add_library(syncarm_alloc_trace STATIC alloc_trace.cpp)
target_link_libraries(syncarm_alloc_trace PUBLIC syncarm_alloc_counter PRIVATE syncarm_warnings)

# The SIL tests' network resources (DDS domain, run id, CAN-over-UDP ports),
# claimed per process set so that ctest -j N never shares one.
add_library(syncarm_sil_slot STATIC sil_slot.cpp)
target_link_libraries(syncarm_sil_slot PUBLIC syncarm_ground PRIVATE syncarm_warnings)

syncarm_add_gtest(test_support_sil_slot SOURCES test_sil_slot.cpp LIBS syncarm_sil_slot LABELS "unit;threads")
