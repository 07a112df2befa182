# The batch env itself is pure C++ (batch_env.*): a plain static library for
# the C++ tests and tests/bench, in every build (sanitizers included).
find_package(Threads REQUIRED)
add_library(syncarm_batch_env STATIC batch_env.cpp)
target_link_libraries(syncarm_batch_env PUBLIC syncarm_mc Threads::Threads PRIVATE syncarm_warnings)

# syncarm_env: the pybind11 training environment (issue 6). Needs Debian's
# python3-dev + pybind11-dev (toolchain/bootstrap --python); without them the
# tests that need it (sim_python_env, policy_smoke) fail, naming what is missing.
# Debian's python3-torch/numpy live under /usr/bin/python3 (a python3 first on
# PATH may be another interpreter without them): prefer it.
if(NOT DEFINED SYNCARM_PYTHON)
  if(EXISTS /usr/bin/python3)
    set(SYNCARM_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with Debian's torch and numpy")
  endif()
endif()
if(SYNCARM_PYTHON AND NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE ${SYNCARM_PYTHON})
endif()
# A sanitizer runtime must be the first library of its process: an
# instrumented module cannot load into /usr/bin/python3. Sanitizer builds
# leave it out; their test runs leave out the label python (toolchain/syncarm).
if(SYNCARM_SANITIZE AND NOT SYNCARM_SANITIZE STREQUAL "OFF")
  message(STATUS "sim/python: not built in a sanitizer build")
  return()
endif()
# Nor in a cross build: the module would be for the target's Python.
if(CMAKE_CROSSCOMPILING)
  message(STATUS "sim/python: not built in a cross build")
  return()
endif()
find_package(Python 3.11 EXACT COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "sim/python: Python 3.11 or pybind11 missing, syncarm_env not built")
  return()
endif()

# The project's static libraries are compiled as PIE, which a shared module
# cannot link. Clone each into a position-independent twin built from the
# very same sources, options and definitions (so the env steps the same
# code), with its syncarm_* dependencies mapped to their twins.
# Imported targets are directory-scoped: find the twins' dependencies here too.
find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fcl REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
set(_syncarm_env_libs syncarm_mc syncarm_collision syncarm_plant syncarm_scenario syncarm_gnc syncarm_model
                      syncarm_sim_config syncarm_flight_config syncarm_nn syncarm_core)
foreach(lib IN LISTS _syncarm_env_libs)
  get_target_property(_src ${lib} SOURCES)
  get_target_property(_dir ${lib} SOURCE_DIR)
  list(TRANSFORM _src PREPEND ${_dir}/)
  add_library(${lib}_pic STATIC ${_src})
  set_target_properties(${lib}_pic PROPERTIES POSITION_INDEPENDENT_CODE ON)
  foreach(prop COMPILE_OPTIONS COMPILE_DEFINITIONS INCLUDE_DIRECTORIES INTERFACE_INCLUDE_DIRECTORIES)
    get_target_property(_v ${lib} ${prop})
    if(_v)
      set_property(TARGET ${lib}_pic PROPERTY ${prop} ${_v})
    elseif(prop STREQUAL "INCLUDE_DIRECTORIES")
      # A twin of an fsw library sees what the original sees (not this folder's repo root).
      set_property(TARGET ${lib}_pic PROPERTY ${prop} "")
    endif()
  endforeach()
  get_target_property(_links ${lib} LINK_LIBRARIES)
  if(_links)
    foreach(dep IN LISTS _links)
      if(dep IN_LIST _syncarm_env_libs)
        target_link_libraries(${lib}_pic PUBLIC ${dep}_pic)
      else()
        target_link_libraries(${lib}_pic PUBLIC ${dep})
      endif()
    endforeach()
  endif()
endforeach()

pybind11_add_module(syncarm_env module.cpp batch_env.cpp)
target_link_libraries(syncarm_env PRIVATE syncarm_mc_pic Threads::Threads syncarm_warnings)
# Importable as build/<dir>/python/syncarm_env*.so (policy/train adds it to sys.path).
set_target_properties(syncarm_env PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
