# Unit tests mirror the source tree: tests/unit/<folder>/<component>/.
foreach(component fsw/model fsw/gnc fsw/nn fsw/tables fsw/exec fsw/io
                  sim/config sim/plant sim/scenario sim/mc sim/python policy
                  toolchain/cli/model toolchain/cli/image toolchain/cli/mc
                  hil/can hil/canopen)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
