syncarm_add_gtest(test_fsw_gnc
  SOURCES test_controller.cpp test_guidance_support.cpp test_dls_guidance.cpp
  LIBS syncarm_gnc
  LABELS unit)
# Its own binary: the allocation counter replaces the process's allocator.
syncarm_add_gtest(test_fsw_gnc_no_allocation
  SOURCES test_no_allocation.cpp
  LIBS syncarm_gnc syncarm_alloc_counter
  LABELS unit)
