# hil/: the drive side of the joint-actuator bus (SPEC §8): virtual drives,
# bridge, candump log tool; the CAN drivers and the master are in fsw/can,
# fsw/canopen. See each folder's README.md.
foreach(component can canopen bridge)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
