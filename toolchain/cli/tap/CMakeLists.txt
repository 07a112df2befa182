# bin/syncarm-tap: the read-only DDS tap behind the live page (toolchain/view/live.py).
find_package(CLI11 CONFIG REQUIRED)
add_library(syncarm_tap STATIC json_line.cpp tap_frames.cpp tap_events.cpp)
target_link_libraries(syncarm_tap PUBLIC syncarm_io PRIVATE syncarm_warnings)
add_executable(syncarm-tap main.cpp)
target_link_libraries(syncarm-tap PRIVATE syncarm_tap syncarm_ground CLI11::CLI11 syncarm_warnings)
