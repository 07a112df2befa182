# Ground command-line tools, each installed as bin/syncarm-<name> and reached
# through toolchain/syncarm <name> ...
foreach(tool model image mc sil lockstep tap)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt)
    add_subdirectory(${tool})
  endif()
endforeach()
