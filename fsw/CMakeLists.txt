# Flight software components; each folder is one library with its own README.
# Flight stands alone (issue 13, toolchain/checks/layering.cmake): fsw
# targets get an include root holding only fsw/ (syncarm_core), and may link
# only fsw/ targets and the libraries below; the configure fails otherwise.
include(${PROJECT_SOURCE_DIR}/toolchain/checks/layering.cmake)
syncarm_fsw_include_root(SYNCARM_FSW_INCLUDE_ROOT)
foreach(component core config model gnc nn tables exec can canopen io app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
# Checked once every target of the project exists (end of the top directory).
# The one exception: the URDF parser of fsw/model (SPEC §3: Debian's tinyxml2).
cmake_language(EVAL CODE "
  cmake_language(DEFER DIRECTORY [[${PROJECT_SOURCE_DIR}]] CALL syncarm_check_fsw_links
    [[${CMAKE_CURRENT_SOURCE_DIR}]]
    ALLOW Eigen3::Eigen CycloneDDS::ddsc PkgConfig::SODIUM sodium Threads::Threads pthread
          syncarm_warnings
    ALLOW_FOR syncarm_model=tinyxml2::tinyxml2)")
