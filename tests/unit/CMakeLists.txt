# Unit tests mirror the source tree: tests/unit/<folder>/<component>/.
# The executive's tests are timing tests (tests/timing/exec); the image CLI's
# round trip lives with the image format (tests/unit/fsw/nn).
foreach(component fsw/core fsw/model fsw/gnc fsw/nn fsw/tables fsw/io fsw/app fsw/can fsw/canopen fsw/config
                  sim/config sim/plant sim/scenario sim/collision sim/mc sim/python policy
                  toolchain/cli/model toolchain/cli/sil toolchain/cli/mc toolchain/cli/tap hil/can hil/canopen checks)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
