# hil/: the joint-actuator bus (SPEC §8). See each folder's README.md.
foreach(component can canopen bridge)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
