# Flight software components; each folder is one library with its own README.
foreach(component core model gnc nn tables exec io app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
