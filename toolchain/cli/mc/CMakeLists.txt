find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
add_executable(syncarm-mc main.cpp mc_output.cpp)
target_compile_definitions(syncarm-mc PRIVATE SYNCARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(syncarm-mc PRIVATE syncarm_mc syncarm_image_writer CLI11::CLI11 nlohmann_json::nlohmann_json
                                         Threads::Threads syncarm_warnings)
