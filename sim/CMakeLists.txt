# Simulator side: configuration, plant, scenario, DDS server, Python binding.
foreach(component config plant scenario collision mc dds python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
