# SIL tests (ctest label sil): one folder per harness.
foreach(sub dds can vcan netem)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
