# Google Benchmark binaries (bench_<name>), one subfolder each. They print
# figures; no test asserts on wall time (STYLE §13). No test runs them, so
# they are not in `all` (tests/CMakeLists.txt adds this folder with
# EXCLUDE_FROM_ALL): `cmake --build build/default --target syncarm_benches`
# builds them, and the release preset always does, so they cannot break unseen.
find_package(benchmark REQUIRED)
add_custom_target(syncarm_benches)
foreach(name math model nn gnc env exec sil hil)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/CMakeLists.txt)
    add_subdirectory(${name})
    get_property(targets DIRECTORY ${name} PROPERTY BUILDSYSTEM_TARGETS)
    if(targets)
      add_dependencies(syncarm_benches ${targets})
    endif()
  endif()
endforeach()
