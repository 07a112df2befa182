# Google Benchmark binaries (bench_<name>), one subfolder each. They print
# figures; no test asserts on wall time (STYLE §13).
find_package(benchmark REQUIRED)
foreach(name math model nn gnc env exec sil hil)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/CMakeLists.txt)
    add_subdirectory(${name})
  endif()
endforeach()
