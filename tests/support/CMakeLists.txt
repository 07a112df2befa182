# Counts every heap allocation of the process (operator new and malloc), so a
# test can prove a code path allocates nothing. Link it into a test binary.
add_library(syncarm_alloc_counter STATIC alloc_counter.cpp)
target_include_directories(syncarm_alloc_counter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(syncarm_alloc_counter PRIVATE syncarm_warnings)
