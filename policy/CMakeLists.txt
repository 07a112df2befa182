# policy/: ground side of the network (issue 6). Training and export are
# Python (policy/train, policy/export); the one C++ piece is the checker
# that the flight engine reproduces an exported actor.
find_package(CLI11 CONFIG REQUIRED)
add_executable(syncarm-policy-check export/golden_check.cpp)
target_link_libraries(syncarm-policy-check PRIVATE syncarm_mc syncarm_image_writer CLI11::CLI11
                                                   syncarm_warnings)
