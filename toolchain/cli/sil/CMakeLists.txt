# syncarm-sil: the SIL launcher and `syncarm upload` (ground side).
find_package(CLI11 CONFIG REQUIRED)
add_library(syncarm_ground STATIC ground.cpp child.cpp joint_path.cpp loopback_config.cpp
            telemetry_hash.cpp report.cpp verdict.cpp result_file.cpp fsw_launch.cpp)
target_compile_definitions(syncarm_ground PRIVATE SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(syncarm_ground PUBLIC syncarm_io syncarm_nn syncarm_mc syncarm_canopen
                      PRIVATE syncarm_warnings)

add_executable(syncarm-sil main.cpp)
target_compile_definitions(syncarm-sil PRIVATE SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(syncarm-sil PRIVATE syncarm_ground syncarm_image_writer CLI11::CLI11 syncarm_warnings)
# The launcher starts these (an aarch64 FSW comes from build/aarch64: fsw_launch.hpp; the tap with --view).
add_dependencies(syncarm-sil syncarm-fsw syncarm-sim syncarm-bridge syncarm-tap)
