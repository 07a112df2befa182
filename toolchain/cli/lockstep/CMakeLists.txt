# syncarm_lockstep: one episode of the flight GNC components (fsw/app) on the
# executive in lockstep with the plant (sim/plant); README.md. A ground
# composition: it joins the flight app and the simulator, so neither has to.
add_library(syncarm_lockstep STATIC lockstep_run.cpp)
target_link_libraries(syncarm_lockstep PUBLIC syncarm_gnc_app syncarm_mc PRIVATE syncarm_warnings)

# bin/syncarm-lockstep: a lockstep episode from the command line. Ground-side
# main: it reads the scenario file (sim/config throws).
add_executable(syncarm-lockstep main.cpp)
target_link_libraries(syncarm-lockstep PRIVATE syncarm_lockstep syncarm_image_writer syncarm_warnings)
target_compile_definitions(syncarm-lockstep PRIVATE SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
