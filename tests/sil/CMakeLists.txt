# SIL tests: the DDS SIL (dds/) and real vcan in a QEMU guest (vcan/).
foreach(sub vcan dds)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
